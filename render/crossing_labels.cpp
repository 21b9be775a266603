#include "render/crossing_labels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace knot::render {

using Eigen::Vector2d;

namespace {

constexpr double kPi = 3.14159265358979323846;

// An axis-aligned box by centre and half size.
struct Box {
  Vector2d centre, half;
};

double pointSegmentDistance(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double pointBoxDistance(const Vector2d& p, const Box& b) {
  const Vector2d d = ((p - b.centre).cwiseAbs() - b.half).cwiseMax(0.0);
  return d.norm();
}

// Whether segment ab meets the closed box (Liang–Barsky clipping).
bool segmentMeetsBox(const Vector2d& a, const Vector2d& b, const Box& box) {
  double t0 = 0, t1 = 1;
  const Vector2d d = b - a, lo = box.centre - box.half, hi = box.centre + box.half;
  for (int i = 0; i < 2; ++i) {
    if (d[i] == 0) {
      if (a[i] < lo[i] || a[i] > hi[i]) return false;
      continue;
    }
    double ta = (lo[i] - a[i]) / d[i], tb = (hi[i] - a[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// Distance between segment ab and a box; 0 if they meet. For disjoint convex shapes the
// distance is attained at a corner of one of them.
double segmentBoxDistance(const Vector2d& a, const Vector2d& b, const Box& box) {
  if (segmentMeetsBox(a, b, box)) return 0;
  double best = std::min(pointBoxDistance(a, box), pointBoxDistance(b, box));
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      best = std::min(
          best, pointSegmentDistance(box.centre + Vector2d(sx * box.half.x(), sy * box.half.y()), a, b));
  return best;
}

double boxBoxDistance(const Box& a, const Box& b) {
  const Vector2d d = ((a.centre - b.centre).cwiseAbs() - a.half - b.half).cwiseMax(0.0);
  return d.norm();
}

// A uniform grid of the polyline's segments, for the ones near a point.
class SegmentBuckets {
 public:
  SegmentBuckets(const std::vector<Vector2d>& v, double cell) : v_(v), cell_(cell) {
    for (const auto& p : v) box_.extend(p);
    nx_ = std::max(1, static_cast<int>(std::ceil(box_.sizes().x() / cell_)) + 1);
    ny_ = std::max(1, static_cast<int>(std::ceil(box_.sizes().y() / cell_)) + 1);
    cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
    for (std::size_t i = 0; i + 1 < v.size(); ++i) {
      const Vector2d lo = v[i].cwiseMin(v[i + 1]), hi = v[i].cwiseMax(v[i + 1]);
      for (int y = cy(lo.y()); y <= cy(hi.y()); ++y)
        for (int x = cx(lo.x()); x <= cx(hi.x()); ++x) cells_[at(x, y)].push_back(i);
    }
  }

  // Segments filed within `radius` (in the box sense) of p, each once.
  std::vector<std::size_t> near(const Vector2d& p, double radius) const {
    std::vector<std::size_t> out;
    if (v_.size() < 2) return out;
    for (int y = cy(p.y() - radius); y <= cy(p.y() + radius); ++y)
      for (int x = cx(p.x() - radius); x <= cx(p.x() + radius); ++x)
        out.insert(out.end(), cells_[at(x, y)].begin(), cells_[at(x, y)].end());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

 private:
  int cx(double x) const {
    return std::clamp(static_cast<int>(std::floor((x - box_.min().x()) / cell_)), 0, nx_ - 1);
  }
  int cy(double y) const {
    return std::clamp(static_cast<int>(std::floor((y - box_.min().y()) / cell_)), 0, ny_ - 1);
  }
  std::size_t at(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x);
  }

  const std::vector<Vector2d>& v_;
  double cell_;
  Eigen::AlignedBox2d box_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::size_t>> cells_;
};

}  // namespace

std::vector<Vector2d> placeCrossingLabels(const DiagramDrawing& drawing,
                                          const std::vector<Vector2d>& polyline, const LabelBoxSize& size,
                                          const std::vector<std::pair<Vector2d, Vector2d>>& avoid,
                                          const LabelFrameTest& inFrame) {
  std::vector<Vector2d> out;
  out.reserve(drawing.crossings.size());
  const double strokeHalf = drawing.strokeWidth / 2;
  const double endRadius = drawing.strokeWidth;  // the end markers' discs
  const double margin = std::max(size.margin, 0.0);
  double widest = size.halfHeight;
  for (const CrossingMark& m : drawing.crossings)
    widest = std::max(widest, size.digitHalfWidth * static_cast<double>(std::to_string(m.label).size()));
  // Candidates: rings from just clear of the crossing's strokes out to a few label sizes,
  // and twice as far for a label that finds no spot clear of the other labels in them.
  constexpr int kDirections = 48, kRings = 12, kFarRings = 2 * kRings;
  const double step = 0.35 * std::max(widest, 1e-12);
  const double reach = strokeHalf + margin + widest + kRings * step;
  const double farReach = strokeHalf + margin + widest + kFarRings * step;
  const SegmentBuckets buckets(polyline, std::max(reach, 1e-12));
  std::vector<Vector2d> crossingPoints;
  for (const CrossingMark& m : drawing.crossings) crossingPoints.push_back(m.point);
  std::vector<Box> placed;
  for (const auto& [centre, half] : avoid) placed.push_back({centre, half});

  for (const CrossingMark& m : drawing.crossings) {
    const Vector2d half(size.digitHalfWidth * static_cast<double>(std::to_string(m.label).size()),
                        size.halfHeight);
    const double r0 = strokeHalf + margin + std::min(half.x(), half.y());
    // The strokes near the rings; those near the far rings only for a number that needs them.
    std::vector<std::size_t> segs = buckets.near(m.point, reach + half.norm() + strokeHalf + margin);
    bool farSegs = false;
    auto needFar = [&](int ring) {
      if (ring <= kRings || farSegs) return;
      segs = buckets.near(m.point, farReach + half.norm() + strokeHalf + margin);
      farSegs = true;
    };
    // Room from the strokes and end markers, and from the labels and boxes placed.
    struct Room {
      double strokes, labels;
      double least() const { return std::min(strokes, labels); }
    };
    auto room = [&](const Box& b) {
      Room r{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
      for (std::size_t i : segs)
        r.strokes = std::min(r.strokes, segmentBoxDistance(polyline[i], polyline[i + 1], b) - strokeHalf);
      for (const Vector2d& e : {drawing.start, drawing.end})
        r.strokes = std::min(r.strokes, pointBoxDistance(e, b) - endRadius);
      for (const Box& p : placed) r.labels = std::min(r.labels, boxBoxDistance(p, b));
      return r;
    };
    // Without a clear candidate: one clear of the other labels comes first (a number over
    // a stroke keeps its halo and stays readable, two numbers on each other are neither),
    // then the most room.
    auto fallbackRank = [&](const Room& r) { return std::pair(r.labels >= margin, r.least()); };
    auto ownCrossing = [&](const Vector2d& c) {
      const double own = (c - m.point).norm();
      for (const Vector2d& q : crossingPoints)
        if (q != m.point && (c - q).norm() <= own) return false;
      return true;
    };
    Vector2d best = m.point + m.labelDirection * (r0 + half.y());
    double bestRoom = -std::numeric_limits<double>::infinity();
    std::pair<bool, double> bestFallback{false, -std::numeric_limits<double>::infinity()};
    bool found = false;
    // The candidate box on ring `ring` in direction i (0: the widest free angle's bisector,
    // then every direction around), pushed out along it until its near edge, not its
    // centre, is the ring's radius away.
    auto candidate = [&](int ring, int i) {
      const double r = r0 + ring * step;
      const double a = i == 0 ? std::atan2(m.labelDirection.y(), m.labelDirection.x()) : 2 * kPi * (i - 1) / kDirections;
      const Vector2d u(std::cos(a), std::sin(a));
      const double extent = std::abs(u.x()) * half.x() + std::abs(u.y()) * half.y();
      return Box{m.point + u * (r - std::min(half.x(), half.y()) + extent), half};
    };
    for (int ring = 0; !found && (ring <= kRings || (!bestFallback.first && ring <= kFarRings)); ++ring) {
      needFar(ring);
      for (int i = 0; i < kDirections + 1; ++i) {
        const Box b = candidate(ring, i);
        if (!ownCrossing(b.centre) || (inFrame && !inFrame(b.centre, b.half))) continue;
        const Room free = room(b);
        const bool clear = free.least() >= margin;
        if (clear && (!found || free.least() > bestRoom)) {
          found = true;
          best = b.centre;
          bestRoom = free.least();
        } else if (!found && !clear && fallbackRank(free) > bestFallback) {
          best = b.centre;
          bestFallback = fallbackRank(free);
        }
      }
    }
    // Crossings closer together than their numbers: no spot nearer this crossing than the
    // other is clear of the other's number, and one would hide the other. The nearest ring
    // with a spot clear of the numbers gives it, though nearer another crossing.
    for (int ring = 0; !found && !bestFallback.first && ring <= kFarRings; ++ring) {
      needFar(ring);
      for (int i = 0; i < kDirections + 1; ++i) {
        const Box b = candidate(ring, i);
        if (inFrame && !inFrame(b.centre, b.half)) continue;
        const Room free = room(b);
        if (free.labels >= margin && fallbackRank(free) > bestFallback) {
          best = b.centre;
          bestFallback = fallbackRank(free);
        }
      }
    }
    out.push_back(best);
    placed.push_back({best, half});
  }
  return out;
}

}  // namespace knot::render
