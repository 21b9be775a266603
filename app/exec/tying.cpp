#include "app/exec/tying.hpp"

#include <algorithm>
#include <cctype>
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

std::vector<std::string> tyingMotionParams() { return {"angle", "hold", "closing", "framing"}; }

std::string knotSubject(const std::string& name) {
  if (name.empty()) return "the knot";
  std::string n = name;
  const std::string paper = "-paper";
  if (n.size() > paper.size() && n.compare(n.size() - paper.size(), paper.size(), paper) == 0)
    n.erase(n.size() - paper.size());
  // Table names such as 6_3 or 10_165 read as "the knot 6_3".
  if (std::any_of(n.begin(), n.end(), [](unsigned char c) { return std::isdigit(c); })) return "the knot " + n;
  if (n != "figure-eight")
    for (char& c : n)
      if (c == '-') c = ' ';
  return "the " + n + " knot";
}

std::string knotSubject(const core::ResolvedKnot& knot) {
  // A catalog entry's first alias is its everyday name (3_1: overhand).
  return knotSubject(knot.entry && !knot.entry->aliases.empty() ? knot.entry->aliases.front() : knot.name);
}

namespace {

// `s` with its first letter upper case.
std::string sentence(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

// A seconds parameter of a tying motion.
Result<double> secondsParam(const AnimateOptions& o, const std::string& name, double def) {
  auto it = o.params.find(name);
  const double v = it == o.params.end() ? def : it->second;
  if (!(v >= 0 && v <= 3600)) return Error::input(name + " must be between 0 and 3600 seconds");
  return v;
}

}  // namespace

Result<void> planTyingMotion(const AnimateOptions& o, MotionPlan& plan) {
  if (!o.tying)
    return Error::internal("motion '" + o.motion + "' ties the current knot, but no motion was planned for it");
  const core::Motion& m = *o.tying;
  auto hold = secondsParam(o, "hold", 1.0);
  if (!hold) return hold.error();
  auto closing = secondsParam(o, "closing", kClosingSeconds);
  if (!closing) return closing.error();
  const double d = m.duration();
  if (!(d > 0)) return Error::internal("motion '" + o.motion + "' has no duration");
  plan.motion = m;
  plan.hold = *hold;
  plan.closing = *closing;
  plan.duration = d + *hold + *closing;
  plan.motionShare = d / (d + *hold + *closing);
  plan.loop = false;
  // Each phase is a named keyframe with its technical name (as in the motion JSON) and
  // its plain sentence as the caption, in the motion's own time (planAnimation moves them
  // onto the timeline once the frame count is known).
  double start = 0;
  for (const core::MotionPhase& p : m.phases) {
    if (!p.caption.empty()) plan.motionKeyframes.push_back({p.caption, start, p.says, 0, core::kMotionTrack});
    start += p.duration;
  }
  // The held final state says what it shows; the closing shot shows the knot beside its
  // diagram.
  const std::string subject = sentence(o.subject);
  if (*hold > 0)
    plan.motionKeyframes.push_back({m.finalIsUnknot ? "untangled" : "tied: " + m.target.toString(), d,
                                    m.finalIsUnknot ? subject + " is untangled: the string is straight again"
                                                    : subject + " is tied",
                                    0, core::kMotionTrack});
  if (*closing > 0)
    plan.motionKeyframes.push_back(
        {"closing shot", d + *hold,
         m.finalIsUnknot ? subject + " as it was, beside its diagram" : subject + " beside its diagram",
         0, core::kMotionTrack});
  // framing=work (the default) unless camera keys place the camera themselves.
  plan.framing = o.cameraKeys.empty() ? o.framing.value_or(Framing::Work) : Framing::Stage;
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
  if (motionTime > d && plan.motionShare > 0 && plan.motionShare < 1) {
    // After the motion (the hold, the closing shot): the rest of the natural length maps
    // linearly onto the rest of the timeline.
    const double last = std::max(0, plan.timeline.frameCount - 1) / plan.timeline.fps;
    const double rest = d * (1 - plan.motionShare) / plan.motionShare;
    return std::min(last, end + (motionTime - d) * (last - end) / rest);
  }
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
  // The diagram of the knotted state itself (for a weave or an untangle the aligned
  // diagram, for fold-fixed the spread one), so that it matches the knot beside it
  // crossing for crossing.
  s.diagram = s.planned.knotted;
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

bool inClosingShot(const AnimationPlan& plan, double t) {
  if (!(plan.closingShare > 0)) return false;
  const double last = std::max(0, plan.timeline.frameCount - 1) / plan.timeline.fps;
  return t >= last * (1 - plan.closingShare) - 1e-9;
}

namespace {

// The camera of a tying frame: the plan's direction, fitted as its framing says.
render::Camera tyingCamera(const AnimationPlan& plan, const core::FrameTime& ft, const TyingSetup& setup,
                           const render::ViewOptions& view, const AnimationLook& look, double aspect) {
  render::Camera camera = frameCamera(plan, ft, look);
  const render::MotionStage& stage = setup.stage;
  if (stage.follow.empty() || plan.framing == Framing::Stage) return camera;
  const double motionTime = motionTimeAt(plan, ft.t);
  if (plan.framing == Framing::Follow) return stage.follow.followCamera(motionTime, stage, view, camera, aspect);
  return stage.follow.workCamera(motionTime, stage, camera, aspect);
}

// The closing shot: the diagram with its crossings numbered on the left, the knot as tied
// (untangling: as it was) on the right, without fixtures or released fingers, seen from
// the diagram's bottom edge and from high up.
Result<render::Image> closingPicture(render::Renderer& renderer, const AnimationPlan& plan, const core::FrameTime& ft,
                                     const TyingSetup& setup, const render::ViewOptions& view,
                                     const AnimationLook& look, const render::RenderSettings& picture) {
  const core::Motion& m = *setup.motion;
  const double knotTime = m.finalIsUnknot ? 0.0 : m.duration();
  // The knot alone: no posts or rods, no released fingers.
  core::MotionState state = m.at(knotTime);
  state.fixtures.clear();
  state.fingers.erase(std::remove_if(state.fingers.begin(), state.fingers.end(),
                                     [](const core::FingerState& f) { return !f.holding; }),
                      state.fingers.end());
  const int W = picture.width, H = picture.height;
  const int wl = setup.diagram && W >= 2 ? W / 2 : 0;
  render::RenderSettings rs = picture;
  rs.width = W - wl;
  const render::Scene knot = render::motionScene(state, setup.stage, view);
  // Seen from the diagram's bottom edge and from high up, so that its left and right are
  // the diagram's and the crossings can be matched one by one.
  render::Camera camera = frameCamera(plan, ft, look);
  camera.azimuthDeg = kClosingAzimuth;
  camera.elevationDeg = kClosingElevation;
  camera = render::fitToScene(camera, render::pointsScene(render::workPoints(state, setup.stage), setup.stage.ropeRadius),
                              double(rs.width) / std::max(1, H), 1.1);
  auto right = renderer.render(knot, camera, rs);
  if (!right || wl == 0) return right;
  render::ViewOptions flat = view;
  flat.width = wl;
  flat.height = H;
  // Labels keep their size in a picture 320 pixels tall and grow or shrink with it (to
  // twice the size at most, 8 px at the least), so that they read beside the captions.
  const float label = flat.diagramStyle.labelPixelSize;
  flat.diagramStyle.labelPixelSize = std::clamp(label * float(H) / 320.0f, std::min(8.0f, label), 2 * label);
  const render::Scene diagram = render::diagramScene(*setup.diagram, flat);
  rs.width = wl;
  auto left = renderer.render(diagram, render::diagramCamera(diagram, flat, double(wl) / std::max(1, H)), rs);
  if (!left) return left.error();
  render::Image both(W, H);
  render::blitImage(both, *left, 0, 0);
  render::blitImage(both, *right, wl, 0);
  return both;
}

}  // namespace

FrameSource tyingFrames(render::Renderer& renderer, const AnimationPlan& plan, const TyingSetup& setup,
                        const render::ViewOptions& view, const AnimationLook& look) {
  auto bands = frameBands(plan.timeline, look);
  auto composer = std::make_shared<FrameComposer>(renderer, plan.timeline, look, bands ? *bands : FrameBands{});
  return [&renderer, plan, setup, view, look, bands, composer](const core::FrameTime& ft) -> Result<std::vector<std::uint8_t>> {
    if (!plan.motion) return Error::internal("tyingFrames(): the plan has no motion");
    if (!bands) return bands.error();
    const render::RenderSettings picture = pictureSettings(look, *bands);
    if (inClosingShot(plan, ft.t)) {
      auto image = closingPicture(renderer, plan, ft, setup, view, look, picture);
      if (!image) return image.error();
      return composer->compose(std::move(image).value(), ft.t);
    }
    const double motionTime = motionTimeAt(plan, ft.t);
    const core::MotionState state = plan.motion->at(motionTime);
    const render::Scene scene = render::motionScene(state, setup.stage, view);
    const double aspect = double(picture.width) / std::max(1, picture.height);
    const render::Camera camera = tyingCamera(plan, ft, setup, view, look, aspect);
    auto image = renderer.render(scene, camera, picture);
    if (!image) return image.error();
    return composer->compose(std::move(image).value(), ft.t);
  };
}

}  // namespace knot::app
