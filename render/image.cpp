#include "render/image.hpp"

#include "render/output_file.hpp"

#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace knot::render {

using core::Error;
using core::Result;

void blitImage(Image& dst, const Image& src, int x0, int y0) {
  for (int y = std::max(0, -y0); y < src.height && y + y0 < dst.height; ++y) {
    const int xs = std::max(0, -x0);
    const int xe = std::min(src.width, dst.width - x0);
    if (xe <= xs) return;
    std::memcpy(dst.at(x0 + xs, y0 + y), src.at(xs, y), std::size_t(xe - xs) * 4);
  }
}

Result<void> writeFileAtomic(const std::string& path, const std::string& bytes) {
  auto tmp = makeTempPathBeside(path);
  if (!tmp) return tmp.error();
  {
    std::ofstream out(*tmp, std::ios::binary | std::ios::trunc);
    if (out) {
      out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
      out.flush();
    }
    if (!out) {
      const std::string why = std::strerror(errno);
      discardTempFile(*tmp);
      return Error::runtime("cannot write '" + path + "': " + why);
    }
  }
  return commitTempFile(*tmp, path);
}

Result<void> createParentFolders(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) return core::success();
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) return Error::runtime("cannot create folder '" + parent.string() + "': " + ec.message());
  return core::success();
}

namespace {
void pngWrite(png_structp png, png_bytep data, png_size_t len) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), len);
}
void pngFlush(png_structp) {}
void pngError(png_structp png, png_const_charp msg) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = msg;
  png_longjmp(png, 1);
}
void pngWarning(png_structp, png_const_charp) {}
}  // namespace

Result<std::string> encodePng(const Image& image) {
  if (image.empty() || image.rgba.size() != std::size_t(image.width) * image.height * 4)
    return Error::internal("encodePng(): image is empty or its buffer has the wrong size");
  std::string out, err;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, pngError, pngWarning);
  if (!png) return Error::runtime("encodePng(): libpng could not start");
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return Error::runtime("encodePng(): libpng: " + err);
  }
  png_set_write_fn(png, &out, pngWrite, pngFlush);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) png_write_row(png, const_cast<png_bytep>(image.at(0, y)));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

Result<void> writePng(const Image& image, const std::string& path) {
  auto bytes = encodePng(image);
  if (!bytes) return bytes.error();
  return writeFileAtomic(path, bytes.value());
}

namespace {
// In-memory source for libpng.
struct PngSource {
  const std::string* bytes;
  std::size_t pos;
};
void pngRead(png_structp png, png_bytep out, png_size_t len) {
  auto* src = static_cast<PngSource*>(png_get_io_ptr(png));
  if (src->pos + len > src->bytes->size()) png_error(png, "truncated file");
  std::memcpy(out, src->bytes->data() + src->pos, len);
  src->pos += len;
}
}  // namespace

Result<Image> readPng(const std::string& path) {
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) return Error::runtime("cannot read '" + path + "': " + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    bytes = ss.str();
  }
  std::string err;
  PngSource src{&bytes, 0};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &err, pngError, pngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  Image img;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return Error::runtime("cannot read '" + path + "': not a PNG (" + err + ")");
  }
  png_set_read_fn(png, &src, pngRead);
  png_read_info(png, info);
  const png_byte type = png_get_color_type(png, info);
  if (png_get_bit_depth(png, info) == 16) png_set_strip_16(png);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (!(type & PNG_COLOR_MASK_ALPHA) && !png_get_valid(png, info, PNG_INFO_tRNS))
    png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  img = Image(static_cast<int>(png_get_image_width(png, info)), static_cast<int>(png_get_image_height(png, info)));
  for (int y = 0; y < img.height; ++y) png_read_row(png, img.at(0, y), nullptr);
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return img;
}

}  // namespace knot::render
