#include "core/motion/timeline.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

namespace knot::core {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTimeEps = 1e-9;

// Parses a non-negative decimal integer that fits in an int; no sign, no spaces.
std::optional<int> parseIndex(std::string_view s) {
  if (s.empty() || s.size() > 9) return std::nullopt;
  int v = 0;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
    v = v * 10 + (c - '0');
  }
  return v;
}

double clamp01(double u) { return u < 0 ? 0 : (u > 1 ? 1 : u); }

}  // namespace

Result<FrameRange> parseFrameRange(std::string_view text) {
  const std::size_t dash = text.find('-');
  if (dash == std::string_view::npos)
    return Error::input("frame range '" + std::string(text) + "' must look like A-B, e.g. 100-199");
  auto a = parseIndex(text.substr(0, dash));
  auto b = parseIndex(text.substr(dash + 1));
  if (!a || !b)
    return Error::input("frame range '" + std::string(text) +
                        "' must be two frame numbers A-B, e.g. 100-199");
  if (*b < *a)
    return Error::input("frame range '" + std::string(text) + "' ends before it starts");
  if (*b >= kMaxFrames)
    return Error::input("frame range '" + std::string(text) + "' goes beyond the limit of " + std::to_string(kMaxFrames) +
                        " frames");
  return FrameRange{*a, *b};
}

Result<FramesOption> parseFramesOption(std::string_view text) {
  FramesOption opt;
  if (text.find('-') != std::string_view::npos) {
    auto r = parseFrameRange(text);
    if (!r) return r.error();
    opt.range = *r;
    return opt;
  }
  auto n = parseIndex(text);
  if (!n || *n < 1)
    return Error::input("frames '" + std::string(text) +
                        "' must be a frame count N >= 1 or a range A-B, e.g. 120 or 100-199");
  if (*n > kMaxFrames)
    return Error::input("frames " + std::string(text) + " is more than the limit of " + std::to_string(kMaxFrames));
  opt.count = *n;
  return opt;
}

Result<int> framesForDuration(double seconds, double fps) {
  if (!(fps > 0) || !std::isfinite(fps)) return Error::input("fps must be a positive number");
  if (!(seconds > 0) || !std::isfinite(seconds))
    return Error::input("duration must be a positive number of seconds");
  const double n = std::round(seconds * fps);
  if (n > kMaxFrames)
    return Error::input("duration × fps gives more than the limit of " + std::to_string(kMaxFrames) + " frames");
  return std::max(1, static_cast<int>(n));
}

double durationForFrames(int frames, double fps) { return frames / fps; }

double applyEasing(Easing e, double u) {
  u = clamp01(u);
  switch (e) {
    case Easing::Linear:
      return u;
    case Easing::EaseIn:
      return u * u * u;
    case Easing::EaseOut: {
      const double v = 1 - u;
      return 1 - v * v * v;
    }
    case Easing::EaseInOut:
      if (u < 0.5) return 4 * u * u * u;
      {
        const double v = -2 * u + 2;
        return 1 - v * v * v / 2;
      }
  }
  return u;
}

Result<Easing> parseEasing(std::string_view name) {
  for (Easing e : {Easing::Linear, Easing::EaseIn, Easing::EaseOut, Easing::EaseInOut})
    if (name == easingName(e)) return e;
  return Error::input("unknown easing '" + std::string(name) +
                      "' (expected linear, ease-in, ease-out or ease-in-out)");
}

const char* easingName(Easing e) {
  switch (e) {
    case Easing::Linear: return "linear";
    case Easing::EaseIn: return "ease-in";
    case Easing::EaseOut: return "ease-out";
    case Easing::EaseInOut: return "ease-in-out";
  }
  return "linear";
}

double Timeline::progress(int n) const {
  if (loop) return frameCount > 0 ? clamp01(static_cast<double>(n) / frameCount) : 0;
  if (frameCount <= 1) return 0;
  return clamp01(static_cast<double>(n) / (frameCount - 1));
}

