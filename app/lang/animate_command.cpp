#include "app/lang/animate_command.hpp"

#include <cctype>
#include <cmath>

#include "render/video_writer.hpp"

#include "app/exec/tying.hpp"
#include "app/exec/values.hpp"
#include "render/video_writer.hpp"

namespace knot::app {

namespace {

// The text of a value's expression in its source, if it has one.
std::string sourceText(const Value& v) {
  if (!v.loc.file || v.loc.offset + v.loc.length > v.loc.file->text.size()) return {};
  return v.loc.file->text.substr(v.loc.offset, v.loc.length);
}

std::string trimmed(std::string s) {
  std::string out;
  for (char c : s)
    if (!std::isspace(static_cast<unsigned char>(c))) out += c;
  return out;
}

}  // namespace

core::Result<core::FramesOption> framesOptionOf(const Value& v) {
  if (v.isNumber()) {
    const std::string text = trimmed(sourceText(v));
    const std::size_t dash = text.find('-');
    if (dash != std::string::npos && dash > 0 && text.find_first_not_of("0123456789-") == std::string::npos)
      return core::parseFramesOption(text);
    if (v.number != std::floor(v.number) || v.number < 1 || v.number > core::kMaxFrames)
      return core::Error::input("frames must be a whole frame count N >= 1 or a range A-B, not " + v.toString());
    core::FramesOption o;
    o.count = static_cast<int>(v.number);
    return o;
  }
  return core::parseFramesOption(v.text);
}

AnimateCommand decodeAnimate(ParamDict& p) {
  AnimateCommand c;
  c.loc = p.loc();
  AnimateArgs& a = c.args;
  const Value& motion = p.requirePositional("a motion: animate orbit \"orbit.mp4\" (motions: orbit, elevation, zoom, keys, still, ...)");
  a.options.motion = ParamDict::asText(motion, "the motion of 'animate'");
  const MotionInfo* info = findMotion(a.options.motion);
  if (!info)
    throw ScriptError(motion.loc, "unknown motion '" + a.options.motion + "'" +
                                      didYouMean(a.options.motion, motionNames()));
  for (const Value& v : p.takeAllPositionals()) {
    const std::string path = ParamDict::asText(v, "an output of 'animate'");
    auto kind = render::videoKindForPath(path);
    if (!kind) throw ScriptError(v.loc, kind.error().message);
    a.outputs.push_back(path);
  }
  if (a.outputs.empty())
    throw ScriptError(p.loc(), "'animate' needs at least one output: animate " + a.options.motion +
                                   " \"out.mp4\" (or .gif, .webm, \"frames/%04d.png\")");
  if (const Value* f = p.find("frames")) {
    auto fo = framesOptionOf(*f);
    if (!fo) throw ScriptError(f->loc, fo.error().message);
    a.options.frames = fo->count;
    a.options.range = fo->range;
  }
  if (auto fps = p.findNumber("fps")) {
    auto checked = checkFps(*fps);
    if (!checked) throw ScriptError(p.find("fps")->loc, checked.error().message);
    a.options.fps = *fps;
    a.options.fpsGiven = true;
  }
  if (auto d = p.findNumber("duration")) {
    if (!(*d > 0)) throw ScriptError(p.find("duration")->loc, "duration must be a positive number of seconds");
    a.options.duration = *d;
  }
  if (a.options.frames && a.options.duration)
    throw ScriptError(p.find("duration")->loc, "give either frames=N or duration=S, not both (frames=A-B with duration=S is fine)");
  if (auto e = p.findEnum("easing", {"linear", "ease-in", "ease-out", "ease-in-out"}))
    a.options.easing = *core::parseEasing(*e);
  a.options.loop = p.findBool("loop");
  a.captions = p.getBool("captions", true);
  if (auto m = p.findEnum("progress", {"auto", "bar", "json", "none"})) a.progress = *parseProgressMode(*m);
  if (auto crf = p.findInt("crf", 0, 51)) a.crf = static_cast<int>(*crf);
  if (auto preset = p.findEnum("preset", render::h264Presets())) a.preset = *preset;
  if (auto json = p.findString("motion_json")) {
    if (!isTyingMotion(a.options.motion))
      throw ScriptError(p.find("motion_json")->loc, "motion_json needs a tying motion (fold-sliding, fold-fixed, weave, untangle)");
    a.motionJson = *json;
  }
  for (const std::string& name : info->params) {
    if (name == "interpolation") {
      if (auto i = p.findEnum("interpolation", {"smooth", "linear"}))
        a.options.interpolation = *i == "smooth" ? core::KeyInterpolation::Smooth : core::KeyInterpolation::Linear;
      continue;
    }
    if (name == "framing") {
      if (auto f = p.findEnum("framing", {"work", "follow", "stage"})) a.options.framing = framingFromName(*f);
      continue;
    }
    if (auto v = p.findNumber(name)) a.options.params[name] = *v;
  }
  p.finish();
  return c;
}

core::CameraKey CamkeyArgs::resolve(const core::CameraPose& base) const {
  core::CameraKey k;
  k.time = time;
  k.pose = base;
  if (orbit) k.pose.azimuth = *orbit;
  if (elevation) k.pose.elevation = *elevation;
  if (distance) k.pose.distance = *distance;
  if (fov) k.pose.fov = *fov;
  return k;
}

CamkeyArgs decodeCamkey(ParamDict& p) {
  CamkeyArgs c;
  if (p.takeWord("clear")) {
    c.clear = true;
    p.finish();
    return c;
  }
  const Value& t = p.requirePositional("the key's time in seconds: camkey 2 orbit=30 elevation=60");
  c.time = ParamDict::asNumber(t, "the time of 'camkey'");
  if (c.time < 0) throw ScriptError(t.loc, "the time of 'camkey' must not be negative");
  c.orbit = p.findNumber("orbit");
  c.elevation = p.findNumber("elevation");
  if (c.elevation && std::abs(*c.elevation) > 90)
    throw ScriptError(p.find("elevation")->loc, "elevation must lie between -90 and 90 degrees");
  c.distance = p.findNumber("distance");
  if (c.distance && !(*c.distance > 0)) throw ScriptError(p.find("distance")->loc, "distance must be positive");
  c.fov = p.findNumber("fov");
  if (c.fov && !(*c.fov > 0 && *c.fov < 180)) throw ScriptError(p.find("fov")->loc, "fov must be between 0 and 180 degrees");
  p.finish();
  return c;
}

KeyframeArgs decodeKeyframe(ParamDict& p) {
  KeyframeArgs k;
  if (p.takeWord("clear")) {
    k.clear = true;
    p.finish();
    return k;
  }
  const Value& t = p.requirePositional("the keyframe's time in seconds: keyframe 1.5 \"re-grasp 1\"");
  k.keyframe.time = ParamDict::asNumber(t, "the time of 'keyframe'");
  if (k.keyframe.time < 0) throw ScriptError(t.loc, "the time of 'keyframe' must not be negative");
  const Value& name = p.requirePositional("the keyframe's name: keyframe 1.5 \"re-grasp 1\"");
  k.keyframe.name = ParamDict::asText(name, "the name of 'keyframe'");
  k.keyframe.caption = p.getString("caption", "");
  k.keyframe.hold = p.getNumber("hold", 0);
  if (k.keyframe.hold < 0) throw ScriptError(p.find("hold")->loc, "hold must not be negative");
  p.finish();
  return k;
}

}  // namespace knot::app
