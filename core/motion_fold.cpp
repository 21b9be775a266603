#include "core/motion_fold.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/polyline_geometry.hpp"

namespace knot::core {
namespace {

// Deterministic, roughly uniform directions on the unit sphere (Fibonacci lattice).
std::vector<Eigen::Vector3d> sphereDirections(int n) {
  std::vector<Eigen::Vector3d> dirs;
  const double golden = M_PI * (3 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1 - 2 * (i + 0.5) / n, rad = std::sqrt(1 - z * z), th = golden * i;
    dirs.emplace_back(rad * std::cos(th), rad * std::sin(th), z);
  }
  return dirs;
}

double diameterOf(const std::vector<Eigen::Vector3d>& c) {
  Eigen::Vector3d lo = c.front(), hi = c.front();
  for (const auto& p : c) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

}  // namespace

double suggestedRopeRadius(const std::vector<Eigen::Vector3d>& c) {
  double minD = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < c.size(); ++i)
    for (std::size_t j = i + 2; j + 1 < c.size(); ++j)
      minD = std::min(minD, segmentSegmentDistance(c[i], c[i + 1], c[j], c[j + 1]));
  const double cap = 0.02 * diameterOf(c);
  if (!std::isfinite(minD)) return cap;
  return std::min(cap, 0.3 * minD);
}

Result<Motion> foldSliding(const Lift& target, const FoldOptions& opt) {
  const std::vector<Eigen::Vector3d>& P = target.vertices;
  if (P.size() < 2) return Error::input("fold-sliding: the target chain is empty");
  auto cum = std::make_shared<std::vector<double>>(cumulativeLengths(P));
  const double L = cum->back();
  Motion m;
  m.kind = MotionKind::FoldSliding;
  m.target = target.code;
  m.ropeRadius = opt.ropeRadius > 0 ? opt.ropeRadius : suggestedRopeRadius(P);
  m.fingerRadius = m.ropeRadius;
  m.links = static_cast<int>(P.size()) - 1;
  m.fingersUsed = static_cast<int>(P.size());
  m.regrasps = 0;

  // The straight string waits on a feed line behind the first vertex, pointing where it
  // stays clearest of the target chain and its fingers.
  const Eigen::Vector3d v0 = P[0], first = (P[1] - P[0]).normalized();
  Eigen::Vector3d best = -first;
  double bestClear = -1;
  for (const Eigen::Vector3d& d : sphereDirections(256)) {
    if (d.dot(first) > -0.5) continue;  // leave the first link at an open angle
    const Eigen::Vector3d far = v0 + L * d;
    double clear = std::numeric_limits<double>::infinity();
    for (std::size_t j = 1; j + 1 < P.size(); ++j) clear = std::min(clear, segmentSegmentDistance(v0 + 1e-9 * d, far, P[j], P[j + 1]) + 0);
    for (std::size_t j = 2; j < P.size(); ++j) clear = std::min(clear, pointSegmentDistance(P[j], v0, far));
    if (clear > bestClear) {
      bestClear = clear;
      best = d;
    }
  }
  const Eigen::Vector3d feed = best;
  const double r = m.ropeRadius, rf = m.fingerRadius;
  auto pts = std::make_shared<std::vector<Eigen::Vector3d>>(P);

  auto stateAt = [pts, cum, L, feed, r, rf](double sigma) {
    const auto& Q = *pts;
    const auto& C = *cum;
    MotionState st;
    st.chain.push_back(Q[0] + (L - sigma) * feed);  // the string's start, on the feed line
    if (L - sigma > 1e-12) st.chain.push_back(Q[0]);
    for (std::size_t j = 1; j < Q.size() && C[j] < sigma; ++j) st.chain.push_back(Q[j]);
    const Eigen::Vector3d tip = pointAtLength(Q, C, sigma);
    if ((tip - st.chain.back()).norm() > 1e-12) st.chain.push_back(tip);
    if (st.chain.size() < 2) st.chain.push_back(tip);
    for (std::size_t j = 0; j < Q.size(); ++j) {
      FingerState f;
      f.id = static_cast<int>(j);
      f.pos = Q[j];
      // A finger closes on the string as its end arrives, then lets it slide through.
      f.holding = j == 0 || sigma >= C[j] - (r + rf);
      st.fingers.push_back(f);
    }
    return st;
  };
  for (std::size_t j = 0; j + 1 < P.size(); ++j) {
    const double a = (*cum)[j], b = (*cum)[j + 1];
    MotionPhase ph;
    ph.caption = "feed link " + std::to_string(j + 1) + " to finger " + std::to_string(j + 1);
    ph.duration = (b - a) / opt.speed;
    ph.state = [stateAt, a, b](double s) { return stateAt(a + s * (b - a)); };
    m.phases.push_back(ph);
  }
  return m;
}

}  // namespace knot::core
