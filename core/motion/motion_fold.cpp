#include "core/motion/motion_fold.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "core/diagram/certificate.hpp"
#include "core/diagram/polyline_geometry.hpp"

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

Eigen::Vector3d feedDirection(const std::vector<Eigen::Vector3d>& P, double L) {
  const Eigen::Vector3d v0 = P[0], first = (P[1] - P[0]).normalized();
  Eigen::Vector3d best = -first;
  double bestClear = -1;
  for (const Eigen::Vector3d& d : sphereDirections(256)) {
    if (d.dot(first) > -0.5) continue;  // leave the first link at an open angle
    const Eigen::Vector3d far = v0 + L * d;
    double clear = std::numeric_limits<double>::infinity();
    for (std::size_t j = 1; j + 1 < P.size(); ++j)
      clear = std::min(clear, segmentSegmentDistance(v0 + 1e-9 * d, far, P[j], P[j + 1]));
    for (std::size_t j = 2; j < P.size(); ++j) clear = std::min(clear, pointSegmentDistance(P[j], v0, far));
    if (clear > bestClear) {
      bestClear = clear;
      best = d;
    }
  }
  return best;
}

double suggestedRopeRadius(const std::vector<Eigen::Vector3d>& c) {
  double minD = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < c.size(); ++i)
    for (std::size_t j = i + 2; j + 1 < c.size(); ++j)
      minD = std::min(minD, segmentSegmentDistance(c[i], c[i + 1], c[j], c[j + 1]));
  const double cap = 0.02 * diameterOf(c);
  if (!std::isfinite(minD)) return cap;
  return std::min(cap, 0.3 * minD);
}

Result<double> ropeRadiusFor(const std::vector<Eigen::Vector3d>& c, const FoldOptions& opt,
                             const std::string& motion) {
  if (opt.ropeRadius > 0) return opt.ropeRadius;
  const double r = suggestedRopeRadius(c), size = diameterOf(c);
  if (r >= kMinRopeRadiusRelative * size) return r;
  double minD = std::numeric_limits<double>::infinity();
  std::size_t a = 0, b = 0;
  for (std::size_t i = 0; i + 1 < c.size(); ++i)
    for (std::size_t j = i + 2; j + 1 < c.size(); ++j) {
      const double d = segmentSegmentDistance(c[i], c[i + 1], c[j], c[j + 1]);
      if (d < minD) minD = d, a = i, b = j;
    }
  std::ostringstream os;
  os.precision(3);
  os << motion << ": segments " << a << " and " << b << " of the configuration are " << minD / size
     << " of its size apart: too close for a rope of real thickness (the rope radius would be " << r / size
     << " of the size, below " << kMinRopeRadiusRelative << ")";
  return Error::internal(os.str());
}

Result<Motion> foldSliding(const Lift& target, const FoldOptions& opt) {
  const std::vector<Eigen::Vector3d>& P = target.vertices;
  if (P.size() < 2) return Error::input("fold-sliding: the target chain is empty");
  auto radius = ropeRadiusFor(P, opt, "fold-sliding");
  if (!radius) return radius.error();
  auto cum = std::make_shared<std::vector<double>>(cumulativeLengths(P));
  const double L = cum->back();
  Motion m;
  m.kind = MotionKind::FoldSliding;
  m.target = target.code;
  m.ropeRadius = radius.value();
  m.fingerRadius = 0.5 * m.ropeRadius;  // fingertips are thinner than the rope
  m.links = static_cast<int>(P.size()) - 1;
  m.fingersUsed = static_cast<int>(P.size());
  m.regrasps = 0;

  const Eigen::Vector3d feed = feedDirection(P, L);
  const double r = m.ropeRadius, rf = m.fingerRadius;
  auto pts = std::make_shared<std::vector<Eigen::Vector3d>>(P);

  // The string lies on the feed line followed by the target path, a window of length L
  // whose far end moves from the feed line onto the target (follow-the-leader).
  auto path = std::make_shared<std::vector<Eigen::Vector3d>>();
  path->push_back(P[0] + L * feed);
  path->insert(path->end(), P.begin(), P.end());
  auto pathCum = std::make_shared<std::vector<double>>(cumulativeLengths(*path));
  auto stateAt = [pts, cum, path, pathCum, L, r, rf](double sigma) {
    MotionState st;
    st.chain = pathWindow(*path, *pathCum, sigma, L);
    for (std::size_t j = 0; j < pts->size(); ++j) {
      FingerState f;
      f.id = static_cast<int>(j);
      f.pos = (*pts)[j];
      // A finger closes on the string as its end arrives, then lets it slide through.
      f.holding = j == 0 || sigma >= (*cum)[j] - (r + rf);
      st.fingers.push_back(f);
    }
    return st;
  };
  for (std::size_t j = 0; j + 1 < P.size(); ++j) {
    const double a = (*cum)[j], b = (*cum)[j + 1];
    MotionPhase ph;
    ph.caption = "feed link " + std::to_string(j + 1) + " to finger " + std::to_string(j + 1);
    // Finger j + 1 (counting from 0) is the (j + 2)-th; it closes as the string reaches it.
    ph.says = "The " + ordinal(static_cast<int>(j) + 2) + " finger grips the string as it slides through";
    ph.duration = (b - a) / opt.speed;
    ph.state = [stateAt, a, b](double s) { return stateAt(a + s * (b - a)); };
    m.phases.push_back(ph);
  }
  return m;
}

Result<Lift> cutAcuteCorners(const Lift& lift, double minAngleDeg) {
  const double cosMax = std::cos(minAngleDeg * M_PI / 180);
  for (double frac = 0.3; frac > 1e-4; frac *= 0.5) {
    const auto& P = lift.vertices;
    std::vector<Eigen::Vector3d> out{P.front()};
    bool changed = false;
    for (std::size_t i = 1; i + 1 < P.size(); ++i) {
      const Eigen::Vector3d a = P[i - 1] - P[i], b = P[i + 1] - P[i];
      const Eigen::Vector3d ua = a.normalized(), ub = b.normalized();
      const double cosAngle = ua.dot(ub);
      if (cosAngle <= cosMax) {
        out.push_back(P[i]);
        continue;
      }
      // A sharp corner becomes a chain of short chords, each turning by at most
      // 180° − minAngleDeg, along a quadratic Bézier arc inside the corner; a
      // crossing at the corner moves onto the arc at the same height.
      const double e = frac * std::min(a.norm(), b.norm());
      const Eigen::Vector3d p0 = P[i] + e * ua, p2 = P[i] + e * ub;
      const double turn = std::acos(std::clamp(-cosAngle, -1.0, 1.0));  // total turning angle
      const int pieces = std::max(2, static_cast<int>(std::ceil(turn / ((180 - minAngleDeg) * M_PI / 180))));
      for (int q = 0; q <= pieces; ++q) {
        const double u = double(q) / pieces;
        out.push_back((1 - u) * (1 - u) * p0 + 2 * u * (1 - u) * P[i] + u * u * p2);
      }
      changed = true;
    }
    out.push_back(P.back());
    if (!changed) return lift;
    std::vector<Eigen::Vector2d> xy;
    for (const auto& p : out) xy.emplace_back(p.x(), p.y());
    auto d = certifyDiagram(lift.code, xy, "rounded");
    if (!d) continue;
    auto l = certifyLift(d.value(), out, "rounded");
    if (l) return l;
  }
  return Error::internal("could not round the sharp corners of the lift without changing its diagram");
}

}  // namespace knot::core
