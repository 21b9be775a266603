#pragma once
// The motions `animate` can run, by name, and how their options become a timeline and a
// camera animation. Camera motions (orbit, elevation, zoom, keys, still) ship here; the
// tying motions (fold-sliding, fold-fixed, weave, untangle) plug in with registerMotion.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/motion/motion.hpp"
#include "core/base/result.hpp"
#include "core/motion/timeline.hpp"

namespace knot::app {

// How a tying motion's camera frames it.
enum class Framing {
  Work,    // each frame fitted to the work around that instant: the held links, the link
           // moving in and the fingers on them; the free straight string may leave the frame
  Follow,  // each frame fitted to everything the motion shows around that instant, the
           // whole straight string included
  Stage,   // one camera for every frame, fitted to the knot and its fixtures
};
// "work", "follow" or "stage"; the framing called `name`, if any.
const char* framingName(Framing f);
std::optional<Framing> framingFromName(const std::string& name);

// What the animate command and `knotbench animate` were told.
struct AnimateOptions {
  std::string motion = "orbit";
  std::optional<int> frames;              // frame count of the whole animation
  std::optional<core::FrameRange> range;  // render only these frames
  std::optional<double> duration;         // seconds (frame count = round(duration × fps))
  double fps = 30;
  bool fpsGiven = false;                  // fps was set (fps=, --fps): a GIF alone keeps it
  core::Easing easing = core::Easing::Linear;
  std::optional<bool> loop;                    // default: the motion's choice
  std::map<std::string, double> params;        // numeric motion parameters: angle, from, to, factor, ...
  std::optional<Framing> framing;              // tying motions: how the camera frames them
  std::optional<core::KeyInterpolation> interpolation;  // keys: between camera keys
  std::vector<core::CameraKey> cameraKeys;     // for the `keys` motion
  std::vector<core::Keyframe> keyframes;       // named keyframes, shown as captions
  // The certified tying motion of the current knot, for the tying motions (fold-sliding,
  // fold-fixed, weave, untangle: app/exec/tying.hpp plans it); null for camera motions.
  std::shared_ptr<const core::Motion> tying;
  // How captions name the knot ("the overhand knot"); the tying motions' last captions
  // say it is tied ("The overhand knot is tied").
  std::string subject = "the knot";
};

// What a motion contributes to an animation.
struct MotionPlan {
  core::CameraAnimation camera;         // base pose (the current camera) plus paths
  bool loop = false;                    // the motion's default for Timeline::loop
  std::optional<double> duration;       // its natural duration in seconds, if it has one
  std::vector<core::Keyframe> keyframes;
  std::optional<core::Motion> motion;   // a tying motion (string, fingers, fixtures over time)
  double motionShare = 1;               // share of the animation the motion takes; then it holds
  std::vector<core::Keyframe> motionKeyframes;  // captions at times of the motion's own clock
  // A tying motion's framing; Stage (one planned camera) for every other motion.
  Framing framing = Framing::Stage;
  double hold = 0;                      // tying: seconds the final state is held
  double closing = 0;                   // tying: seconds of the closing shot after the hold
};

// One registered motion.
struct MotionInfo {
  std::string name;
  std::string summary;                 // one line, for --help and docs
  std::vector<std::string> params;     // parameter names it reads from AnimateOptions::params
  // Adds paths, defaults and keyframes to `plan` (whose camera.base is already set).
  std::function<core::Result<void>(const AnimateOptions&, MotionPlan&)> plan;
};

// Every motion, in registration order.
const std::vector<MotionInfo>& motions();
// Adds a motion (later issues: fold-sliding, fold-fixed, weave, untangle).
void registerMotion(MotionInfo info);
// The motion called `name`, or nullptr.
const MotionInfo* findMotion(const std::string& name);
// The registered names, for messages and "did you mean".
std::vector<std::string> motionNames();

// A planned animation: the timeline (fps, frame count, loop, keyframes) and the camera.
struct AnimationPlan {
  core::Timeline timeline;
  core::CameraAnimation camera;
  std::optional<core::FrameRange> range;
  std::optional<core::Motion> motion;
  // The share of the timeline (up to its last frame) over which the motion runs, eased
  // by `easing`; its final state is held after that.
  double motionShare = 1;
  core::Easing easing = core::Easing::Linear;
  // A tying motion framed as it goes (Work, Follow): each frame's camera keeps the
  // plan's direction and is fitted at that instant (render::MotionStage::follow); Stage:
  // the planned camera.
  Framing framing = Framing::Stage;
  // The share of the timeline (up to its last frame) the closing shot takes at its end:
  // the tied knot beside its labelled diagram (app/exec/tying.hpp). 0: none.
  double closingShare = 0;
};

// Plans an animation from options and the current camera pose. Frame count: `frames`,
// else round(duration × fps), else the motion's natural duration, else 4 s. Checks the
// motion name, its parameters, the camera and that the range lies in the animation.
core::Result<AnimationPlan> planAnimation(const AnimateOptions& options, const core::CameraPose& base);

}  // namespace knot::app
