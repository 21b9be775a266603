#include "render/png_sequence.hpp"

#include <png.h>

#include <cstdio>
#include <filesystem>

namespace knot::render {

using core::Error;
using core::Result;

namespace {

// Encodes one RGBA frame into an open file; false on any libpng error.
bool encodePngTo(std::FILE* fp, const FrameView& f) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, fp);
  png_set_compression_level(png, 6);
  png_set_IHDR(png, info, static_cast<png_uint_32>(f.width), static_cast<png_uint_32>(f.height), 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < f.height; ++y) png_write_row(png, const_cast<png_bytep>(f.rgba + std::size_t(y) * f.width * 4));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Interim PNG writer (libpng, fixed compression, no timestamps), written atomically;
// replaced by the renderer's writePng once render/image.hpp is on main.
Result<bool> writePngFile(const FrameView& f, const std::string& path) {
  auto tmp = makeTempPathBeside(path);
  if (!tmp) return tmp.error();
  std::FILE* fp = std::fopen(tmp->c_str(), "wb");
  bool ok = fp && encodePngTo(fp, f);
  if (fp && std::fclose(fp) != 0) ok = false;
  std::error_code ec;
  if (ok) std::filesystem::rename(*tmp, path, ec);
  if (!ok || ec) {
    std::filesystem::remove(*tmp, ec);
    return Error::runtime("cannot write '" + path + "'");
  }
  return true;
}

class PngSequenceWriter : public VideoWriter {
 public:
  PngSequenceWriter(std::string pattern, VideoOptions o) : VideoWriter(VideoKind::PngSequence, std::move(pattern)), o_(o) {}

  Result<bool> write(int frameNumber, const FrameView& f) override {
    if (!f.rgba || f.width != o_.width || f.height != o_.height)
      return Error::internal("VideoWriter::write(): frame size differs from the output's");
    auto name = expandFrameTemplate(path_, frameNumber);
    if (!name) return name.error();
    auto ok = writePngFile(f, *name);
    if (!ok) return ok;
    files_.push_back(*name);
    ++frames_;
    return true;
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
