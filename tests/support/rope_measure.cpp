#include "support/rope_measure.hpp"

#include <algorithm>
#include <cmath>

namespace knot::test {

bool ropePixel(unsigned char r, unsigned char g, unsigned char b) {
  const int mx = std::max({r, g, b}), mn = std::min({r, g, b});
  if (mx < 30) return false;
  if (double(mx - mn) / mx < 0.22) return false;
  // Hue in degrees.
  const double d = mx - mn;
  double h = mx == r ? std::fmod((g - b) / d, 6.0) : mx == g ? (b - r) / d + 2 : (r - g) / d + 4;
  h *= 60;
  if (h < 0) h += 360;
  return !(h >= 12 && h <= 50);
}

std::vector<unsigned char> ropeMask(const render::Image& image) {
  std::vector<unsigned char> m(std::size_t(image.width) * image.height, 0);
  for (std::size_t i = 0; i < m.size(); ++i)
    m[i] = ropePixel(image.rgba[4 * i], image.rgba[4 * i + 1], image.rgba[4 * i + 2]) ? 1 : 0;
  return m;
}

namespace {

// Far: no pixel off the mask in that direction yet.
constexpr double kFar = 1e20;

// The squared distance transform of one line of `f` (Felzenszwalb and Huttenlocher): d[q]
// = min over p of (q − p)² + f[p].
void distance1d(const std::vector<double>& f, std::vector<double>& d) {
  const int n = int(f.size());
  std::vector<int> v(std::size_t(n), 0);
  std::vector<double> z(std::size_t(n) + 1, 0);
  int k = 0;
  z[0] = -kFar;
  z[1] = kFar;
  auto cross = [&](int q, int p) { return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * q - 2.0 * p); };
  for (int q = 1; q < n; ++q) {
    double s = cross(q, v[k]);
    while (k > 0 && s <= z[k]) s = cross(q, v[--k]);
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kFar;
  }
  d.resize(std::size_t(n));
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = double(q - v[k]) * (q - v[k]) + f[v[k]];
  }
}

}  // namespace

RopeMeasure measureRope(const std::vector<unsigned char>& mask, int W, int H) {
  RopeMeasure out;
  if (W <= 0 || H <= 0) return out;
  std::size_t on = 0;
  for (unsigned char c : mask) on += c;
  out.coverage = double(on) / (double(W) * H);
  // Distance to the nearest pixel off the mask (outside the image counts as off).
  std::vector<double> g(std::size_t(W) * H), col(std::size_t(H) + 2), dcol, row(std::size_t(W) + 2), drow;
  for (int x = 0; x < W; ++x) {
    col.front() = col.back() = 0;
    for (int y = 0; y < H; ++y) col[std::size_t(y) + 1] = mask[std::size_t(y) * W + x] ? kFar : 0;
    distance1d(col, dcol);
    for (int y = 0; y < H; ++y) g[std::size_t(y) * W + x] = dcol[std::size_t(y) + 1];
  }
  std::vector<double> dist(g.size());
  for (int y = 0; y < H; ++y) {
    row.front() = row.back() = 0;
    for (int x = 0; x < W; ++x) row[std::size_t(x) + 1] = g[std::size_t(y) * W + x];
    distance1d(row, drow);
    for (int x = 0; x < W; ++x) dist[std::size_t(y) * W + x] = std::sqrt(drow[std::size_t(x) + 1]);
  }
  std::vector<double> widths;
  auto at = [&](int x, int y) { return x < 0 || y < 0 || x >= W || y >= H ? 0.0 : dist[std::size_t(y) * W + x]; };
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double v = at(x, y);
      if (v < 1) continue;
      // A centre-line pixel: no 4-neighbour is further from the edge.
      if (v >= at(x - 1, y) && v >= at(x + 1, y) && v >= at(x, y - 1) && v >= at(x, y + 1)) widths.push_back(2 * v - 0.5);
    }
  out.ridgePixels = int(widths.size());
  if (widths.empty()) return out;
  std::nth_element(widths.begin(), widths.begin() + widths.size() / 2, widths.end());
  out.medianWidth = widths[widths.size() / 2];
  return out;
}

RopeMeasure measureRope(const render::Image& image) { return measureRope(ropeMask(image), image.width, image.height); }

}  // namespace knot::test
