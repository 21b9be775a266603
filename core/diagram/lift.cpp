// Theorem 11 (paper §3.3): lifting a certified polygonal diagram to a simple 3D chain.
#include "core/diagram/lift.hpp"

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Gmpzf.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/diagram/certificate.hpp"

namespace knot::core {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMargin = 1.0;     // required height gap at a crossing in the linear program
constexpr double kMaxHeight = 8.0;  // heights the linear program may use, |z| ≤ kMaxHeight

// The height at a pass as a linear form in vertex heights: (vertex, coefficient) pairs.
std::vector<std::pair<std::size_t, double>> heightForm(const PassSite& s) {
  if (s.atVertex()) return {{s.segment, 1.0}};
  return {{s.segment, 1.0 - s.t}, {s.segment + 1, s.t}};
}

// One crossing's condition z(over) − z(under) ≥ kMargin as a linear form.
struct Gap {
  std::map<std::size_t, double> coef;
  double value(const std::vector<double>& z) const {
    double g = 0;
    for (const auto& [v, c] : coef) g += c * z[v];
    return g;
  }
};

std::vector<Gap> crossingGaps(const Diagram& d) {
  std::vector<Gap> gaps;
  const GaussCode& code = d.code;
  std::map<int, std::size_t> under;  // label -> position of its under pass
  for (std::size_t i = 0; i < code.size(); ++i) {
    if (!code[i].over) under[code[i].label] = i;
  }
  for (std::size_t i = 0; i < code.size(); ++i) {
    if (!code[i].over) continue;
    Gap g;
    for (const auto& [v, c] : heightForm(d.passes[i])) g.coef[v] += c;
    for (const auto& [v, c] : heightForm(d.passes[under.at(code[i].label)])) g.coef[v] -= c;
    gaps.push_back(std::move(g));
  }
  return gaps;
}

// Least L1 change of the heights of `free` vertices so that every gap in `gaps` touching
// them reaches kMargin, heights staying within ±kMaxHeight. False if there is none.
bool solveHeights(const std::vector<Gap>& gaps, const std::set<std::size_t>& free, std::vector<double>& z) {
  std::map<std::size_t, int> index;  // free vertex -> variable pair (2i: raise, 2i+1: lower)
  for (std::size_t v : free) index.emplace(v, static_cast<int>(index.size()));
  CGAL::Quadratic_program<double> lp(CGAL::LARGER, true, 0, false, 0);
  int row = 0;
  for (const Gap& g : gaps) {
    bool touches = false;
    for (const auto& [v, c] : g.coef) touches = touches || (free.count(v) && c != 0);
    if (!touches) continue;
    for (const auto& [v, c] : g.coef) {
      auto it = index.find(v);
      if (it == index.end() || c == 0) continue;
      lp.set_a(2 * it->second, row, c);
      lp.set_a(2 * it->second + 1, row, -c);
    }
    lp.set_b(row, kMargin - g.value(z));
    ++row;
  }
  for (const auto& [v, i] : index) {
    lp.set_c(2 * i, 1);
    lp.set_c(2 * i + 1, 1);
    // Bounded heights: a nearly contradictory system would otherwise be "solved" with
    // enormous heights that only rounding makes consistent.
    lp.set_u(2 * i, true, kMaxHeight - z[v]);
    lp.set_u(2 * i + 1, true, kMaxHeight + z[v]);
  }
  const auto sol = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
  if (!sol.is_optimal()) return false;
  std::vector<double> values;
  for (auto it = sol.variable_values_begin(); it != sol.variable_values_end(); ++it) values.push_back(CGAL::to_double(*it));
  values.resize(2 * index.size(), 0.0);
  for (const auto& [v, i] : index) z[v] += values[2 * i] - values[2 * i + 1];
  return true;
}

// Heights for every gap by the relaxation method for linear inequalities (Agmon; Motzkin
// and Schoenberg): each violated gap is projected onto, aiming a quarter above the margin,
// heights clamped to ±kMaxHeight, for at most `sweeps` sweeps. Floating point: the lift it
// gives is certified exactly afterwards. False if some gap is still short.
bool relaxHeights(const std::vector<Gap>& gaps, std::vector<double>& z, int sweeps) {
  const double target = 1.25 * kMargin;
  for (int s = 0; s < sweeps; ++s) {
    bool ok = true;
    for (const Gap& g : gaps) {
      const double value = g.value(z);
      if (value >= kMargin) continue;
      ok = false;
      double norm2 = 0;
      for (const auto& [v, c] : g.coef) norm2 += c * c;
      if (!(norm2 > 0)) return false;
      const double step = (target - value) / norm2;
      for (const auto& [v, c] : g.coef) z[v] = std::clamp(z[v] + step * c, -kMaxHeight, kMaxHeight);
    }
    if (ok) return true;
  }
  for (const Gap& g : gaps)
    if (g.value(z) < kMargin) return false;
  return true;
}

std::vector<Eigen::Vector3d> withHeights(const std::vector<Eigen::Vector2d>& xy, const std::vector<double>& z) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(xy.size());
  for (std::size_t i = 0; i < xy.size(); ++i) out.emplace_back(xy[i].x(), xy[i].y(), z[i]);
  return out;
}