Result<FrameRange> Timeline::resolve(const std::optional<FrameRange>& range) const {
  if (!(fps > 0) || !std::isfinite(fps)) return Error::input("fps must be a positive number");
  if (frameCount < 1) return Error::input("an animation needs at least one frame");
  if (!range) return all();
  if (range->count() < 1 || range->first < 0 || range->last >= frameCount)
    return Error::input("frame range " + std::to_string(range->first) + "-" +
                        std::to_string(range->last) + " is outside the animation's frames 0-" +
                        std::to_string(frameCount - 1) +
                        " (set the duration or frame count of the whole animation)");
  return *range;
}

const Keyframe* Timeline::activeKeyframe(double t, int track) const {
  const Keyframe* best = nullptr;
  for (const Keyframe& k : keyframes) {
    if (k.time > t + kTimeEps || (track >= 0 && k.track != track)) continue;
    // The latest keyframe not after t wins; ties keep the first listed.
    if (!best || k.time > best->time) best = &k;
  }
  if (best && best->hold > 0 && t > best->time + best->hold + kTimeEps) return nullptr;
  return best;
}

std::string Timeline::captionAt(double t, int track) const {
  const Keyframe* k = activeKeyframe(t, track);
  if (!k) return {};
  return k->caption.empty() ? k->name : k->caption;
}

const Keyframe* Timeline::keyframe(std::string_view name) const {
  for (const Keyframe& k : keyframes)
    if (k.name == name) return &k;
  return nullptr;
}

int Timeline::frameOf(const Keyframe& k) const {
  const double n = std::ceil(k.time * fps - kTimeEps);
  return static_cast<int>(std::clamp(n, 0.0, static_cast<double>(std::max(0, frameCount - 1))));
}

Eigen::Vector3d CameraPose::eye() const {
  const double az = azimuth * kPi / 180, el = elevation * kPi / 180;
  const Eigen::Vector3d dir(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el));
  return target + distance * dir;
}

CameraPose interpolatePoses(const CameraPose& a, const CameraPose& b, double s) {
  CameraPose p;
  p.azimuth = a.azimuth + (b.azimuth - a.azimuth) * s;
  p.elevation = a.elevation + (b.elevation - a.elevation) * s;
  p.distance = a.distance * std::pow(b.distance / a.distance, s);
  p.target = a.target + (b.target - a.target) * s;
  p.fov = a.fov + (b.fov - a.fov) * s;
  return p;
}

double windowProgress(const PathWindow& w, const Timeline& timeline, const FrameTime& ft) {
  double u;
  if (w.start <= 0 && w.end < 0) {
    u = ft.progress;
  } else {
    // The animation's end in seconds, consistent with Timeline::progress.
    const double animEnd = timeline.loop ? timeline.duration()
                                         : timeline.time(std::max(0, timeline.frameCount - 1));
    const double end = w.end < 0 ? animEnd : w.end;
    if (end <= w.start) u = ft.t >= w.start ? 1 : 0;
    else u = (ft.t - w.start) / (end - w.start);
  }
  return applyEasing(w.easing, u);
}

