#include "render/golden.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace knot::render {

GoldenComparison compareImages(const Image& actual, const Image& expected, const GoldenTolerance& tol) {
  GoldenComparison c;
  std::ostringstream s;
  c.sizeMatches = actual.width == expected.width && actual.height == expected.height;
  if (!c.sizeMatches) {
    s << "size " << actual.width << "x" << actual.height << " != expected " << expected.width << "x"
      << expected.height;
    c.summary = s.str();
    return c;
  }
  c.exact = actual.rgba == expected.rgba;
  if (!c.exact) {
    for (std::size_t i = 0; i < actual.rgba.size(); i += 4) {
      int d = 0;
      for (int k = 0; k < 4; ++k) d = std::max(d, std::abs(int(actual.rgba[i + k]) - int(expected.rgba[i + k])));
      c.maxChannelDelta = std::max(c.maxChannelDelta, d);
      if (d > tol.channelDelta) ++c.differingPixels;
    }
  }
  const double total = double(actual.width) * actual.height;
  c.ratio = total > 0 ? c.differingPixels / total : 0;
  c.withinTolerance = c.exact || (c.differingPixels <= tol.maxPixels && c.ratio <= tol.maxRatio);
  s << (c.exact ? "exact match" : "differs") << ": " << c.differingPixels << " pixels ("
    << c.ratio * 100 << " %) beyond a channel delta of " << tol.channelDelta << ", max delta "
    << c.maxChannelDelta << "; thresholds " << tol.maxPixels << " pixels and " << tol.maxRatio * 100 << " %";
  c.summary = s.str();
  return c;
}

Image diffImage(const Image& actual, const Image& expected, int channelDelta) {
  const int w = std::min(actual.width, expected.width), h = std::min(actual.height, expected.height);
  Image out(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* a = actual.at(x, y);
      const std::uint8_t* e = expected.at(x, y);
      int d = 0;
      for (int k = 0; k < 4; ++k) d = std::max(d, std::abs(int(a[k]) - int(e[k])));
      std::uint8_t* o = out.at(x, y);
      if (d > channelDelta) {
        o[0] = 255, o[1] = 0, o[2] = 0;
      } else {
        const int grey = 160 + (int(e[0]) + e[1] + e[2]) / 3 * 95 / 255;
        o[0] = o[1] = o[2] = static_cast<std::uint8_t>(grey);
      }
      o[3] = 255;
    }
  }
  return out;
}

}  // namespace knot::render
