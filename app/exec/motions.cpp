#include "app/exec/motions.hpp"

#include <algorithm>
#include <cmath>

#include "app/lang/source.hpp"
#include "app/exec/tying.hpp"

namespace knot::app {

using core::Error;
using core::Result;

namespace {

double param(const AnimateOptions& o, const std::string& name, double def) {
  auto it = o.params.find(name);
  return it == o.params.end() ? def : it->second;
}

std::optional<double> findParam(const AnimateOptions& o, const std::string& name) {
  auto it = o.params.find(name);
  if (it == o.params.end()) return std::nullopt;
  return it->second;
}

core::PathWindow window(const AnimateOptions& o) {
  core::PathWindow w;
  w.easing = o.easing;
  return w;
}

std::vector<MotionInfo>& registry() {
  static std::vector<MotionInfo> list = {
      {"orbit", "turn the camera `angle` degrees about the knot (default 360, which loops)",
       {"angle", "elevation_to", "zoom"},
       [](const AnimateOptions& o, MotionPlan& plan) -> Result<void> {
         const double angle = param(o, "angle", 360);
         plan.camera.paths.push_back(core::OrbitPath{angle, window(o)});
         // Optional companions: rise or sink to an elevation, zoom by a factor.
         if (auto to = findParam(o, "elevation_to"))
           plan.camera.paths.push_back(core::ElevationPath{plan.camera.base.elevation, *to, window(o)});
         if (auto z = findParam(o, "zoom")) plan.camera.paths.push_back(core::ZoomPath{*z, window(o)});
         // A whole number of turns returns to the start: loop without repeating frame 0.
         const double turns = std::abs(angle) / 360;
         plan.loop = angle != 0 && std::abs(turns - std::round(turns)) < 1e-9 && !o.params.count("elevation_to") &&
                     !o.params.count("zoom");
         return core::success();
       }},
      {"elevation", "sweep the camera elevation from `from` to `to` degrees (default 10 to 80)",
       {"from", "to"},
       [](const AnimateOptions& o, MotionPlan& plan) -> Result<void> {
         const double from = param(o, "from", 10), to = param(o, "to", 80);
         if (std::abs(from) > 90 || std::abs(to) > 90)
           return Error::input("elevation from/to must lie between -90 and 90 degrees");
         plan.camera.paths.push_back(core::ElevationPath{from, to, window(o)});
         return core::success();
       }},
      {"zoom", "move the camera in (factor < 1) or out (factor > 1) by `factor` (default 0.5)",
       {"factor"},
       [](const AnimateOptions& o, MotionPlan& plan) -> Result<void> {
         plan.camera.paths.push_back(core::ZoomPath{param(o, "factor", 0.5), window(o)});
         return core::success();
       }},
      {"keys", "fly through key-framed camera poses (camkey commands), smoothly interpolated",
       {"interpolation"},
       [](const AnimateOptions& o, MotionPlan& plan) -> Result<void> {
         if (o.cameraKeys.empty())
           return Error::input("motion 'keys' needs camera keys (camkey T orbit=… elevation=… in scripts, "
                               "--key T:AZ:EL[:DIST] on the command line)");
         core::KeyframedPath path;
         path.keys = o.cameraKeys;
         path.easing = o.easing;
         path.interpolation = o.interpolation.value_or(core::KeyInterpolation::Smooth);
         double last = 0;
         for (const auto& k : path.keys) last = std::max(last, k.time);
         if (last > 0) plan.duration = last;
         plan.camera.paths.push_back(std::move(path));
         return core::success();
       }},
      {"still", "keep the camera still (for captions, or motions that move the knot)",
       {},
       [](const AnimateOptions&, MotionPlan&) -> Result<void> { return core::success(); }},
      // Tying motions (paper §4–§6), planned and certified for the current knot.
      {"fold-sliding", "tie the knot by follow-the-leader folding through sliding fingers (Theorem 15)",
       tyingMotionParams(), planTyingMotion},
      {"fold-fixed", "tie the knot with fingers that each hold one point of the string (Theorem 12)",
       tyingMotionParams(), planTyingMotion},
      {"weave", "lay out the warp around posts, then drag the tip through the weft crossings (paper §5)",
       tyingMotionParams(), planTyingMotion},
      {"untangle", "beside a rod, pull the end back through the aligned weft crossings, one pull per weaving sequence (paper §6)",
       tyingMotionParams(), planTyingMotion},
  };
  return list;
}

}  // namespace

const char* framingName(Framing f) {
  switch (f) {
    case Framing::Work: return "work";
    case Framing::Follow: return "follow";
    case Framing::Stage: return "stage";
  }
  return "";
}

std::optional<Framing> framingFromName(const std::string& name) {
  if (name == "work") return Framing::Work;
  if (name == "follow") return Framing::Follow;
  if (name == "stage") return Framing::Stage;
  return std::nullopt;
}

const std::vector<MotionInfo>& motions() { return registry(); }

void registerMotion(MotionInfo info) {
  auto& list = registry();
  for (auto& m : list)
    if (m.name == info.name) {
      m = std::move(info);
      return;
    }
  list.push_back(std::move(info));
}

const MotionInfo* findMotion(const std::string& name) {
  for (const MotionInfo& m : motions())
    if (m.name == name) return &m;
  return nullptr;
}

std::vector<std::string> motionNames() {
  std::vector<std::string> names;
  for (const MotionInfo& m : motions()) names.push_back(m.name);
  return names;
}

Result<AnimationPlan> planAnimation(const AnimateOptions& o, const core::CameraPose& base) {
  const MotionInfo* info = findMotion(o.motion);
  if (!info) {
    std::string list;
    for (const std::string& n : motionNames()) list += (list.empty() ? "" : ", ") + n;
    return Error::input("unknown motion '" + o.motion + "'" + didYouMean(o.motion, motionNames()) +
                        " (motions: " + list + ")");
  }
  std::vector<std::pair<std::string, double>> given(o.params.begin(), o.params.end());
  if (o.framing) given.emplace_back("framing", 0);
  if (o.interpolation) given.emplace_back("interpolation", 0);
  for (const auto& [name, value] : given) {
    if (std::find(info->params.begin(), info->params.end(), name) == info->params.end()) {
      std::string list;
      for (const std::string& n : info->params) list += (list.empty() ? "" : ", ") + n;
      return Error::input("motion '" + o.motion + "' has no parameter '" + name + "'" +
                          (list.empty() ? std::string(" (it takes none)") : " (it takes " + list + ")"));
    }
    if (!std::isfinite(value)) return Error::input("motion parameter '" + name + "' must be a finite number");
  }
  if (!(o.fps > 0) || o.fps > 1000 || !std::isfinite(o.fps)) return Error::input("fps must be between 0 and 1000");
  MotionPlan plan;
  plan.camera.base = base;
  auto planned = info->plan(o, plan);
  if (!planned) return planned.error();
  if (auto e = plan.camera.check()) return *e;

  AnimationPlan out;
  out.timeline.fps = o.fps;
  if (o.frames) {
    if (*o.frames < 1) return Error::input("frames must be at least 1");
    out.timeline.frameCount = *o.frames;
  } else {
    const double seconds = o.duration ? *o.duration : plan.duration ? *plan.duration : 4.0;
    auto n = core::framesForDuration(seconds, o.fps);
    if (!n) return n.error();
    out.timeline.frameCount = *n;
  }
  out.timeline.loop = o.loop ? *o.loop : plan.loop;
  out.timeline.keyframes = plan.keyframes;
  out.motion = std::move(plan.motion);
  out.motionShare = plan.motionShare;
  out.framing = plan.framing;
  const double whole = plan.duration.value_or(0);
  out.closingShare = whole > 0 ? std::clamp(plan.closing / whole, 0.0, 1.0) : 0.0;
  out.easing = o.easing;
  for (core::Keyframe k : plan.motionKeyframes) {
    k.time = timelineTimeOf(out, k.time);
    out.timeline.keyframes.push_back(k);
  }
  for (core::Keyframe k : o.keyframes) {
    k.track = core::kUserTrack;
    out.timeline.keyframes.push_back(k);
  }
  auto range = out.timeline.resolve(o.range);
  if (!range) return range.error();
  out.range = o.range;
  out.camera = plan.camera;
  return out;
}

}  // namespace knot::app
