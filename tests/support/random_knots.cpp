#include "support/random_knots.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

namespace knot::test {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = Kernel::Point_2;
using Rational = CGAL::Exact_rational;

constexpr double kPi = 3.14159265358979323846;

// How two non-adjacent segments of the projection meet.
enum class Meet { None, Cross, Degenerate };

Meet meet(const P2& p0, const P2& p1, const P2& q0, const P2& q1) {
  const int o1 = CGAL::orientation(p0, p1, q0), o2 = CGAL::orientation(p0, p1, q1);
  const int o3 = CGAL::orientation(q0, q1, p0), o4 = CGAL::orientation(q0, q1, p1);
  if (o1 * o2 > 0 || o3 * o4 > 0) return Meet::None;
  if (o1 == 0 || o2 == 0 || o3 == 0 || o4 == 0) {
    // A touching, a vertex on a segment or a collinear overlap: avoid all of them. (Two
    // collinear disjoint segments also land here, harmlessly: the draw is repeated.)
    return Meet::Degenerate;
  }
  return Meet::Cross;
}

// Crossings of segment (a, b) with the segments of `pts` (consecutive points), skipping
// segment index `skip` (the one adjacent to (a, b)); -1 if any contact is degenerate.
int countCrossings(const std::vector<P2>& pts, const P2& a, const P2& b, std::size_t skip) {
  int count = 0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    if (i == skip) continue;
    switch (meet(a, b, pts[i], pts[i + 1])) {
      case Meet::None: break;
      case Meet::Cross: ++count; break;
      case Meet::Degenerate: return -1;
    }
  }
  return count;
}

// Exact parameter along p0p1 of its crossing with q0q1.
Rational paramOn(const P2& p0, const P2& p1, const P2& q0, const P2& q1) {
  const Rational dx = Rational(p1.x()) - Rational(p0.x()), dy = Rational(p1.y()) - Rational(p0.y());
  const Rational ex = Rational(q1.x()) - Rational(q0.x()), ey = Rational(q1.y()) - Rational(q0.y());
  const Rational wx = Rational(q0.x()) - Rational(p0.x()), wy = Rational(q0.y()) - Rational(p0.y());
  return (wx * ey - wy * ex) / (dx * ey - dy * ex);
}

// Reads the Gauss code off the projection by comparing every pair of segments, with the
// site of each pass.
core::GaussCode readCode(const std::vector<Eigen::Vector3d>& poly, std::vector<core::PassSite>& sites) {
  std::vector<P2> p;
  for (const auto& v : poly) p.emplace_back(v.x(), v.y());
  struct Visit {
    std::size_t seg;
    Rational t;
    std::size_t crossing;
    bool over;
  };
  std::vector<Visit> visits;
  std::size_t crossing = 0;
  auto height = [&](std::size_t s, const Rational& t) -> Rational {
    return Rational(poly[s].z()) + t * (Rational(poly[s + 1].z()) - Rational(poly[s].z()));
  };
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    for (std::size_t j = i + 2; j + 1 < p.size(); ++j) {
      const Meet m = meet(p[i], p[i + 1], p[j], p[j + 1]);
      if (m == Meet::Degenerate) throw std::logic_error("randomKnot: degenerate projection");
      if (m == Meet::None) continue;
      const Rational ti = paramOn(p[i], p[i + 1], p[j], p[j + 1]);
      const Rational tj = paramOn(p[j], p[j + 1], p[i], p[i + 1]);
      const Rational zi = height(i, ti), zj = height(j, tj);
      if (zi == zj) throw std::logic_error("randomKnot: strands meet in 3D");
      visits.push_back({i, ti, crossing, zi > zj});
      visits.push_back({j, tj, crossing, zj > zi});
      ++crossing;
    }
  }
  std::sort(visits.begin(), visits.end(),
            [](const Visit& a, const Visit& b) { return std::tie(a.seg, a.t) < std::tie(b.seg, b.t); });
  std::vector<core::Pass> passes;
  sites.clear();
  for (const Visit& v : visits) {
    passes.push_back({static_cast<int>(v.crossing) + 1, v.over});
    sites.push_back({v.seg, CGAL::to_double(v.t)});
  }
  if (passes.empty()) return core::GaussCode();  // the unknotted string
  return core::GaussCode::fromPasses(passes).value().normalized();
}

}  // namespace

std::vector<Eigen::Vector2d> RandomKnot::projection() const {
  std::vector<Eigen::Vector2d> out;
  out.reserve(polygon.size());
  for (const auto& v : polygon) out.emplace_back(v.x(), v.y());
  return out;
}

