// knotbench animate: a camera motion around a knot's certified lift, or a certified tying
// motion of the knot, rendered off screen and encoded in process (docs/animation.md).
#include <cmath>
#include <iostream>

#include "app/cli/cli.hpp"
#include "app/cli/cli_args.hpp"
#include "app/exec/session.hpp"
#include "app/exec/values.hpp"

namespace knot::app {

namespace {

bool toNumber(const std::string& s, double& v) {
  const auto n = parseNumber(s);
  if (n) v = *n;
  return n.has_value();
}

// Splits "a:b:c" at colons.
std::vector<std::string> splitColons(const std::string& s) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (c == ':') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

// Reads the animation's own options into `a`; returns a usage message, empty if fine.
std::string readAnimateOptions(ArgList& args, AnimateArgs& a) {
  a.outputs = readOutputs(args);
  if (auto m = args.value("--motion")) a.options.motion = *m;
  a.motionJson = args.value("--motion-json");
  if (auto f = args.value("--frames")) {
    auto fo = core::parseFramesOption(*f);
    if (!fo) return fo.error().message;
    a.options.frames = fo->count;
    a.options.range = fo->range;
  }
  double v = 0;
  if (auto f = args.value("--fps")) {
    if (!toNumber(*f, v) || !checkFps(v)) return "--fps takes frames per second (0 < F <= 1000)";
    a.options.fps = v;
  }
  if (auto d = args.value("--duration")) {
    if (!toNumber(*d, v) || v <= 0) return "--duration takes seconds (> 0)";
    if (a.options.frames) return "give either --frames N or --duration S, not both (--frames A-B with --duration is fine)";
    a.options.duration = v;
  }
  if (auto e = args.value("--easing")) {
    auto easing = core::parseEasing(*e);
    if (!easing) return easing.error().message;
    a.options.easing = *easing;
  }
  if (args.flag("--loop")) a.options.loop = true;
  if (args.flag("--no-loop")) a.options.loop = false;
  // Motion parameters: flag name -> parameter name.
  for (const auto& [flag, param] : std::vector<std::pair<std::string, std::string>>{
           {"--angle", "angle"}, {"--elevation-to", "elevation_to"}, {"--zoom", "zoom"},
           {"--from", "from"}, {"--to", "to"}, {"--factor", "factor"}, {"--hold", "hold"}}) {
    if (auto p = args.value(flag)) {
      if (!toNumber(*p, v)) return flag + " takes a number";
      a.options.params[param] = v;
    }
  }
  if (auto f = args.value("--framing")) {
    a.options.framing = framingFromName(*f);
    if (!a.options.framing) return "--framing takes follow or stage";
  }
  if (auto i = args.value("--interpolation")) {
    if (*i != "smooth" && *i != "linear") return "--interpolation takes smooth or linear";
    a.options.interpolation = *i == "smooth" ? core::KeyInterpolation::Smooth : core::KeyInterpolation::Linear;
  }
  for (const std::string& k : args.values("--key")) {
    // T:AZ:EL[:DIST]
    const auto f = splitColons(k);
    double t = 0, az = 0, el = 0, dist = 0;
    if (f.size() < 3 || f.size() > 4 || !toNumber(f[0], t) || !toNumber(f[1], az) || !toNumber(f[2], el) ||
        (f.size() == 4 && (!toNumber(f[3], dist) || dist <= 0)) || t < 0 || std::abs(el) > 90)
      return "--key takes TIME:AZIMUTH:ELEVATION[:DISTANCE], e.g. 2:30:60";
    core::CameraKey key;
    key.time = t;
    key.pose.azimuth = az;
    key.pose.elevation = el;
    key.pose.distance = dist;  // 0: the fitted distance (filled in later)
    a.options.cameraKeys.push_back(key);
  }
  for (const std::string& c : args.values("--caption")) {
    const auto colon = c.find(':');
    double t = 0;
    if (colon == std::string::npos || !toNumber(c.substr(0, colon), t) || t < 0)
      return "--caption takes TIME:TEXT, e.g. '0:The double coin'";
    a.options.keyframes.push_back({c.substr(colon + 1), t, "", 0});
  }
  if (args.flag("--no-captions")) a.captions = false;
  if (auto p = args.value("--progress")) {
    auto m = parseProgressMode(*p);
    if (!m) return m.error().message;
    a.progress = *m;
  }
  if (auto c = args.value("--crf")) {
    if (!toNumber(*c, v) || v < 0 || v > 51 || v != std::floor(v)) return "--crf takes 0 … 51";
    a.crf = static_cast<int>(v);
  }
  if (a.outputs.empty()) return "needs an output: -o out.mp4 (or .gif, .webm, 'frames/%04d.png')";
  return {};
}

}  // namespace

int cmdAnimate(ArgList& args) {
  AnimateArgs a;
  KnotArgs knot;
  LayoutArgs layout;
  core::LiftSpec lift;
  Session s;
  std::string err = readAnimateOptions(args, a);
  auto more = [&](std::optional<std::string> e) {
    if (err.empty() && e) err = *e;
  };
  more(readKnotOptions(args, knot));
  more(readLayoutOption(args, layout));
  readLiftOption(args, lift);
  more(readSceneOptions(args, s.scene(), false));
  more(readKnotPositional(args, knot, "animate"));
  if (!err.empty()) return reportUsage("animate: " + err);
  s.setLayout(layout);
  s.setLift(lift);
  if (auto ok = s.setKnot(knot); !ok) return reportKnotError(ok.error(), knot);
  auto lines = s.animate(a, std::cerr);
  if (!lines) return reportKnotError(lines.error(), knot);
  for (const std::string& line : *lines) std::cout << line << '\n';
  return kExitOk;
}

}  // namespace knot::app
