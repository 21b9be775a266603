#include "core/motion/motion.hpp"

#include <Eigen/Geometry>
#include <algorithm>

namespace knot::core {

double Motion::duration() const {
  double d = 0;
  for (const MotionPhase& p : phases) d += p.duration;
  return d;
}

namespace {
// The phase active at time t and the local parameter s in [0, 1].
std::pair<std::size_t, double> locate(const Motion& m, double t) {
  if (m.phases.empty()) return {0, 0};
  double start = 0;
  for (std::size_t i = 0; i < m.phases.size(); ++i) {
    const double d = m.phases[i].duration;
    if (t < start + d || i + 1 == m.phases.size()) {
      double s = d > 0 ? (t - start) / d : 1.0;
      return {i, std::clamp(s, 0.0, 1.0)};
    }
    start += d;
  }
  return {m.phases.size() - 1, 1.0};
}
}  // namespace

MotionState Motion::at(double t) const {
  if (phases.empty()) return {};
  auto [i, s] = locate(*this, std::clamp(t, 0.0, duration()));
  return phases[i].state(s);
}

std::string Motion::captionAt(double t) const {
  if (phases.empty()) return {};
  return phases[locate(*this, std::clamp(t, 0.0, duration())).first].caption;
}

std::string ordinal(int n) {
  static const char* words[] = {"zeroth", "first", "second", "third", "fourth", "fifth", "sixth",
                                "seventh", "eighth", "ninth", "tenth", "eleventh", "twelfth"};
  if (n >= 0 && n <= 12) return words[n];
  const int tens = (n / 10) % 10, units = n % 10;
  const char* suffix = tens == 1 ? "th" : units == 1 ? "st" : units == 2 ? "nd" : units == 3 ? "rd" : "th";
  return std::to_string(n) + suffix;
}

double ropeDiameterShare(const Motion& m) {
  if (!(m.duration() > 0)) return 0;
  Eigen::AlignedBox2d box;
  for (const Eigen::Vector3d& p : m.at(m.finalIsUnknot ? 0.0 : m.duration()).chain) box.extend(p.head<2>());
  if (box.isEmpty()) return 0;
  const double size = box.sizes().maxCoeff();
  return size > 0 ? 2 * m.ropeRadius / size : 0;
}

const char* motionKindName(MotionKind k) {
  switch (k) {
    case MotionKind::FoldSliding: return "fold-sliding";
    case MotionKind::FoldFixed: return "fold-fixed";
    case MotionKind::Weave: return "weave";
    case MotionKind::Untangle: return "untangle";
  }
  return "";
}

}  // namespace knot::core
