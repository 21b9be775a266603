#include "render/gif_palette.hpp"

#include <algorithm>
#include <numeric>

namespace knot::render {

namespace {

constexpr int kBits = 5;
constexpr int kLevels = 1 << kBits;  // 32 levels per channel
// The nearest entry is looked up once per 7-bit cell (2M cells): 6 bits cost 0.5 dB.
constexpr int kCacheBits = 7;

int cellOf(int r, int g, int b) {
  return ((r >> (8 - kBits)) << (2 * kBits)) | ((g >> (8 - kBits)) << kBits) | (b >> (8 - kBits));
}

// The 8x8 Bayer matrix, thresholds 0..63.
constexpr std::uint8_t kBayer[8][8] = {
    {0, 32, 8, 40, 2, 34, 10, 42},  {48, 16, 56, 24, 50, 18, 58, 26}, {12, 44, 4, 36, 14, 46, 6, 38},
    {60, 28, 52, 20, 62, 30, 54, 22}, {3, 35, 11, 43, 1, 33, 9, 41},  {51, 19, 59, 27, 49, 17, 57, 25},
    {15, 47, 7, 39, 13, 45, 5, 37}, {63, 31, 55, 23, 61, 29, 53, 21}};

// Dither amplitude in 8-bit levels (peak to peak).
constexpr int kDitherAmplitude = 12;

}  // namespace

std::uint32_t GifPalette::argb(int i) const {
  if (i < 0 || static_cast<std::size_t>(i) >= colors.size()) return 0x00000000u;
  const auto& c = colors[static_cast<std::size_t>(i)];
  return 0xff000000u | (std::uint32_t(c[0]) << 16) | (std::uint32_t(c[1]) << 8) | c[2];
}

GifHistogram::GifHistogram() : cells_(std::size_t(kLevels) * kLevels * kLevels) {}

void GifHistogram::add(const std::uint8_t* rgb, std::size_t pixels) {
  for (std::size_t i = 0; i < pixels; ++i) {
    const int r = rgb[3 * i], g = rgb[3 * i + 1], b = rgb[3 * i + 2];
    Cell& c = cells_[static_cast<std::size_t>(cellOf(r, g, b))];
    ++c.count;
    c.r += r;
    c.g += g;
    c.b += b;
  }
}

GifPalette GifHistogram::buildPalette(int maxColors) const {
  // The occupied cells, as (cell index) lists per box.
  std::vector<int> occupied;
  for (int i = 0; i < static_cast<int>(cells_.size()); ++i)
    if (cells_[static_cast<std::size_t>(i)].count) occupied.push_back(i);
  auto channel = [](int cell, int ch) { return (cell >> (kBits * (2 - ch))) & (kLevels - 1); };

  struct Box {
    std::vector<int> cells;
    double score = 0;  // count-weighted variance of the widest channel (0 = cannot split)
    int axis = 0;
  };
  auto measure = [&](Box& box) {
    box.score = 0;
    if (box.cells.size() < 2) return;
    for (int ch = 0; ch < 3; ++ch) {
      double n = 0, s = 0, s2 = 0;
      for (int c : box.cells) {
        const double w = static_cast<double>(cells_[static_cast<std::size_t>(c)].count);
        const double v = channel(c, ch);
        n += w;
        s += w * v;
        s2 += w * v * v;
      }
      const double var = s2 - s * s / n;  // count times variance
      if (var > box.score) {
        box.score = var;
        box.axis = ch;
      }
    }
  };

  std::vector<Box> boxes;
  if (!occupied.empty()) {
    boxes.push_back(Box{occupied, 0, 0});
    measure(boxes[0]);
  }
  while (static_cast<int>(boxes.size()) < maxColors) {
    // The box with the largest score; the first such box on ties (deterministic).
    std::size_t best = 0;
    for (std::size_t i = 1; i < boxes.size(); ++i)
      if (boxes[i].score > boxes[best].score) best = i;
    if (boxes.empty() || boxes[best].score <= 0) break;
    Box& box = boxes[best];
    const int axis = box.axis;
    std::stable_sort(box.cells.begin(), box.cells.end(),
                     [&](int a, int b) { return channel(a, axis) < channel(b, axis); });
    std::uint64_t total = 0;
    for (int c : box.cells) total += cells_[static_cast<std::size_t>(c)].count;
    // Split at the weighted median, keeping both halves non-empty and cells of equal
    // coordinate on one side.
    std::uint64_t acc = 0;
    std::size_t cut = 0;
    for (; cut < box.cells.size(); ++cut) {
      acc += cells_[static_cast<std::size_t>(box.cells[cut])].count;
      if (2 * acc >= total) break;
    }
    ++cut;
    while (cut < box.cells.size() && channel(box.cells[cut], axis) == channel(box.cells[cut - 1], axis)) ++cut;
    if (cut >= box.cells.size()) {
      cut = 1;
      while (cut < box.cells.size() && channel(box.cells[cut], axis) == channel(box.cells[0], axis)) ++cut;
    }
    Box upper{std::vector<int>(box.cells.begin() + static_cast<std::ptrdiff_t>(cut), box.cells.end()), 0, 0};
    box.cells.resize(cut);
    measure(box);
    measure(upper);
    boxes.push_back(std::move(upper));
  }

  GifPalette palette;
  for (const Box& box : boxes) {
    std::uint64_t n = 0, r = 0, g = 0, b = 0;
    for (int c : box.cells) {
      const Cell& cell = cells_[static_cast<std::size_t>(c)];
      n += cell.count;
      r += cell.r;
      g += cell.g;
      b += cell.b;
    }
    palette.colors.push_back({static_cast<std::uint8_t>((r + n / 2) / n), static_cast<std::uint8_t>((g + n / 2) / n),
                              static_cast<std::uint8_t>((b + n / 2) / n)});
  }
  if (palette.colors.empty()) palette.colors.push_back({0, 0, 0});
  return palette;
}

GifMapper::GifMapper(const GifPalette& palette, GifDither dither)
    : palette_(palette), dither_(dither), cache_(std::size_t(1) << (3 * kCacheBits), -1) {
  std::vector<std::pair<std::uint32_t, std::uint8_t>> exact;
  for (std::size_t i = 0; i < palette.colors.size(); ++i) {
    const auto& c = palette.colors[i];
    exact.emplace_back((std::uint32_t(c[0]) << 16) | (std::uint32_t(c[1]) << 8) | c[2], static_cast<std::uint8_t>(i));
  }
  std::stable_sort(exact.begin(), exact.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& e : exact) {
    if (!exactKeys_.empty() && exactKeys_.back() == e.first) continue;  // keep the lowest index
    exactKeys_.push_back(e.first);
    exactIndex_.push_back(e.second);
  }
}

std::uint8_t GifMapper::nearest(int r, int g, int b) const {
  int best = 0;
  long bestD = -1;
  for (std::size_t i = 0; i < palette_.colors.size(); ++i) {
    const auto& c = palette_.colors[i];
    const long dr = r - c[0], dg = g - c[1], db = b - c[2];
    const long d = 2 * dr * dr + 4 * dg * dg + 3 * db * db;  // rough perceptual weights
    if (bestD < 0 || d < bestD) {
      bestD = d;
      best = static_cast<int>(i);
    }
  }
  return static_cast<std::uint8_t>(best);
}

void GifMapper::map(const std::uint8_t* rgb, int width, int height, std::uint8_t* indices) {
  const int shift = 8 - kCacheBits;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t p = std::size_t(y) * width + x;
      int r = rgb[3 * p], g = rgb[3 * p + 1], b = rgb[3 * p + 2];
      // Colours the palette holds exactly (backgrounds, flat fills) are never dithered.
      const std::uint32_t key = (std::uint32_t(r) << 16) | (std::uint32_t(g) << 8) | std::uint32_t(b);
      auto it = std::lower_bound(exactKeys_.begin(), exactKeys_.end(), key);
      if (it != exactKeys_.end() && *it == key) {
        indices[p] = exactIndex_[static_cast<std::size_t>(it - exactKeys_.begin())];
        continue;
      }
      if (dither_ == GifDither::Bayer) {
        const int offset = (kBayer[y & 7][x & 7] * kDitherAmplitude) / 64 - kDitherAmplitude / 2;
        r = std::clamp(r + offset, 0, 255);
        g = std::clamp(g + offset, 0, 255);
        b = std::clamp(b + offset, 0, 255);
      }
      const std::size_t cell = (std::size_t(r >> shift) << (2 * kCacheBits)) | (std::size_t(g >> shift) << kCacheBits) |
                               std::size_t(b >> shift);
      if (cache_[cell] < 0) {
        const int half = 1 << (shift - 1);
        cache_[cell] = nearest(((r >> shift) << shift) + half, ((g >> shift) << shift) + half,
                               ((b >> shift) << shift) + half);
      }
      indices[p] = static_cast<std::uint8_t>(cache_[cell]);
    }
  }
}

}  // namespace knot::render
