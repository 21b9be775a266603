// The motion certificate: continuous collision check, length, and the final knot.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/certificate.hpp"
#include "core/motion.hpp"
#include "core/polyline_geometry.hpp"

namespace knot::core {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;

std::string fmt(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

// Largest displacement of string material between two states, compared at equal arc
// length (the vertex count may change, as in follow-the-leader feeding).
double maxDisplacement(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  const auto ca = cumulativeLengths(a), cb = cumulativeLengths(b);
  std::vector<double> params(ca.begin(), ca.end());
  params.insert(params.end(), cb.begin(), cb.end());
  double m = 0;
  for (double s : params) m = std::max(m, (pointAtLength(a, ca, s) - pointAtLength(b, cb, s)).norm());
  return m;
}

double fingerMaxDisplacement(const MotionState& a, const MotionState& b) {
  double m = 0;
  for (const FingerState& fa : a.fingers)
    for (const FingerState& fb : b.fingers)
      if (fa.id == fb.id) m = std::max(m, (fa.pos - fb.pos).norm());
  return m;
}

struct Checker {
  const Motion& motion;
  const MotionCheckOptions& opt;
  double length0 = -1;
  std::vector<double> links0;
  MotionCheckReport report;  // minClearance: infinite until a non-adjacent pair is measured

  std::optional<Error> fail(double t, long frame, const std::string& what) const {
    std::ostringstream os;
    os << "motion certificate (" << motionKindName(motion.kind) << "): at t = " << fmt(t) << " s";
    if (frame >= 0) os << " (frame " << frame << ")";
    os << ": " << what;
    return Error::internal(os.str());
  }

  // Checks one state; `frame` is -1 for sub-steps between frames.
  std::optional<Error> check(const MotionState& st, double t, long frame) {
    ++report.statesChecked;
    const auto& c = st.chain;
    if (c.size() < 2) return fail(t, frame, "the string has fewer than two vertices");
    const double r = motion.ropeRadius, diameter = 2 * r;
    // Length.
    const double len = polylineLength(c);
    if (length0 < 0) length0 = len;
    if (std::abs(len - length0) > opt.lengthTolerance * length0)
      return fail(t, frame, "string length changed from " + fmt(length0) + " to " + fmt(len));
    if (motion.linkLengthsFixed) {
      std::vector<double> links;
      for (std::size_t i = 1; i < c.size(); ++i) links.push_back((c[i] - c[i - 1]).norm());
      if (links0.empty()) links0 = links;
      if (links.size() != links0.size()) return fail(t, frame, "the number of links changed with fixed fingers");
      for (std::size_t i = 0; i < links.size(); ++i)
        if (std::abs(links[i] - links0[i]) > opt.lengthTolerance * length0)
          return fail(t, frame, "link " + std::to_string(i) + " changed length from " + fmt(links0[i]) + " to " +
                                    fmt(links[i]));
    }
    // Self-clearance: points of the string at least four rope diameters apart along it
    // stay a rope diameter apart ("non-adjacent parts"; a polygonal corner sharper than
    // about 29° would break this at any rope radius).
    const auto cum = cumulativeLengths(c);
    const double minGap = 4 * diameter;
    const std::size_t n = c.size() - 1;
    double minClear = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        const double gap = cum[j] - cum[i + 1];
        Eigen::Vector3d a0 = c[i], a1 = c[i + 1], b0 = c[j], b1 = c[j + 1];
        double d;
        if (gap >= minGap) {
          d = segmentSegmentDistance(a0, a1, b0, b1);
        } else {
          // Only the parts of the two segments at least minGap apart along the string.
          const double need = minGap - gap;
          const double la = cum[i + 1] - cum[i], lb = cum[j + 1] - cum[j];
          d = std::numeric_limits<double>::infinity();
          if (la > need) d = std::min(d, segmentSegmentDistance(a0, a0 + (a1 - a0) * ((la - need) / la), b0, b1));
          if (lb > need) d = std::min(d, segmentSegmentDistance(a0, a1, b0 + (b1 - b0) * (need / lb), b1));
          if (!std::isfinite(d)) continue;
        }
        minClear = std::min(minClear, d);
        if (d < diameter * (1 - 1e-9))
          return fail(t, frame, "segments " + std::to_string(i) + " and " + std::to_string(j) +
                                    " of the string come within " + fmt(d) + " (rope diameter " + fmt(diameter) + ")");
      }
    }
    if (std::isfinite(minClear)) report.minClearance = std::min(report.minClearance, minClear / diameter);
    // Fingers: a holding finger grips the string; nothing else comes near a finger.
    const double rf = motion.fingerRadius;
    for (const FingerState& f : st.fingers) {
      double nearest = std::numeric_limits<double>::infinity();
      double gripAt = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double d = pointSegmentDistance(f.pos, c[i], c[i + 1]);
        if (d < nearest) {
          nearest = d;
          const Eigen::Vector3d ab = c[i + 1] - c[i];
          const double u = ab.squaredNorm() > 0 ? std::clamp((f.pos - c[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
          gripAt = cum[i] + u * ab.norm();
        }
      }
      if (f.holding && nearest > (r + rf) * 1.02)
        return fail(t, frame, "finger " + std::to_string(f.id) + " holds nothing: the string is " + fmt(nearest) +
                                  " away");
      const double window = minGap + rf;
      for (std::size_t i = 0; i < n; ++i) {
        // A holding finger is exempt from the string within `window` of its grip, along it.
        Eigen::Vector3d p0 = c[i], p1 = c[i + 1];
        if (f.holding) {
          const double s0 = cum[i], s1 = cum[i + 1], len = s1 - s0;
          const double lo = gripAt - window, hi = gripAt + window;
          if (s0 >= lo && s1 <= hi) continue;
          if (len > 0 && s0 < lo && s1 > hi) {
            // The window cuts the segment in two: check both ends' parts.
            const Eigen::Vector3d q0 = c[i] + (c[i + 1] - c[i]) * ((lo - s0) / len);
            const Eigen::Vector3d q1 = c[i] + (c[i + 1] - c[i]) * ((hi - s0) / len);
            const double d = std::min(pointSegmentDistance(f.pos, p0, q0), pointSegmentDistance(f.pos, q1, p1));
            if (d < (r + rf) * (1 - 1e-9))
              return fail(t, frame, "segment " + std::to_string(i) + " passes through finger " + std::to_string(f.id) +
                                        " (distance " + fmt(d) + ")");
            continue;
          }
          if (len > 0 && s1 > lo && s0 < lo) p1 = c[i] + (c[i + 1] - c[i]) * ((lo - s0) / len);
          if (len > 0 && s0 < hi && s1 > hi) p0 = c[i] + (c[i + 1] - c[i]) * ((hi - s0) / len);
        }
        const double d = pointSegmentDistance(f.pos, p0, p1);
        if (d < (r + rf) * (1 - 1e-9))
          return fail(t, frame, "segment " + std::to_string(i) + " passes through finger " + std::to_string(f.id) +
                                    " (distance " + fmt(d) + ")");
      }
    }
    // Fixtures: the string may rest against a post or rod but never pass through it.
    for (std::size_t fi = 0; fi < st.fixtures.size(); ++fi) {
      const Fixture& fx = st.fixtures[fi];
      for (std::size_t i = 0; i < n; ++i) {
        const double d = segmentSegmentDistance(fx.a, fx.b, c[i], c[i + 1]);
        if (d < (r + fx.radius) * (1 - 1e-6))
          return fail(t, frame, "segment " + std::to_string(i) + " passes through " +
                                    (fx.kind == Fixture::Kind::Post ? "post " : "rod ") + std::to_string(fi) +
                                    " (distance " + fmt(d) + ")");
      }
    }
    return std::nullopt;
  }
};

// Exact: true if the projection of the chain to z = 0 has no self-intersection.
bool projectionIsSimple(const std::vector<Eigen::Vector3d>& c, std::string& why) {
  std::vector<K::Segment_2> s;
  for (std::size_t i = 1; i < c.size(); ++i)
    s.emplace_back(K::Point_2(c[i - 1].x(), c[i - 1].y()), K::Point_2(c[i].x(), c[i].y()));
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      if (!CGAL::do_intersect(s[i], s[j])) continue;
      if (j == i + 1) {
        // Adjacent segments may only share their common vertex.
        auto x = CGAL::intersection(s[i], s[j]);
        if (x && boost::get<K::Point_2>(&*x)) continue;
      }
      why = "segments " + std::to_string(i) + " and " + std::to_string(j) + " still cross in projection";
      return false;
    }
  }
  return true;
}

}  // namespace

