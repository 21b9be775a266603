#include "core/diagram/polyline_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace knot::core {

double segmentSegmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                              const Eigen::Vector3d& q1) {
  // Closest points of two segments (clamped line–line solution, then endpoint checks).
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 1e-300 && e <= 1e-300) return r.norm();
  if (a <= 1e-300) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-300) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-300 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  double best = (p0 + s * d1 - (q0 + t * d2)).norm();
  // Guard against round-off in near-parallel cases.
  best = std::min({best, pointSegmentDistance(p0, q0, q1), pointSegmentDistance(p1, q0, q1),
                   pointSegmentDistance(q0, p0, p1), pointSegmentDistance(q1, p0, p1)});
  return best;
}

Eigen::Vector3d closestPointOnSegment(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  return a + std::clamp(l2 > 0 ? (x - a).dot(ab) / l2 : 0.0, 0.0, 1.0) * ab;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> segmentSegmentClosestPoints(const Eigen::Vector3d& p0,
                                                                        const Eigen::Vector3d& p1,
                                                                        const Eigen::Vector3d& q0,
                                                                        const Eigen::Vector3d& q1) {
  // The four endpoint projections and the interior solution of the two lines; the closest.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> tries = {
      {p0, closestPointOnSegment(p0, q0, q1)},
      {p1, closestPointOnSegment(p1, q0, q1)},
      {closestPointOnSegment(q0, p0, p1), q0},
      {closestPointOnSegment(q1, p0, p1), q1}};
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), b = d1.dot(d2), c = d1.dot(r), f = d2.dot(r);
  const double denom = a * e - b * b;
  if (a > 1e-300 && e > 1e-300 && denom > 1e-300 * a * e) {
    const double s = (b * f - c * e) / denom, t = (a * f - b * c) / denom;
    if (s >= 0 && s <= 1 && t >= 0 && t <= 1) tries.push_back({p0 + s * d1, q0 + t * d2});
  }
  return *std::min_element(tries.begin(), tries.end(), [](const auto& x, const auto& y) {
    return (x.first - x.second).squaredNorm() < (y.first - y.second).squaredNorm();
  });
}

double polylineLength(const std::vector<Eigen::Vector3d>& chain) {
  double l = 0;
  for (std::size_t i = 1; i < chain.size(); ++i) l += (chain[i] - chain[i - 1]).norm();
  return l;
}

std::vector<double> cumulativeLengths(const std::vector<Eigen::Vector3d>& chain) {
  std::vector<double> cum(chain.size(), 0.0);
  for (std::size_t i = 1; i < chain.size(); ++i) cum[i] = cum[i - 1] + (chain[i] - chain[i - 1]).norm();
  return cum;
}

Eigen::Vector3d pointAtLength(const std::vector<Eigen::Vector3d>& chain, const std::vector<double>& cum, double s) {
  if (chain.empty()) return Eigen::Vector3d::Zero();
  if (s <= 0) return chain.front();
  if (s >= cum.back()) return chain.back();
  auto it = std::upper_bound(cum.begin(), cum.end(), s);
  std::size_t j = static_cast<std::size_t>(it - cum.begin());
  const double seg = cum[j] - cum[j - 1];
  const double u = seg > 0 ? (s - cum[j - 1]) / seg : 0.0;
  return (1 - u) * chain[j - 1] + u * chain[j];
}

}  // namespace knot::core

namespace knot::core {

std::vector<Eigen::Vector3d> pathWindow(const std::vector<Eigen::Vector3d>& path, const std::vector<double>& cum,
                                        double w, double len) {
  std::vector<Eigen::Vector3d> out{pointAtLength(path, cum, w)};
  const double end = w + len;
  for (std::size_t j = 0; j < path.size(); ++j)
    if (cum[j] > w + 1e-12 && cum[j] < end - 1e-12) out.push_back(path[j]);
  const Eigen::Vector3d last = pointAtLength(path, cum, end);
  if ((last - out.back()).norm() > 1e-12 || out.size() < 2) out.push_back(last);
  return out;
}

}  // namespace knot::core
