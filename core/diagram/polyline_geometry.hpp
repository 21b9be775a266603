#pragma once
// Floating-point polyline geometry for metric checks (clearances, lengths). Topology is
// never decided here: that is the exact certificate's job.

#include <Eigen/Core>
#include <algorithm>
#include <utility>
#include <vector>

namespace knot::core {

// Smallest distance between segments [p0, p1] and [q0, q1].
double segmentSegmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                              const Eigen::Vector3d& q1);

// A closest pair of points of segments [p0, p1] and [q0, q1] (first on the first segment).
std::pair<Eigen::Vector3d, Eigen::Vector3d> segmentSegmentClosestPoints(const Eigen::Vector3d& p0,
                                                                        const Eigen::Vector3d& p1,
                                                                        const Eigen::Vector3d& q0,
                                                                        const Eigen::Vector3d& q1);

// The point of segment [a, b] closest to x.
Eigen::Vector3d closestPointOnSegment(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// Distance from point x to segment [a, b]. Inline: the motion certificate measures it
// millions of times.
inline double pointSegmentDistance(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  double t = l2 > 0 ? (x - a).dot(ab) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - x).norm();
}

// Total length of a polyline.
double polylineLength(const std::vector<Eigen::Vector3d>& chain);

// Arc length at each vertex (first is 0, last is the total length).
std::vector<double> cumulativeLengths(const std::vector<Eigen::Vector3d>& chain);

// The point at arc length s along the chain (clamped to the ends).
Eigen::Vector3d pointAtLength(const std::vector<Eigen::Vector3d>& chain, const std::vector<double>& cum, double s);

}  // namespace knot::core

namespace knot::core {

// The part of polyline `path` (with cumulative lengths `cum`) between arc lengths w and
// w + len, as a polyline: the configuration of a string of length len lying on the path
// (follow-the-leader motions move w).
std::vector<Eigen::Vector3d> pathWindow(const std::vector<Eigen::Vector3d>& path, const std::vector<double>& cum,
                                        double w, double len);

}  // namespace knot::core
