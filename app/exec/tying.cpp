#include "app/exec/tying.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "render/camera.hpp"
#include "core/base/plural.hpp"

namespace knot::app {

using core::Error;
using core::Result;

const std::vector<std::string>& tyingMotionNames() {
  static const std::vector<std::string> names = {"fold-sliding", "fold-fixed", "weave", "untangle"};
  return names;
}

bool isTyingMotion(const std::string& name) {
  const auto& n = tyingMotionNames();
  return std::find(n.begin(), n.end(), name) != n.end();
}

std::vector<std::string> tyingMotionParams() { return {"angle", "hold", "framing"}; }

Result<void> planTyingMotion(const AnimateOptions& o, MotionPlan& plan) {
  if (!o.tying)
    return Error::internal("motion '" + o.motion + "' ties the current knot, but no motion was planned for it");
  const core::Motion& m = *o.tying;
  auto it = o.params.find("hold");
  const double hold = it == o.params.end() ? 1.0 : it->second;
  if (hold < 0 || hold > 3600) return Error::input("hold must be between 0 and 3600 seconds");
  const double d = m.duration();
  if (!(d > 0)) return Error::internal("motion '" + o.motion + "' has no duration");
  plan.motion = m;
  plan.duration = d + hold;
  plan.motionShare = d / (d + hold);
  plan.loop = false;
  // Each phase's caption is a named keyframe, in the motion's own time (planAnimation
  // moves them onto the timeline once the frame count is known).
  double start = 0;
  for (const core::MotionPhase& p : m.phases) {
    if (!p.caption.empty()) plan.motionKeyframes.push_back({p.caption, start, "", 0});
    start += p.duration;
  }
  // The held final state says what it shows.
  if (hold > 0)
    plan.motionKeyframes.push_back(
        {m.finalIsUnknot ? "untangled" : "tied: " + m.target.toString(), d, "", 0});
  // framing=follow (the default, 1) unless camera keys place the camera themselves.
  plan.followCamera = o.framing.value_or(Framing::Follow) == Framing::Follow && o.cameraKeys.empty();
  auto angle = o.params.find("angle");
  if (angle != o.params.end() && angle->second != 0) {
    core::PathWindow w;
    w.easing = core::Easing::EaseInOut;
    plan.camera.paths.push_back(core::OrbitPath{angle->second, w});
  }
  return core::success();
}

AnimateOptions optionsForEarlyCheck(const AnimateOptions& o) {
  AnimateOptions out = o;
  // Camera keys without a distance get the fitted one later; any will do here.
  for (core::CameraKey& k : out.cameraKeys)
    if (k.pose.distance <= 0) k.pose.distance = 1;
  if (!isTyingMotion(o.motion) || o.tying) return out;
  core::Motion placeholder;
  core::MotionPhase phase;
  phase.duration = 10;
  phase.state = [](double) { return core::MotionState{}; };
  placeholder.phases.push_back(phase);
  out.tying = std::make_shared<const core::Motion>(std::move(placeholder));
  if (!o.frames && !o.duration) out.range.reset();
  return out;
}

namespace {

// Time of the last frame, and the timeline time at which the motion ends.
double motionEnd(const AnimationPlan& plan) {
  const double last = std::max(0, plan.timeline.frameCount - 1) / plan.timeline.fps;
  return last * plan.motionShare;
}

}  // namespace

double motionTimeAt(const AnimationPlan& plan, double t) {
  if (!plan.motion) return 0;
  const double d = plan.motion->duration();
  const double end = motionEnd(plan);
  if (!(end > 0)) return t > 0 ? d : 0;
  return d * core::applyEasing(plan.easing, std::clamp(t / end, 0.0, 1.0));
}

double timelineTimeOf(const AnimationPlan& plan, double motionTime) {
  if (!plan.motion) return 0;
  const double d = plan.motion->duration();
  const double end = motionEnd(plan);
  const double s = d > 0 ? std::clamp(motionTime / d, 0.0, 1.0) : 0;
  // The easings are monotone: bisection finds u with ease(u) = s.
  double lo = 0, hi = 1;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (core::applyEasing(plan.easing, mid) < s ? lo : hi) = mid;
  }
  return end * 0.5 * (lo + hi);
}

TyingSetup prepareTying(core::PlannedMotion planned, const render::ViewOptions& view) {
  TyingSetup s;
  s.planned = std::move(planned);
  s.motion = std::make_shared<const core::Motion>(s.planned.motion);
  s.stage = render::motionStage(*s.motion);
  s.bounds = render::motionBoundsScene(*s.motion, s.stage, view);
  std::ostringstream line;
  line.precision(3);
  line << core::motionKindName(s.motion->kind) << ": certified (" << s.planned.statesChecked
       << " states checked, minimum clearance " << s.planned.minClearance << " rope diameters; "
       << core::counted(s.motion->links, "link") << ", " << core::counted(s.motion->fingersUsed, "finger") << ", "
       << core::counted(s.motion->regrasps, "re-grasp") << ")";
  s.summary = line.str();
  return s;
}

double tyingAzimuth(const core::Motion& m, double preferred) {
  if (!(m.duration() > 0)) return preferred;
  const core::MotionState s = m.at(m.finalIsUnknot ? m.duration() : 0.0);
  if (s.chain.size() < 2) return preferred;
  const Eigen::Vector3d d = s.chain.back() - s.chain.front();
  if (!(d.head<2>().norm() >= 0.5 * d.norm()) || !(d.norm() > 0)) return preferred;
  const double along = std::atan2(d.y(), d.x()) * 180 / M_PI;
  // Signed difference to `preferred`, in (−180, 180].
  auto gap = [&](double a) { return std::abs(std::remainder(a - preferred, 360.0)); };
  const double a = along + 90, b = along - 90;
  const double best = gap(a) <= gap(b) ? a : b;
  return preferred + std::remainder(best - preferred, 360.0);
}

FrameSource tyingFrames(render::Renderer& renderer, const AnimationPlan& plan, const render::MotionStage& stage,
                        const render::ViewOptions& view, const AnimationLook& look) {
  return [&renderer, plan, stage, view, look](const core::FrameTime& ft) -> Result<std::vector<std::uint8_t>> {
    if (!plan.motion) return Error::internal("tyingFrames(): the plan has no motion");
    const double motionTime = motionTimeAt(plan, ft.t);
    const core::MotionState state = plan.motion->at(motionTime);
    const render::Scene scene = render::motionScene(state, stage, view);
    render::Camera camera = frameCamera(plan, ft, look);
    if (plan.followCamera && !stage.follow.empty()) {
      // The plan's direction of view, fitted to what the motion shows around this instant.
      const double aspect = double(look.settings.width) / std::max(1, look.settings.height);
      camera = render::fitToScene(camera, stage.follow.scene(motionTime, stage, view), aspect);
    }
    auto image = renderer.render(frameScene(scene, plan, ft, camera, look), camera, look.settings);
    if (!image) return image.error();
    return std::move(image).value().rgba;
  };
}

}  // namespace knot::app