Result<MotionCheckReport> certifyMotion(const Motion& m, double fps, const MotionCheckOptions& opt) {
  if (m.phases.empty()) return Error::internal("motion certificate: the motion has no phases");
  if (!(fps > 0)) return Error::input("motion certificate: fps must be positive");
  Checker ck{m, opt, -1, {}, MotionCheckReport{0, std::numeric_limits<double>::infinity()}};
  const double T = m.duration();
  const long frames = static_cast<long>(std::floor(T * fps + 1e-9)) + 1;
  const double maxStep = opt.maxStepFraction * m.ropeRadius;

  MotionState prev = m.at(0);
  if (auto e = ck.check(prev, 0, 0)) return *e;
  for (long f = 1; f <= frames; ++f) {
    const double t1 = std::min(T, f / fps);
    const double t0 = (f - 1) / fps;
    if (t0 >= T) break;
    // Refine [t0, t1] until consecutive states move at most maxStep.
    std::vector<std::pair<double, MotionState>> stack{{t1, m.at(t1)}};
    double tcur = t0;
    int guard = 0;
    while (!stack.empty()) {
      auto [tn, sn] = stack.back();
      const double d = std::max(maxDisplacement(prev.chain, sn.chain), fingerMaxDisplacement(prev, sn));
      if (d > maxStep) {
        if (tn - tcur <= 1e-9 || ++guard > 4000000) {
          std::ostringstream os;
          os << "motion certificate (" << motionKindName(m.kind) << "): at t = " << fmt(tcur)
             << " s: the string jumps by " << fmt(d) << " in " << fmt(tn - tcur) << " s (not continuous)";
          return Error::internal(os.str());
        }
        const double tm = 0.5 * (tcur + tn);
        stack.push_back({tm, m.at(tm)});
        continue;
      }
      stack.pop_back();
      const bool isFrame = stack.empty() && tn == t1 && t1 == f / fps;
      if (auto e = ck.check(sn, tn, isFrame ? f : -1)) return *e;
      prev = std::move(sn);
      tcur = tn;
    }
  }
  // No pair of non-adjacent parts was ever measured (a string too short to meet itself).
  if (!std::isfinite(ck.report.minClearance)) ck.report.minClearance = 0;
  // The right knot, decided exactly.
  const MotionState last = m.at(T);
  if (m.finalIsUnknot) {
    std::string why;
    if (!projectionIsSimple(last.chain, why))
      return Error::internal("motion certificate: the final frame is not untangled: " + why);
    return ck.report;
  }
  std::vector<Eigen::Vector2d> xy;
  for (const auto& p : last.chain) xy.emplace_back(p.x(), p.y());
  auto d = certifyDiagram(m.target, xy, "motion-final");
  if (!d) return Error::internal("motion certificate: the final frame does not show " + m.target.toString() + ": " +
                                 d.error().message);
  auto l = certifyLift(d.value(), last.chain, "motion-final");
  if (!l) return Error::internal("motion certificate: the final frame's heights are wrong: " + l.error().message);
  return ck.report;
}

}  // namespace knot::core
