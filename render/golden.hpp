#pragma once
// Golden-image comparison with layered tolerance: exact bytes, then a per-channel delta,
// then a cap on the count and the ratio of differing pixels.

#include <cstddef>
#include <string>

#include "render/image.hpp"

namespace knot::render {

// Thresholds. Removing anti-aliasing entirely changes about 0.65 % of a 720p knot frame's
// pixels, so the ratio stays well below that.
struct GoldenTolerance {
  int channelDelta = 3;          // a pixel differs if any channel moves by more than this
  std::size_t maxPixels = 400;   // at most this many differing pixels ...
  double maxRatio = 0.001;       // ... and at most this share of all pixels (0.1 %)
};

// Outcome of a comparison.
struct GoldenComparison {
  bool sizeMatches = false;
  bool exact = false;            // byte-identical pixels
  bool withinTolerance = false;  // exact, or within every threshold
  std::size_t differingPixels = 0;
  double ratio = 0;
  int maxChannelDelta = 0;
  std::string summary;           // one line: metric and the thresholds that applied
};

// Compares `actual` with `expected`.
GoldenComparison compareImages(const Image& actual, const Image& expected, const GoldenTolerance& tol = {});

// A diff image: the expected image faded to grey, differing pixels in red.
Image diffImage(const Image& actual, const Image& expected, int channelDelta = 3);

}  // namespace knot::render
