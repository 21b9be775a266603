#pragma once
// How large the rope is in a rendered frame, measured from the pixels alone: a colour mask
// of the rope (the default rope's blue-to-red gradient) against the background, the
// grid, the shadows, the text bands, the fingers and the fixtures, then its share of the
// frame and its width along its centre line (a Euclidean distance transform).

#include <vector>

#include "render/image.hpp"

namespace knot::test {

// Whether a pixel is the rope's: saturated (at least 22 %), not too dark, and not of the
// fingertips' skin hue (12° to 50°). Grey (background, grid, shadows, posts, rods,
// released fingers, text) is never the rope's.
bool ropePixel(unsigned char r, unsigned char g, unsigned char b);

// The mask (1 = rope) of an image, row by row.
std::vector<unsigned char> ropeMask(const render::Image& image);

struct RopeMeasure {
  double coverage = 0;     // the rope's share of the frame's pixels (0 … 1)
  double medianWidth = 0;  // pixels: the median width along the mask's centre line (0: no rope)
  int ridgePixels = 0;     // centre-line pixels the width was taken at
};

// The coverage and median width of the mask. The width at a centre-line pixel (a local
// maximum of the distance d to the nearest pixel off the mask) is taken as 2 d − 1/2: a
// strip w pixels wide has d = (w + 1) / 2 at its middle row for odd w, and d = w / 2 at
// its two middle rows for even w, so this is within half a pixel of w.
RopeMeasure measureRope(const std::vector<unsigned char>& mask, int width, int height);
RopeMeasure measureRope(const render::Image& image);

}  // namespace knot::test
