#pragma once
// Timelines for animations: frames sampled at t = n / fps (never the wall clock), frame
// ranges, easing, named keyframes shown as captions, and camera paths as plain data.
// Motions (camera paths here, tying motions later) are functions of a FrameTime.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/base/result.hpp"

namespace knot::core {

// The most frames an animation may have (docs/reliability.md).
constexpr int kMaxFrames = 10'000'000;

// An inclusive range of frame indices first..last.
struct FrameRange {
  int first = 0;
  int last = -1;
  // Number of frames in the range (0 when empty).
  int count() const { return last >= first ? last - first + 1 : 0; }
  // True if frame n lies in the range.
  bool contains(int n) const { return n >= first && n <= last; }
  bool operator==(const FrameRange& o) const { return first == o.first && last == o.last; }
};

// Parses "A-B" (inclusive, 0 <= A <= B) into a frame range, e.g. "100-199".
Result<FrameRange> parseFrameRange(std::string_view text);

// The value of a `frames` option: either a frame count ("120") or a range ("100-199").
struct FramesOption {
  std::optional<int> count;         // "N": the animation has N frames
  std::optional<FrameRange> range;  // "A-B": render only frames A..B of the animation
};

// Parses a `frames` option value: "N" (N >= 1) or "A-B".
Result<FramesOption> parseFramesOption(std::string_view text);

// Frames covering `seconds` at `fps`: round(seconds * fps), at least 1.
Result<int> framesForDuration(double seconds, double fps);

// Seconds covered by `frames` frames at `fps`.
double durationForFrames(int frames, double fps);

// How progress in [0, 1] maps to eased progress in [0, 1].
enum class Easing { Linear, EaseIn, EaseOut, EaseInOut };

// Applies an easing curve (cubic); the input is clamped to [0, 1].
double applyEasing(Easing e, double u);

// Parses "linear", "ease-in", "ease-out" or "ease-in-out".
Result<Easing> parseEasing(std::string_view name);

// The name parseEasing accepts for `e`.
const char* easingName(Easing e);

// One sample of a timeline: the frame index, its time and its progress.
struct FrameTime {
  int frame = 0;          // index n in 0..frameCount-1
  double t = 0;           // seconds: n / fps
  double progress = 0;    // in [0, 1] over the whole animation (see Timeline::progress)
};

// A named moment of an animation; its caption is shown from `time` until the next
// keyframe (or until `time + hold` when hold > 0).
struct Keyframe {
  std::string name;     // how scripts refer to it ("thread link 4")
  double time = 0;      // seconds
  std::string caption;  // text to draw; empty means the name
  double hold = 0;      // seconds the caption stays; 0 = until the next keyframe
  // Keyframes of different tracks do not end one another's captions: a tying motion's
  // own steps (kMotionTrack) and the user's keyframes (kUserTrack) are shown together.
  int track = 0;
};

// The tracks of Keyframe::track.
constexpr int kMotionTrack = 0;
constexpr int kUserTrack = 1;

// The clock of an animation: fps, frame count, whether it loops, and its keyframes.
// Time is a function of the frame number only.
struct Timeline {
  double fps = 30;
  int frameCount = 120;
  // A looping animation ends one frame before it would repeat frame 0, so progress is
  // n / frameCount; otherwise the last frame reaches progress 1: n / (frameCount - 1).
  bool loop = false;
  std::vector<Keyframe> keyframes;  // in any order

  // Time of frame n in seconds: n / fps.
  double time(int n) const { return n / fps; }
  // Total duration: frameCount / fps.
  double duration() const { return durationForFrames(frameCount, fps); }
  // Progress of frame n in [0, 1].
  double progress(int n) const;
  // The sample for frame n.
  FrameTime at(int n) const { return {n, time(n), progress(n)}; }
  // Every frame 0..frameCount-1.
  FrameRange all() const { return {0, frameCount - 1}; }
  // Checks fps > 0, frameCount >= 1 and that `range` (if any) lies inside the animation.
  Result<FrameRange> resolve(const std::optional<FrameRange>& range) const;
  // The keyframe whose caption is shown at time t, if any: of every track, or of `track`.
  const Keyframe* activeKeyframe(double t, int track = -1) const;
  // The caption shown at time t ("" if none), of every track or of `track`.
  std::string captionAt(double t, int track = -1) const;
  // The keyframe called `name`, if any.
  const Keyframe* keyframe(std::string_view name) const;
  // The frame at or after a keyframe's time: ceil(time * fps - 1e-9), clamped.
  int frameOf(const Keyframe& k) const;
};

// Where the camera is, as plain data (no GL): it looks at `target` from `distance` away,
// from `azimuth` degrees about +z (measured from the +x axis) and `elevation` degrees above
// the xy plane (z is up), with a vertical field of view of `fov` degrees. The fields and
// defaults match render::Camera, which is built from a pose in render/.
struct CameraPose {
  double azimuth = -60;
  double elevation = 35;
  double distance = 4;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double fov = 35;

  // The eye position this pose describes.
  Eigen::Vector3d eye() const;
};

// Interpolates two poses at s in [0, 1]: angles and fov linearly, distance geometrically,
// target linearly.
CameraPose interpolatePoses(const CameraPose& a, const CameraPose& b, double s);

// When a camera path acts: between `start` and `end` seconds (end < 0 = the animation's
// end), with its own easing. Before start it holds its first value, after end its last.
struct PathWindow {
  double start = 0;
  double end = -1;
  Easing easing = Easing::Linear;
};

// Turns the camera `angle` degrees about the target (adds to the azimuth).
struct OrbitPath {
  double angle = 360;
  PathWindow window;
};

// Sweeps the elevation from `from` to `to` degrees.
struct ElevationPath {
  double from = 10;
  double to = 60;
  PathWindow window;
};

// Scales the distance by `factor` (geometrically: factor^s); factor < 1 zooms in.
struct ZoomPath {
  double factor = 0.5;
  PathWindow window;
};

// A camera pose at a given time.
struct CameraKey {
  double time = 0;
  CameraPose pose;
};

// How key-framed poses are interpolated between keys.
enum class KeyInterpolation { Linear, Smooth };

// Key-framed camera poses, interpolated (linear, or Catmull-Rom smooth); replaces the pose.
struct KeyframedPath {
  std::vector<CameraKey> keys;  // sorted by time when evaluated
  KeyInterpolation interpolation = KeyInterpolation::Smooth;
  Easing easing = Easing::Linear;  // applied within each key interval
};

// One camera path.
using CameraPath = std::variant<OrbitPath, ElevationPath, ZoomPath, KeyframedPath>;

// A camera animation: a base pose and paths applied in order (a key-framed path replaces
// the pose, the others modify one field of it).
struct CameraAnimation {
  CameraPose base;
  std::vector<CameraPath> paths;

  // The camera pose at a sample of `timeline`.
  CameraPose poseAt(const Timeline& timeline, const FrameTime& ft) const;
  // An input error if a pose or path is unusable (distance or zoom factor <= 0, fov
  // outside (0, 180), a key-framed path without keys), otherwise nothing.
  std::optional<Error> check() const;
};

// Progress of a window at sample `ft` in [0, 1] (eased), for a timeline.
double windowProgress(const PathWindow& w, const Timeline& timeline, const FrameTime& ft);

}  // namespace knot::core
