#pragma once
// The two passes of GIF colour reduction, deterministic: a histogram over every frame, one
// median-cut palette from it, then each frame mapped to the palette (exact colours kept,
// others to their nearest entry, or ordered-dithered so still areas do not shimmer from
// frame to frame).

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "render/video_writer.hpp"

namespace knot::render {

// Up to 256 palette entries; entries past `colors` are transparent (alpha 0).
struct GifPalette {
  std::vector<std::array<std::uint8_t, 3>> colors;  // opaque RGB entries
  // Entry i as 0xAARRGGBB (what libavcodec's PAL8 frames hold).
  std::uint32_t argb(int i) const;
};

// Pass 1: colour counts at 5 bits per channel, with exact sums for the mean of each cell.
class GifHistogram {
 public:
  GifHistogram();
  // Adds `pixels` RGB pixels.
  void add(const std::uint8_t* rgb, std::size_t pixels);
  // A palette of at most `maxColors` entries by median cut (Heckbert), each box split at
  // the weighted median of its widest-spread channel; entries are box means, rounded.
  GifPalette buildPalette(int maxColors) const;

 private:
  struct Cell {
    std::uint64_t count = 0, r = 0, g = 0, b = 0;
  };
  std::vector<Cell> cells_;  // 32768 cells
};

// Pass 2: maps RGB pixels to palette indices.
class GifMapper {
 public:
  GifMapper(const GifPalette& palette, GifDither dither);
  // Writes width*height indices for an RGB frame.
  void map(const std::uint8_t* rgb, int width, int height, std::uint8_t* indices);
  // The nearest palette entry to a colour (squared RGB distance; lowest index on ties).
  std::uint8_t nearest(int r, int g, int b) const;

 private:
  const GifPalette& palette_;
  GifDither dither_;
  std::vector<std::int16_t> cache_;               // nearest entry per 6-bit cell, -1 = unknown
  std::vector<std::uint32_t> exactKeys_;          // sorted exact palette colours (0xRRGGBB)
  std::vector<std::uint8_t> exactIndex_;          // their entries
};

}  // namespace knot::render