// Segments a rounded subdivision point could break: those within rounding distance of a
// vertex they do not cross at (near-overlaps), and those of a crossing whose two strands'
// directions nearly coincide. Such diagrams are certified, but by margins of rounding
// size, so a point rounded onto their segments may change what the certificate sees.
std::vector<bool> fragileSegments(const Diagram& d) {
  const auto& v = d.vertices;
  const std::size_t n = v.size();
  std::vector<bool> fragile(n > 0 ? n - 1 : 0, false);
  if (n < 3) return fragile;
  Eigen::Vector2d lo = v[0], hi = v[0];
  for (const auto& p : v) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double delta = 1e-9 * (hi - lo).norm();
  // The vertex a pass is at (also when rounding left it just inside a segment), or n.
  auto vertexOf = [&](const PassSite& p) {
    if (p.atVertex() || p.t < 1e-9) return p.segment;
    return p.t > 1 - 1e-9 ? p.segment + 1 : n;
  };
  auto strand = [&](const PassSite& p, std::vector<std::size_t>& segs, std::vector<Eigen::Vector2d>& rays) {
    const std::size_t m = vertexOf(p);
    if (m != n && m > 0 && m + 1 < n) {
      segs = {m - 1, m};
      rays = {v[m - 1] - v[m], v[m + 1] - v[m]};
    } else {
      segs = {p.segment};
      const Eigen::Vector2d dir = v[p.segment + 1] - v[p.segment];
      rays = {dir, -dir};
    }
  };
  std::vector<std::vector<std::size_t>> allowed(n);  // other strands' segments at a vertex crossing
  std::map<int, std::size_t> first;
  for (std::size_t i = 0; i < d.code.size(); ++i) {
    auto [it, inserted] = first.emplace(d.code[i].label, i);
    if (inserted) continue;
    const PassSite &a = d.passes[it->second], &b = d.passes[i];
    std::vector<std::size_t> sa, sb;
    std::vector<Eigen::Vector2d> ra, rb;
    strand(a, sa, ra);
    strand(b, sb, rb);
    if (vertexOf(a) < n) allowed[vertexOf(a)].insert(allowed[vertexOf(a)].end(), sb.begin(), sb.end());
    if (vertexOf(b) < n) allowed[vertexOf(b)].insert(allowed[vertexOf(b)].end(), sa.begin(), sa.end());
    double sine = 1;
    for (const auto& x : ra) {
      for (const auto& y : rb) {
        if (x.dot(y) > 0) sine = std::min(sine, std::abs(x.x() * y.y() - x.y() * y.x()) / (x.norm() * y.norm()));
      }
    }
    if (sine < 1e-7) {
      for (std::size_t s : sa) fragile[s] = true;
      for (std::size_t s : sb) fragile[s] = true;
    }
  }
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
  std::vector<Box> points, segs;
  for (std::size_t i = 0; i < n; ++i) {
    points.emplace_back(CGAL::Bbox_2(v[i].x() - delta, v[i].y() - delta, v[i].x() + delta, v[i].y() + delta), i);
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    segs.emplace_back(CGAL::Bbox_2(std::min(v[i].x(), v[i + 1].x()), std::min(v[i].y(), v[i + 1].y()),
                                   std::max(v[i].x(), v[i + 1].x()), std::max(v[i].y(), v[i + 1].y())),
                      i);
  }
  CGAL::box_intersection_d(points.begin(), points.end(), segs.begin(), segs.end(), [&](const Box& pb, const Box& sb) {
    const std::size_t m = pb.info(), s = sb.info();
    if (s == m || s + 1 == m) return;
    if (std::find(allowed[m].begin(), allowed[m].end(), s) != allowed[m].end()) return;
    const Eigen::Vector2d dir = v[s + 1] - v[s];
    const double t = std::clamp((v[m] - v[s]).dot(dir) / dir.squaredNorm(), 0.0, 1.0);
    if ((v[m] - (v[s] + t * dir)).norm() >= delta) return;
    fragile[s] = true;
    if (m > 0) fragile[m - 1] = true;
    if (m + 1 < n) fragile[m] = true;
  });
  return fragile;
}

}  // namespace