std::vector<Eigen::Vector2d> RandomKnot::crossingsAtVertices() const {
  const std::vector<Eigen::Vector2d> p = projection();
  std::vector<std::vector<std::pair<double, Eigen::Vector2d>>> inserts(p.size());
  std::map<int, std::size_t> firstPass;  // label -> position of its first pass
  for (std::size_t i = 0; i < code.size(); ++i) firstPass.emplace(code[i].label, i);
  for (std::size_t i = 0; i < code.size(); ++i) {
    const core::PassSite& first = passes[firstPass.at(code[i].label)];
    // One rounded point per crossing, shared by both strands.
    const Eigen::Vector2d point = (1 - first.t) * p[first.segment] + first.t * p[first.segment + 1];
    inserts[passes[i].segment].emplace_back(passes[i].t, point);
  }
  std::vector<Eigen::Vector2d> out;
  for (std::size_t s = 0; s < p.size(); ++s) {
    out.push_back(p[s]);
    if (s + 1 == p.size()) break;
    std::sort(inserts[s].begin(), inserts[s].end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& x : inserts[s]) out.push_back(x.second);
  }
  return out;
}

RandomKnot randomKnot(int crossings, std::uint64_t seed, const RandomKnotOptions& options) {
  if (crossings < 0) throw std::invalid_argument("randomKnot: negative crossing count");
  SplitMix64 rng(seed);
  constexpr int kClosures = 8;
  constexpr int kMaxFailures = 2000;
  while (true) {
    std::vector<Eigen::Vector3d> poly = {{-3, 0, 0}};
    std::vector<P2> pts = {P2(-3, 0)};
    int have = 0, failures = 0;
    bool done = false;
    while (!done && failures < kMaxFailures) {
      // A candidate next vertex: a random step from the last one, inside the unit disk.
      const Eigen::Vector3d& last = poly.back();
      Eigen::Vector2d w;
      do {
        const double r = options.step * std::sqrt(rng.uniform()), a = rng.uniform(0, 2 * kPi);
        w = (poly.size() == 1 || options.family != RandomFamily::Walk
                 ? Eigen::Vector2d(rng.uniform(-1, 1), rng.uniform(-1, 1))
                 : Eigen::Vector2d(last.x() + r * std::cos(a), last.y() + r * std::sin(a)));
      } while (options.family != RandomFamily::Box && w.norm() >= 1.0);
      const P2 pw(w.x(), w.y());
      const std::size_t lastSeg = pts.size() - 2;  // segment ending at `last` (none if size 1)
      if (pts.size() >= 2 && CGAL::orientation(pts[pts.size() - 2], pts.back(), pw) == CGAL::COLLINEAR) {
        ++failures;
        continue;
      }
      const int added = countCrossings(pts, pts.back(), pw, pts.size() >= 2 ? lastSeg : pts.size());
      if (added < 0 || have + added > crossings) {
        ++failures;
        continue;
      }
      poly.emplace_back(w.x(), w.y(), rng.uniform(-1, 1));
      pts.push_back(pw);
      have += added;
      // Try to leave the disk now with exactly the missing crossings.
      const double offset = rng.uniform();
      for (int c = 0; c < kClosures && !done; ++c) {
        const double phi = 2 * kPi * (c + offset) / kClosures;
        const P2 e(3 * std::cos(phi), 3 * std::sin(phi));
        if (CGAL::orientation(pts[pts.size() - 2], pts.back(), e) == CGAL::COLLINEAR) continue;
        const int more = countCrossings(pts, pts.back(), e, pts.size() - 2);
        if (more >= 0 && have + more == crossings) {
          poly.emplace_back(e.x(), e.y(), 0.0);
          done = true;
        }
      }
    }
    if (!done) continue;  // stuck: start again (the generator state has moved on)
    RandomKnot k;
    k.polygon = std::move(poly);
    k.code = readCode(k.polygon, k.passes);
    if (k.code.crossingCount() != crossings) throw std::logic_error("randomKnot: crossing count mismatch");
    return k;
  }
}

const char* randomFamilyName(RandomFamily f) {
  switch (f) {
    case RandomFamily::Walk: return "walk";
    case RandomFamily::LongSegments: return "long";
    case RandomFamily::Box: return "box";
  }
  return "";
}

const std::vector<RandomFamily>& randomFamilies() {
  static const std::vector<RandomFamily> all = {RandomFamily::Walk, RandomFamily::LongSegments, RandomFamily::Box};
  return all;
}

std::string SweepCase::label() const {
  return std::string(randomFamilyName(family)) + " k=" + std::to_string(crossings) + " seed " + std::to_string(seed);
}

std::vector<SweepCase> sweepCases(const std::vector<int>& sizes, int perFamily) {
  std::vector<SweepCase> out;
  for (int k : sizes)
    for (RandomFamily f : randomFamilies())
      for (int s = 1; s <= perFamily; ++s) out.push_back({f, k, static_cast<std::uint64_t>(s)});
  return out;
}

RandomKnot randomKnot(const SweepCase& c) {
  RandomKnotOptions o;
  o.family = c.family;
  return randomKnot(c.crossings, c.seed, o);
}

}  // namespace knot::test
