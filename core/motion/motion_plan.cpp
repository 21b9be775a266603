#include "core/motion/motion_plan.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/weave/align.hpp"
#include "core/diagram/lift.hpp"
#include "core/motion/motion_fold.hpp"
#include "core/motion/motion_weave.hpp"
#include "core/weave/weaving.hpp"

namespace knot::core {

Result<MotionKind> parseMotionKind(const std::string& name) {
  for (MotionKind k :
       {MotionKind::FoldSliding, MotionKind::FoldFixed, MotionKind::Weave, MotionKind::Untangle})
    if (name == motionKindName(k)) return k;
  return Error::input("unknown motion '" + name + "' (fold-sliding, fold-fixed, weave or untangle)");
}

namespace {

// A target worth spreading before planning: the rope would be thinner than a thousandth
// of the configuration's size (0.3 × its clearance).
bool tooTight(const std::vector<Eigen::Vector3d>& chain) {
  return 0.3 * spreadFigures(chain).clearanceBefore < 1e-3;
}

// The rope a configuration carries relative to its size (suggestedRopeRadius: 0.3 × its
// clearance, at most 2 % of its diameter).
double ropeShare(const std::vector<Eigen::Vector3d>& chain) {
  return std::min(0.02, 0.3 * spreadFigures(chain).clearanceBefore);
}

// ALIGN's readable result is woven first when its rope is at least this much thicker
// (relative to its size) than the plain result's.
constexpr double kReadableRopeGain = 1.5;

// The share of its rope a weave or untangle is planned with when neither ALIGN result
// certifies with the whole rope.
constexpr double kThinnerRope = 0.6;

}  // namespace

Result<PlannedMotion> planMotion(MotionKind kind, const Diagram& diagram, double fps) {
  PlannedMotion out;
  out.fps = fps;
  const bool fold = kind == MotionKind::FoldSliding || kind == MotionKind::FoldFixed;
  WeaveResult w;
  AlignedDiagram aligned;
  if (fold) {
    auto lift = liftPolygonal(diagram);
    if (!lift) return lift.error();
    out.target = lift.value();
  } else {
    w = weaveBest(diagram.code);
    out.weaveRegrasps = w.regrasps();
    if (w.sequences.empty())
      return Error::input(std::string(motionKindName(kind)) +
                          ": the code has no weaving sequence to drag along a line");
    auto a = alignDiagram(diagram, w);
    if (!a) return a.error();
    aligned = a.value();
    out.target = aligned.lift;
    out.alignMethod = aligned.method;
  }
  // Spreads the target in place; false if spreading is impossible (it then stays).
  auto spreadTarget = [&]() {
    if (fold) {
      auto s = spreadLift(out.target, {}, &out.spreading);
      if (!s) return false;
      out.target = s.value();
    } else {
      auto s = spreadAligned(aligned, {}, &out.spreading);
      if (!s) return false;
      aligned = s.value();
      out.target = aligned.lift;
    }
    out.spread = true;
    return true;
  };
  // Weave and untangle: the rope the target carries (suggestedRopeRadius), or a share of
  // it on the last tries (below), for a target not too tight for a rope (tooTight).
  double ropeScale = 1;
  bool pullThrough = false;  // untangle: the fallback untanglePullThrough
  auto weaveOptions = [&]() {
    FoldOptions o;
    if (ropeScale < 1 && !tooTight(aligned.lift.vertices))
      o.ropeRadius = ropeScale * suggestedRopeRadius(aligned.lift.vertices);
    return o;
  };
  // Plans on the current target and certifies.
  auto planAndCertify = [&]() -> Result<std::pair<Motion, MotionCheckReport>> {
    Result<Motion> motion = Error::internal("no motion");
    MotionCheckReport report;
    switch (kind) {
      case MotionKind::FoldSliding:
        motion = foldSliding(out.target);
        break;
      case MotionKind::FoldFixed:
        motion = foldFixedCertified(out.target, fps, {}, &report);
        break;
      case MotionKind::Weave:
        motion = weaveMotion(aligned, w, weaveOptions());
        break;
      case MotionKind::Untangle:
        motion = pullThrough ? untanglePullThrough(aligned, w, weaveOptions()) : untangleMotion(aligned, w, weaveOptions());
        break;
    }
    if (!motion) return motion.error();
    if (kind != MotionKind::FoldFixed) {  // foldFixedCertified has certified it
      auto cert = certifyMotion(motion.value(), fps);
      if (!cert) return cert.error();
      report = cert.value();
    }
    return std::make_pair(motion.value(), report);
  };
  // The target as laid out first, unless it is too tight for a rope; then the other.
  auto planSpreadOrNot = [&]() -> Result<std::pair<Motion, MotionCheckReport>> {
    const Lift original = out.target;
    const AlignedDiagram originalAligned = aligned;
    const bool spreadFirst = tooTight(original.vertices);
    if (spreadFirst) spreadTarget();
    auto planned = planAndCertify();
    if (planned) return planned;
    const std::string first = planned.error().message;
    bool retry = false;
    if (spreadFirst) {
      out.target = original;
      aligned = originalAligned;
      out.spread = false;
      out.spreading = {};
      retry = true;
    } else {
      retry = spreadTarget();
    }
    if (!retry) return planned;
    planned = planAndCertify();
    if (planned) return planned;
    return Error::internal(first + (spreadFirst ? " (spread); as laid out: " : "; spread: ") + planned.error().message);
  };
  // Weave and untangle: ALIGN's plain result and its readable one (AlignOptions::readable:
  // relaxed with the drag line pinned, which gives the rope room where the straightening
  // squeezed the diagram against the line). The readable one is tried first when it
  // carries a rope kReadableRopeGain times as thick relative to its size (a thin rope is
  // hard to see and needs many certified states); else the plain one, which keeps the
  // layout's geometry. The other is tried if the first fails.
  std::optional<AlignedDiagram> readableAligned;
  if (!fold) {
    AlignOptions readable;
    readable.readable = true;
    auto a = alignDiagram(diagram, w, readable);
    if (a) readableAligned = a.value();
  }
  const AlignedDiagram plainAligned = aligned;
  auto useAligned = [&](const AlignedDiagram& a, bool relaxed) {
    aligned = a;
    out.target = aligned.lift;
    out.spread = false;
    out.spreading = {};
    out.relaxedAlign = relaxed;
    out.alignMethod = aligned.method;
  };
  const bool readableFirst =
      readableAligned && ropeShare(readableAligned->lift.vertices) >= kReadableRopeGain * ropeShare(plainAligned.lift.vertices);
  // Both targets, the first one first; for weave and untangle, once more with a rope of
  // kThinnerRope of the radius each carries when neither certifies (a near miss of the
  // loop, a post or a finger by a fraction of a diameter).
  auto planTargets = [&]() -> Result<std::pair<Motion, MotionCheckReport>> {
    if (!fold) useAligned(readableFirst ? *readableAligned : plainAligned, readableFirst);
    auto planned = planSpreadOrNot();
    if (!planned && !fold && (readableFirst || readableAligned)) {
      if (readableFirst) useAligned(plainAligned, false);
      else useAligned(*readableAligned, true);
      auto again = planSpreadOrNot();
      if (!again)
        return Error::internal(planned.error().message + (readableFirst ? "; plain ALIGN: " : "; readable ALIGN: ") +
                               again.error().message);
      planned = std::move(again);
    }
    return planned;
  };
  auto planned = planTargets();
  if (!planned && !fold) {
    ropeScale = kThinnerRope;
    auto thinner = planTargets();
    if (thinner) {
      planned = std::move(thinner);
      out.ropeThinned = true;
    } else if (kind == MotionKind::Untangle) {
      // §6's pulls (the weave played backwards) do not certify: pull the whole string out
      // through its own path instead, which keeps clear of itself by construction.
      ropeScale = 1;
      pullThrough = true;
      auto through = planTargets();
      if (!through)
        return Error::internal(planned.error().message + "; with a rope 0.6 as thick: " + thinner.error().message +
                               "; pulled through: " + through.error().message);
      planned = std::move(through);
      out.untangleMethod = "pull-through";
    } else {
      return Error::internal(planned.error().message + "; with a rope 0.6 as thick: " + thinner.error().message);
    }
  }
  if (!planned) return planned.error();
  if (kind == MotionKind::Untangle && out.untangleMethod.empty()) out.untangleMethod = "reverse-weave";
  out.motion = planned->first;
  out.statesChecked = planned->second.statesChecked;
  out.minClearance = planned->second.minClearance;
  return out;
}

namespace {
Json point(const Eigen::Vector3d& p) {
  Json a = Json::array();
  a.push(p.x());
  a.push(p.y());
  a.push(p.z());
  return a;
}
}  // namespace

Json motionJson(const PlannedMotion& pm) {
  const Motion& m = pm.motion;
  Json j = Json::object();
  j.set("motion", motionKindName(m.kind));
  j.set("fps", pm.fps);
  j.set("target_code", m.target.toString());
  j.set("links", m.links);
  j.set("fingers_used", m.fingersUsed);
  j.set("regrasps", m.regrasps);
  j.set("rope_radius", m.ropeRadius);
  j.set("certified", true);
  const double T = m.duration();
  const long frames = static_cast<long>(std::floor(T * pm.fps + 1e-9)) + 1;
  Json fr = Json::array();
  for (long n = 0; n < frames; ++n) {
    const double t = std::min(T, n / pm.fps);
    const MotionState st = m.at(t);
    Json f = Json::object();
    f.set("t", t);
    f.set("caption", m.captionAt(t));
    Json chain = Json::array();
    for (const auto& p : st.chain) chain.push(point(p));
    f.set("chain", chain);
    Json fingers = Json::array();
    for (const auto& fs : st.fingers) {
      Json o = Json::object();
      o.set("id", fs.id);
      o.set("pos", point(fs.pos));
      o.set("holding", fs.holding);
      fingers.push(o);
    }
    f.set("fingers", fingers);
    fr.push(f);
  }
  j.set("frames", fr);
  return j;
}

}  // namespace knot::core
