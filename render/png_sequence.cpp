#include "render/png_sequence.hpp"

#include <filesystem>

#include "render/image.hpp"

namespace knot::render {

using core::Error;
using core::Result;

namespace {

class PngSequenceWriter : public VideoWriter {
 public:
  PngSequenceWriter(std::string pattern, VideoOptions o) : VideoWriter(VideoKind::PngSequence, std::move(pattern)), o_(o) {}

  Result<void> write(int frameNumber, const FrameView& f) override {
    if (!f.rgba || f.width != o_.width || f.height != o_.height)
      return Error::internal("VideoWriter::write(): frame size differs from the output's");
    auto name = expandFrameTemplate(path_, frameNumber);
    if (!name) return name.error();
    // The renderer's PNG writer: deterministic bytes, written atomically.
    Image image;
    image.width = f.width;
    image.height = f.height;
    image.rgba.assign(f.rgba, f.rgba + std::size_t(f.width) * f.height * 4);
    auto ok = writePng(image, *name);
    if (!ok) return ok;
    files_.push_back(*name);
    ++frames_;
    return core::success();
  }

  Result<std::vector<std::string>> finish() override {
    if (frames_ == 0) return Error::input("PNG frames '" + path_ + "': no frames to write");
    return files_;
  }

  void abort() override {}

 private:
  VideoOptions o_;
  std::vector<std::string> files_;
};

}  // namespace

Result<std::unique_ptr<VideoWriter>> openPngSequence(const std::string& pattern, const VideoOptions& options) {
  auto first = expandFrameTemplate(pattern, 0);
  if (!first) return first.error();
  const std::filesystem::path p(*first);
  const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    return Error::runtime("cannot write '" + pattern + "': folder '" + dir.string() + "' does not exist");
  return std::unique_ptr<VideoWriter>(std::make_unique<PngSequenceWriter>(pattern, options));
}

}  // namespace knot::render
