#pragma once
// RGBA images in memory, PNG files (libpng) and atomic file writes.

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.hpp"

namespace knot::render {

// An 8-bit RGBA image, rows top to bottom.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes

  Image() = default;
  Image(int w, int h, std::uint32_t fillRgba = 0) : width(w), height(h), rgba(std::size_t(w) * h * 4) {
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
      rgba[i] = (fillRgba >> 24) & 255;
      rgba[i + 1] = (fillRgba >> 16) & 255;
      rgba[i + 2] = (fillRgba >> 8) & 255;
      rgba[i + 3] = fillRgba & 255;
    }
  }
  bool empty() const { return width == 0 || height == 0; }
  // Pointer to the 4 bytes of pixel (x, y).
  std::uint8_t* at(int x, int y) { return rgba.data() + (std::size_t(y) * width + x) * 4; }
  const std::uint8_t* at(int x, int y) const { return rgba.data() + (std::size_t(y) * width + x) * 4; }
};

// Copies `src` into `dst` with its top-left corner at (x, y), clipped to `dst`.
void blitImage(Image& dst, const Image& src, int x, int y);

// Writes `bytes` to `path` atomically: a temporary file in the same folder, then rename
// (render/output_file.hpp: devices, FIFOs, folders and read-only files are refused).
core::Result<void> writeFileAtomic(const std::string& path, const std::string& bytes);
// Creates the missing folders above `path` (none for a bare file name).
core::Result<void> createParentFolders(const std::string& path);

// Encodes an image as PNG (8-bit RGBA, no timestamps, fixed compression: deterministic).
core::Result<std::string> encodePng(const Image& image);
// Writes a PNG file atomically.
core::Result<void> writePng(const Image& image, const std::string& path);
// Reads a PNG file of any common pixel format into RGBA.
core::Result<Image> readPng(const std::string& path);

}  // namespace knot::render
