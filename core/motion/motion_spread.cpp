#include "core/motion/motion_spread.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/diagram/certificate.hpp"
#include "core/diagram/polyline_geometry.hpp"

namespace knot::core {
namespace {

using Chain = std::vector<Eigen::Vector3d>;

double diameterOf(const Chain& c) {
  Eigen::Vector3d lo = c.front(), hi = c.front();
  for (const auto& p : c) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

Eigen::Vector3d closestOnSegment(const Eigen::Vector3d& x, const Eigen::Vector3d& a,
                                 const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((x - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

// Interior angle at vertex v (degrees).
double cornerAt(const Chain& c, std::size_t v) {
  const Eigen::Vector3d a = c[v - 1] - c[v], b = c[v + 1] - c[v];
  const double na = a.norm(), nb = b.norm();
  if (na <= 0 || nb <= 0) return 0;
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0)) * 180 / M_PI;
}

// The worst figures of a chain and what the greedy search compares.
struct Figures {
  double clearance = std::numeric_limits<double>::infinity();  // least non-adjacent distance / size
  double corner = 180;                                         // sharpest interior angle
  std::size_t a = 0, b = 0;                                    // the closest non-adjacent segments
  std::size_t v = 0;                                           // the sharpest corner
  double score = 0;    // min(clearance / target, corner / minCorner, 1)
  double deficit = 0;  // how far all pairs and corners are below target, summed
};

Figures figuresOf(const Chain& chain, const SpreadOptions& o) {
  Figures f;
  Chain flat;
  if (o.planar)
    for (const auto& p : chain) flat.emplace_back(p.x(), p.y(), 0.0);
  const Chain& c = o.planar ? flat : chain;
  const double size = diameterOf(c), want = o.targetClearance * size;
  const std::size_t n = c.size() - 1;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      const double d = segmentSegmentDistance(c[i], c[i + 1], c[j], c[j + 1]);
      if (o.planar && d <= 1e-12 * size) continue;  // they cross in projection
      if (d / size < f.clearance) f.clearance = d / size, f.a = i, f.b = j;
      if (d < want) f.deficit += (want - d) / want;
    }
  for (std::size_t v = 1; v < n; ++v) {
    const double th = cornerAt(c, v);
    if (th < f.corner) f.corner = th, f.v = v;
    if (th < o.minCornerDeg) f.deficit += (o.minCornerDeg - th) / o.minCornerDeg;
  }
  f.score = std::min({f.clearance / o.targetClearance, f.corner / o.minCornerDeg, 1.0});
  return f;
}

bool better(const Figures& x, const Figures& y) {
  if (x.score > y.score * (1 + 1e-9)) return true;
  return x.score >= y.score && x.deficit < y.deficit * (1 - 1e-9);
}

// A certified lift of the chain's own projection, or an error.
Result<std::pair<Diagram, Lift>> certifyChain(const GaussCode& code, const Chain& c,
                                              const std::string& method) {
  std::vector<Eigen::Vector2d> xy;
  for (const auto& p : c) xy.emplace_back(p.x(), p.y());
  auto d = certifyDiagram(code, xy, method);
  if (!d) return d.error();
  auto l = certifyLift(d.value(), c, method);
  if (!l) return l.error();
  return std::make_pair(d.value(), l.value());
}

// Moves that may improve the worst figure: (vertex, unit direction).
std::vector<std::pair<std::size_t, Eigen::Vector3d>> movesFor(const Chain& c, const Figures& f,
                                                              const SpreadOptions& o) {
  std::vector<std::pair<std::size_t, Eigen::Vector3d>> out;
  auto add = [&](std::size_t v, Eigen::Vector3d d) {
    if (std::find(o.pinned.begin(), o.pinned.end(), v) != o.pinned.end()) return;
    if (o.planar) d.z() = 0;
    if (d.norm() < 1e-300) return;
    out.emplace_back(v, d.normalized());
  };
  // Away from the other segment; across it in the plane when the two nearly meet.
  auto away = [&](std::size_t v, std::size_t s) {
    const Eigen::Vector3d x = c[v], q = closestOnSegment(x, c[s], c[s + 1]);
    const double size = diameterOf(c);
    if ((x - q).norm() > 1e-9 * size) add(v, x - q);
    const Eigen::Vector3d t = c[s + 1] - c[s];
    const Eigen::Vector3d perp(-t.y(), t.x(), 0);
    add(v, perp);
    add(v, -perp);
  };
  const bool pairWorst = f.clearance / o.targetClearance <= f.corner / o.minCornerDeg;
  if (pairWorst) {
    for (std::size_t v : {f.a, f.a + 1}) away(v, f.b);
    for (std::size_t v : {f.b, f.b + 1}) away(v, f.a);
  } else {
    const std::size_t v = f.v;
    const Eigen::Vector3d ua = (c[v - 1] - c[v]).normalized(), ub = (c[v + 1] - c[v]).normalized();
    add(v, -(ua + ub));               // the corner moves out of its wedge
    add(v - 1, c[v - 1] - c[v + 1]);  // or its neighbours move apart
    add(v + 1, c[v + 1] - c[v - 1]);
  }
  return out;
}

// The fallback moves: every vertex of the worst pair or corner along the axes.
std::vector<std::pair<std::size_t, Eigen::Vector3d>> axisMoves(const Figures& f, const SpreadOptions& o,
                                                               std::size_t n) {
  std::vector<std::size_t> vs;
  if (f.clearance / o.targetClearance <= f.corner / o.minCornerDeg)
    vs = {f.a, f.a + 1, f.b, f.b + 1};
  else
    vs = {f.v - 1, f.v, f.v + 1};
  std::vector<std::pair<std::size_t, Eigen::Vector3d>> out;
  for (std::size_t v : vs) {
    if (v > n || std::find(o.pinned.begin(), o.pinned.end(), v) != o.pinned.end()) continue;
    for (int k = 0; k < (o.planar ? 2 : 3); ++k)
      for (double sign : {1.0, -1.0}) out.emplace_back(v, sign * Eigen::Vector3d::Unit(k));
  }
  return out;
}

double stepBase(const Chain& c, std::size_t v) {
  double l = std::numeric_limits<double>::infinity();
  if (v > 0) l = std::min(l, (c[v] - c[v - 1]).norm());
  if (v + 1 < c.size()) l = std::min(l, (c[v + 1] - c[v]).norm());
  return l;
}

struct Spread {
  Diagram diagram;
  Lift lift;
  SpreadReport report;
};

Result<Spread> spread(const Lift& lift, const SpreadOptions& o) {
  if (lift.vertices.size() < 3) return Error::input("spread: the chain has fewer than two links");
  Chain c = lift.vertices;
  auto start = certifyChain(lift.code, c, lift.method);
  if (!start) return Error::internal("spread: the configuration is not certified: " + start.error().message);
  Spread out{start->first, start->second, {}};
  Figures f = figuresOf(c, o);
  out.report.clearanceBefore = f.clearance;
  out.report.cornerBefore = f.corner;
  while (out.report.moves < o.maxMoves && f.score < 1) {
    bool moved = false;
    auto moves = movesFor(c, f, o);
    for (const auto& m : axisMoves(f, o, c.size() - 1)) moves.push_back(m);
    for (std::size_t mi = 0; mi < moves.size() && !moved; ++mi) {
      const auto& [v, dir] = moves[mi];
      // Steps scale with the local feature: a squeezed pair needs small moves; a corner
      // opens by moves on the scale of its links.
      const bool pairWorst = f.clearance / o.targetClearance <= f.corner / o.minCornerDeg;
      const double base =
          pairWorst ? std::min(stepBase(c, v), 30 * f.clearance * diameterOf(c)) : stepBase(c, v);
      for (double frac : {0.3, 0.1, 0.03, 0.01, 0.003, 0.001}) {
        Chain trial = c;
        trial[v] += frac * base * dir;
        const Figures g = figuresOf(trial, o);
        if (!better(g, f)) continue;
        auto cert = certifyChain(lift.code, trial, lift.method);
        if (!cert) continue;
        c = std::move(trial);
        f = g;
        out.diagram = cert->first;
        out.lift = cert->second;
        ++out.report.moves;
        moved = true;
        break;
      }
    }
    if (!moved) break;
  }
  out.report.clearanceAfter = f.clearance;
  out.report.cornerAfter = f.corner;
  return out;
}

}  // namespace

SpreadReport spreadFigures(const std::vector<Eigen::Vector3d>& chain) {
  SpreadReport r;
  if (chain.size() < 3) return r;
  const Figures f = figuresOf(chain, SpreadOptions{});
  r.clearanceBefore = r.clearanceAfter = f.clearance;
  r.cornerBefore = r.cornerAfter = f.corner;
  return r;
}

Result<Lift> spreadLift(const Lift& lift, const SpreadOptions& options, SpreadReport* report) {
  auto s = spread(lift, options);
  if (!s) return s.error();
  if (report) *report = s->report;
  return s->lift;
}

std::vector<std::size_t> alignedLiftIndices(const AlignedDiagram& a) {
  const auto& chain = a.lift.vertices;
  std::vector<std::size_t> toLift(a.diagram.vertices.size(), 0);
  for (std::size_t i = 0, j = 0; i < a.diagram.vertices.size(); ++i) {
    while (j + 1 < chain.size() && (chain[j].head<2>() - a.diagram.vertices[i]).norm() > 1e-9) ++j;
    toLift[i] = j;
    if (j + 1 < chain.size()) ++j;
  }
  return toLift;
}

Result<AlignedDiagram> spreadAligned(const AlignedDiagram& aligned, SpreadOptions options,
                                     SpreadReport* report) {
  const auto toLift = alignedLiftIndices(aligned);
  const std::size_t b = toLift[aligned.stretchBegin], e = toLift[aligned.stretchEnd];
  for (std::size_t v = b; v <= e; ++v) options.pinned.push_back(v);
  auto s = spread(aligned.lift, options);
  if (!s) return s.error();
  if (report) *report = s->report;
  AlignedDiagram out = aligned;
  out.diagram = s->diagram;
  out.diagram.method = aligned.diagram.method;
  out.lift = s->lift;
  out.stretchBegin = b;
  out.stretchEnd = e;
  out.segments = out.diagram.vertices.size() - 1;
  return out;
}

}  // namespace knot::core
