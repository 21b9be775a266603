#include "core/motion_plan.hpp"

#include <cmath>

#include "core/align.hpp"
#include "core/lift.hpp"
#include "core/motion_fold.hpp"
#include "core/motion_weave.hpp"
#include "core/weaving.hpp"

namespace knot::core {

Result<MotionKind> parseMotionKind(const std::string& name) {
  for (MotionKind k : {MotionKind::FoldSliding, MotionKind::FoldFixed, MotionKind::Weave, MotionKind::Untangle})
    if (name == motionKindName(k)) return k;
  return Error::input("unknown motion '" + name + "' (fold-sliding, fold-fixed, weave or untangle)");
}

Result<PlannedMotion> planMotion(MotionKind kind, const Diagram& diagram, double fps) {
  PlannedMotion out;
  out.fps = fps;
  Result<Motion> motion = Error::internal("no motion");
  if (kind == MotionKind::FoldSliding || kind == MotionKind::FoldFixed) {
    auto lift = liftPolygonal(diagram);
    if (!lift) return lift.error();
    out.target = lift.value();
    if (kind == MotionKind::FoldSliding) {
      motion = foldSliding(out.target);
    } else {
      motion = foldFixedCertified(out.target, fps);
    }
  } else {
    const WeaveResult w = weaveBest(diagram.code);
    out.weaveRegrasps = w.regrasps();
    if (w.sequences.empty())
      return Error::input(std::string(motionKindName(kind)) + ": the code has no weaving sequence to drag along a line");
    auto aligned = alignDiagram(diagram, w);
    if (!aligned) return aligned.error();
    out.target = aligned->lift;
    motion = kind == MotionKind::Weave ? weaveMotion(aligned.value(), w) : untangleMotion(aligned.value(), w);
  }
  if (!motion) return motion.error();
  auto cert = certifyMotion(motion.value(), fps);
  if (!cert) return cert.error();
  out.motion = motion.value();
  out.statesChecked = cert->statesChecked;
  out.minClearance = cert->minClearance;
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