// Theorem 11 (paper §3.3): z = ±1 at over/under passes, 0 at degree-2 vertices.
Result<Lift> liftPolygonal(const Diagram& diagram, bool exactFallback) {
  if (!diagram.certified) return Error::internal("lift: the diagram is not certified");
  const std::size_t n = diagram.vertices.size();
  std::vector<double> z(n, 0.0);
  for (std::size_t i = 0; i < diagram.passes.size(); ++i) {
    if (diagram.passes[i].atVertex()) z[diagram.passes[i].segment] = diagram.code[i].over ? 1.0 : -1.0;
  }
  // Lemma 9's rerouting puts some passes inside segments; re-solve the heights of the
  // vertices those crossings depend on, widening to their neighbours' crossings if needed.
  const std::vector<Gap> gaps = crossingGaps(diagram);
  // The paper's layout and ALIGN's have a few passes inside segments (Lemma 9's
  // rerouting, aligned crossings) and keep the least-change heights of the exact linear
  // program. Other drawings (the compact and minimal layouts put most crossings inside
  // segments) go to the relaxation method first: the exact program can take very long
  // on them.
  if ((diagram.method != "paper" && diagram.method != "aligned") || !exactFallback) {
    std::vector<double> trial = z;
    if (relaxHeights(gaps, trial, 2000)) return certifyLift(diagram, withHeights(diagram.vertices, trial), "polygonal");
    if (!exactFallback)
      return Error::internal("lift: the relaxation method found no heights within ±8 that put every over pass at "
                             "least 1 above its under pass");
  }
  std::set<std::size_t> free;
  for (const Gap& g : gaps) {
    if (g.value(z) >= kMargin) continue;
    for (const auto& [v, c] : g.coef) free.insert(v);
  }
  while (!free.empty()) {
    std::vector<double> trial = z;
    if (solveHeights(gaps, free, trial)) {
      z = std::move(trial);
      break;
    }
    std::set<std::size_t> wider = free;
    for (const Gap& g : gaps) {
      bool touches = false;
      for (const auto& [v, c] : g.coef) touches = touches || free.count(v);
      if (touches) {
        for (const auto& [v, c] : g.coef) wider.insert(v);
      }
    }
    if (wider.size() == free.size()) {
      return Error::internal("lift: no heights within ±8 on the diagram's vertices put every over pass at least 1 "
                             "above its under pass");
    }
    free = std::move(wider);
  }
  return certifyLift(diagram, withHeights(diagram.vertices, z), "polygonal");
}

