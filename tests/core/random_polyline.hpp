#pragma once
// Seeded random planar polylines and the open Gauss codes they show, for the weaving and
// align tests. Only mt19937's raw output is used, so a seed means the same knot anywhere.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

#include "core/gauss_code.hpp"

namespace knot::test {

// A random polyline in general position and the code it shows with random over/under.
struct RandomPolyline {
  core::GaussCode code;                   // normalised
  std::vector<Eigen::Vector2d> vertices;  // the string, start first
};

// A polyline with at least `minCrossings` crossings: 3 to 11 random points in the unit
// square between two ends at radius 3 (on the convex hull, hence in the outer face).
inline RandomPolyline randomPolyline(std::uint32_t seed, int minCrossings = 1) {
  std::mt19937 rng(seed);
  auto unit = [&rng]() { return static_cast<double>(rng()) / 4294967296.0; };
  for (;;) {
    const int inner = 3 + static_cast<int>(rng() % 9);
    std::vector<Eigen::Vector2d> v;
    const double a0 = 2 * M_PI * unit(), a1 = 2 * M_PI * unit();
    v.emplace_back(0.5 + 3 * std::cos(a0), 0.5 + 3 * std::sin(a0));
    for (int i = 0; i < inner; ++i) v.emplace_back(unit(), unit());
    v.emplace_back(0.5 + 3 * std::cos(a1), 0.5 + 3 * std::sin(a1));
    struct Hit {
      double at;
      int label;
    };
    std::vector<Hit> hits;
    int label = 0;
    const int n = static_cast<int>(v.size());
    for (int i = 0; i + 1 < n; ++i) {
      for (int j = i + 2; j + 1 < n; ++j) {
        const Eigen::Vector2d r = v[i + 1] - v[i], s = v[j + 1] - v[j], q = v[j] - v[i];
        const double den = r.x() * s.y() - r.y() * s.x();
        if (den == 0) continue;
        const double t = (q.x() * s.y() - q.y() * s.x()) / den;
        const double u = (q.x() * r.y() - q.y() * r.x()) / den;
        if (t <= 1e-9 || t >= 1 - 1e-9 || u <= 1e-9 || u >= 1 - 1e-9) continue;
        ++label;
        hits.push_back({i + t, label});
        hits.push_back({j + u, label});
      }
    }
    if (label < minCrossings) continue;
    std::sort(hits.begin(), hits.end(), [](const Hit& x, const Hit& y) { return x.at < y.at; });
    std::vector<bool> firstOver(static_cast<std::size_t>(label) + 1);
    for (int l = 1; l <= label; ++l) firstOver[static_cast<std::size_t>(l)] = rng() & 1u;
    std::vector<core::Pass> passes;
    std::set<int> seen;
    for (const Hit& h : hits) {
      const bool first = seen.insert(h.label).second;
      passes.push_back({h.label, first == firstOver[static_cast<std::size_t>(h.label)]});
    }
    return {core::GaussCode::fromPasses(passes).value().normalized(), v};
  }
}

}  // namespace knot::test
