#include "render/frame_sequence.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "render/video_probe.hpp"

namespace knot::render {

using core::Error;
using core::Result;
namespace fs = std::filesystem;

namespace {

// Splits a template's file name around its one conversion: prefix, suffix (with "%%" as "%").
struct NameParts {
  std::string prefix, suffix;
};

std::string unescapePercent(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    out += s[i];
    if (s[i] == '%' && i + 1 < s.size() && s[i + 1] == '%') ++i;
  }
  return out;
}

Result<NameParts> splitName(const std::string& name) {
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name[i] != '%') continue;
    if (i + 1 < name.size() && name[i + 1] == '%') {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < name.size() && !std::isalpha(static_cast<unsigned char>(name[j]))) ++j;
    if (j >= name.size()) break;
    return NameParts{unescapePercent(name.substr(0, i)), unescapePercent(name.substr(j + 1))};
  }
  return Error::input("frame template '" + name + "': the file name needs the %d (frames/%04d.png)");
}

}  // namespace

Result<std::vector<int>> listSequenceFrames(const std::string& pattern) {
  auto kind = videoKindForPath(pattern);
  if (!kind) return kind.error();
  if (*kind != VideoKind::PngSequence)
    return Error::input("'" + pattern + "' is not a PNG frame template (frames/%04d.png)");
  const fs::path p(pattern);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (dir.string().find('%') != std::string::npos)
    return Error::input("frame template '" + pattern + "': the %d must be in the file name, not the folder");
  auto parts = splitName(p.filename().string());
  if (!parts) return parts.error();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Error::input("frame folder '" + dir.string() + "' does not exist");
  std::vector<int> frames;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() <= parts->prefix.size() + parts->suffix.size()) continue;
    if (n.compare(0, parts->prefix.size(), parts->prefix) != 0) continue;
    if (n.compare(n.size() - parts->suffix.size(), parts->suffix.size(), parts->suffix) != 0) continue;
    const std::string digits = n.substr(parts->prefix.size(), n.size() - parts->prefix.size() - parts->suffix.size());
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const int num = std::stoi(digits);
    // Only names the template itself produces (so f%04d.png does not take "f12.png").
    auto expected = expandFrameTemplate(pattern, num);
    if (expected && fs::path(*expected).filename() == e.path().filename()) frames.push_back(num);
  }
  std::sort(frames.begin(), frames.end());
  return frames;
}

Result<int> encodeSequence(const std::string& pattern, const std::optional<core::FrameRange>& range,
                           const std::string& output, VideoOptions options) {
  auto present = listSequenceFrames(pattern);
  if (!present) return present.error();
  if (present->empty()) return Error::input("no frames match '" + pattern + "'");
  core::FrameRange r = range ? *range : core::FrameRange{present->front(), present->back()};
  // Every frame of the range must be there: a gap usually means a part failed.
  for (int n = r.first; n <= r.last; ++n) {
    if (!std::binary_search(present->begin(), present->end(), n)) {
      auto name = expandFrameTemplate(pattern, n);
      return Error::input("frame " + std::to_string(n) + " (" + (name ? *name : pattern) +
                          ") is missing from the sequence " + std::to_string(r.first) + "-" + std::to_string(r.last));
    }
  }
  std::unique_ptr<VideoWriter> writer;
  for (int n = r.first; n <= r.last; ++n) {
    auto name = expandFrameTemplate(pattern, n);
    if (!name) return name.error();
    VideoProbe probe;
    auto px = decodeVideoFrames(*name, 1, &probe);
    if (!px) return px.error();
    if (px->empty()) return Error::runtime("cannot decode '" + *name + "'");
    if (!writer) {
      options.width = probe.width;
      options.height = probe.height;
      auto w = VideoWriter::open(output, options);
      if (!w) return w.error();
      writer = std::move(w).value();
    } else if (probe.width != options.width || probe.height != options.height) {
      writer->abort();
      return Error::input("'" + *name + "' is " + std::to_string(probe.width) + "x" + std::to_string(probe.height) +
                          ", the sequence is " + std::to_string(options.width) + "x" + std::to_string(options.height));
    }
    auto ok = writer->write(n, FrameView{px->front().data(), options.width, options.height});
    if (!ok) return ok.error();
  }
  auto files = writer->finish();
  if (!files) return files.error();
  return r.count();
}

}  // namespace knot::render