namespace {

// How liftSmooth treats the fragile segments (see fragileSegments).
enum class FragileMode {
  Subdivide,    // like every other segment
  PassesOnly,   // no samples, but a vertex at each pass inside them
  Whole,        // kept whole: heights interpolate linearly between their ends
};

// One attempt at the smooth lift (certified), treating fragile segments as `mode` says.
Result<Lift> smoothLift(const Diagram& diagram, int samplesPerSegment, const std::vector<bool>& fragile,
                        FragileMode mode) {
  const auto& v = diagram.vertices;
  const std::size_t segments = diagram.segmentCount();
  const double step = 1.0 / samplesPerSegment;
  auto sampled = [&](std::size_t s) { return !fragile[s] || mode == FragileMode::Subdivide; };
  // A pass rounded off a vertex (t within 1e-9 of 0 or 1, as Lemma 9's extension points
  // leave them) is represented by that vertex: a vertex a rounding error away from it
  // would not move forward along the segment.
  auto inserted = [&](const PassSite& p) {
    return !p.atVertex() && p.t >= 1e-9 && p.t <= 1 - 1e-9 && (!fragile[p.segment] || mode != FragileMode::Whole);
  };
  // Points of the subdivision as (segment, t); passes inside segments become vertices.
  std::vector<std::vector<double>> ts(segments);
  for (std::size_t s = 0; s < segments; ++s) {
    for (int j = 0; j < (sampled(s) ? samplesPerSegment : 1); ++j) ts[s].push_back(j * step);
  }
  for (const PassSite& p : diagram.passes) {
    if (!inserted(p)) continue;
    auto& t = ts[p.segment];
    t.erase(std::remove_if(t.begin(), t.end(), [&](double x) { return x != 0.0 && std::abs(x - p.t) < 0.25 * step; }),
            t.end());
  }
  for (const PassSite& p : diagram.passes) {
    if (inserted(p)) ts[p.segment].push_back(p.t);
  }
  std::vector<double> segStart(segments + 1, 0.0);  // arc length at each diagram vertex
  for (std::size_t s = 0; s < segments; ++s) segStart[s + 1] = segStart[s] + (v[s + 1] - v[s]).norm();
  std::vector<Eigen::Vector2d> xy;
  std::vector<double> arc;
  for (std::size_t s = 0; s < segments; ++s) {
    std::sort(ts[s].begin(), ts[s].end());
    for (double t : ts[s]) {
      xy.push_back(t == 0.0 ? v[s] : Eigen::Vector2d(v[s] + t * (v[s + 1] - v[s])));
      arc.push_back(segStart[s] + t * (segStart[s + 1] - segStart[s]));
    }
  }
  xy.push_back(v.back());
  arc.push_back(segStart.back());
  // Heights along arc length: ±1 at passes, cosine blends to 0 midway and at the ends.
  std::vector<std::pair<double, double>> knots;  // (arc length, height) at passes
  for (std::size_t i = 0; i < diagram.passes.size(); ++i) {
    const PassSite& p = diagram.passes[i];
    knots.emplace_back(segStart[p.segment] + p.t * (segStart[p.segment + 1] - segStart[p.segment]),
                       diagram.code[i].over ? 1.0 : -1.0);
  }
  const double total = segStart.back();
  auto height = [&](double s) {
    if (knots.empty()) return 0.0;
    auto it = std::lower_bound(knots.begin(), knots.end(), std::make_pair(s, -2.0));
    if (it == knots.begin()) {
      const double s1 = knots.front().first;
      return s1 <= 0 ? knots.front().second : knots.front().second * (1 - std::cos(kPi * s / s1)) / 2;
    }
    if (it == knots.end()) {
      const double sl = knots.back().first, len = total - sl;
      return len <= 0 ? knots.back().second : knots.back().second * (1 + std::cos(kPi * (s - sl) / len)) / 2;
    }
    const auto& [sb, hb] = *it;
    const auto& [sa, ha] = *(it - 1);
    if (s == sb) return hb;
    const double u = (s - sa) / (sb - sa);
    return u <= 0.5 ? ha * (1 + std::cos(2 * kPi * u)) / 2 : hb * (1 + std::cos(2 * kPi * (1 - u))) / 2;
  };
  std::vector<double> z;
  z.reserve(arc.size());
  for (double s : arc) z.push_back(height(s));
  // Pass vertices carry exactly ±1 (the blend is evaluated at their arc length anyway).
  return certifyLift(diagram, withHeights(xy, z), "smooth");
}

}  // namespace

Result<Lift> liftSmooth(const Diagram& diagram, int samplesPerSegment) {
  if (!diagram.certified) return Error::internal("lift: the diagram is not certified");
  if (samplesPerSegment < 1) return Error::input("lift: samples per segment must be at least 1");
  // Subdivide everything; where that fails on a diagram certified only by rounding-size
  // margins, subdivide its fragile segments less (deterministic order of attempts).
  const std::vector<bool> fragile = fragileSegments(diagram);
  auto lift = smoothLift(diagram, samplesPerSegment, fragile, FragileMode::Subdivide);
  if (lift || std::find(fragile.begin(), fragile.end(), true) == fragile.end()) return lift;
  for (FragileMode mode : {FragileMode::PassesOnly, FragileMode::Whole}) {
    auto again = smoothLift(diagram, samplesPerSegment, fragile, mode);
    if (again) return again;
  }
  return lift;
}

}  // namespace knot::core