namespace {

// The pose fields as a vector, for spline interpolation (log distance, so zoom is even).
using PoseVec = Eigen::Matrix<double, 7, 1>;

PoseVec toVec(const CameraPose& p) {
  PoseVec v;
  v << p.azimuth, p.elevation, std::log(p.distance), p.target.x(), p.target.y(), p.target.z(), p.fov;
  return v;
}

CameraPose fromVec(const PoseVec& v) {
  CameraPose p;
  p.azimuth = v[0];
  p.elevation = v[1];
  p.distance = std::exp(v[2]);
  p.target = Eigen::Vector3d(v[3], v[4], v[5]);
  p.fov = v[6];
  return p;
}

CameraPose evalKeys(const KeyframedPath& path, double t) {
  std::vector<CameraKey> keys = path.keys;
  std::stable_sort(keys.begin(), keys.end(),
                   [](const CameraKey& a, const CameraKey& b) { return a.time < b.time; });
  if (t <= keys.front().time) return keys.front().pose;
  if (t >= keys.back().time) return keys.back().pose;
  std::size_t i = 0;
  while (i + 1 < keys.size() && keys[i + 1].time <= t) ++i;
  const CameraKey& k1 = keys[i];
  const CameraKey& k2 = keys[i + 1];
  const double dt = k2.time - k1.time;
  const double s = applyEasing(path.easing, dt > 0 ? (t - k1.time) / dt : 1);
  if (path.interpolation == KeyInterpolation::Linear || keys.size() < 3)
    return interpolatePoses(k1.pose, k2.pose, s);
  // Cubic Hermite with Catmull-Rom tangents scaled by the key spacing (non-uniform times);
  // zero tangents at the first and last key, so the camera starts and stops smoothly.
  const PoseVec p1 = toVec(k1.pose), p2 = toVec(k2.pose);
  auto tangent = [&](std::size_t j) -> PoseVec {
    if (j == 0 || j + 1 >= keys.size()) return PoseVec::Zero();
    const double span = keys[j + 1].time - keys[j - 1].time;
    if (span <= 0) return PoseVec::Zero();
    return (toVec(keys[j + 1].pose) - toVec(keys[j - 1].pose)) / span;
  };
  const PoseVec m1 = tangent(i) * dt, m2 = tangent(i + 1) * dt;
  const double s2 = s * s, s3 = s2 * s;
  const PoseVec v = (2 * s3 - 3 * s2 + 1) * p1 + (s3 - 2 * s2 + s) * m1 + (-2 * s3 + 3 * s2) * p2 +
                    (s3 - s2) * m2;
  return fromVec(v);
}

}  // namespace

CameraPose CameraAnimation::poseAt(const Timeline& timeline, const FrameTime& ft) const {
  CameraPose pose = base;
  for (const CameraPath& path : paths) {
    if (const auto* o = std::get_if<OrbitPath>(&path)) {
      pose.azimuth += o->angle * windowProgress(o->window, timeline, ft);
    } else if (const auto* e = std::get_if<ElevationPath>(&path)) {
      pose.elevation = e->from + (e->to - e->from) * windowProgress(e->window, timeline, ft);
    } else if (const auto* z = std::get_if<ZoomPath>(&path)) {
      pose.distance *= std::pow(z->factor, windowProgress(z->window, timeline, ft));
    } else if (const auto* k = std::get_if<KeyframedPath>(&path)) {
      if (!k->keys.empty()) pose = evalKeys(*k, ft.t);
    }
  }
  return pose;
}

namespace {
std::optional<Error> checkPose(const CameraPose& p, const std::string& what) {
  if (!(p.distance > 0) || !std::isfinite(p.distance))
    return Error::input(what + ": camera distance must be positive");
  if (!(p.fov > 0 && p.fov < 180)) return Error::input(what + ": fov must be between 0 and 180 degrees");
  return std::nullopt;
}
}  // namespace

std::optional<Error> CameraAnimation::check() const {
  if (auto e = checkPose(base, "camera")) return e;
  for (const CameraPath& path : paths) {
    if (const auto* z = std::get_if<ZoomPath>(&path)) {
      if (!(z->factor > 0) || !std::isfinite(z->factor))
        return Error::input("zoom factor must be positive");
    } else if (const auto* k = std::get_if<KeyframedPath>(&path)) {
      if (k->keys.empty()) return Error::input("key-framed camera path has no keys");
      for (const CameraKey& key : k->keys)
        if (auto e = checkPose(key.pose, "camera key at " + std::to_string(key.time) + " s")) return e;
    }
  }
  return std::nullopt;
}

}  // namespace knot::core
