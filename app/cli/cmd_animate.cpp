// knotbench animate: a camera motion around a knot's certified lift, or a certified tying
// motion of the knot, rendered off screen and encoded in process (docs/animation.md).
#include <iostream>

#include "app/exec/animate_render.hpp"
#include "app/cli/cli.hpp"
#include "app/exec/interrupt.hpp"
#include "app/exec/tying.hpp"
#include "core/codes/catalog.hpp"
#include "render/image.hpp"
#include "render/views.hpp"

namespace knot::app {

namespace {

bool toNumber(const std::string& s, double& v) {
  try {
    std::size_t n = 0;
    v = std::stod(s, &n);
    return n == s.size() && std::isfinite(v);
  } catch (...) {
    return false;
  }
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

struct CliAnimation {
  std::string knot, layout = "balanced";
  std::size_t cut = 0;
  AnimateOptions options;
  std::vector<std::string> outputs;
  std::optional<std::string> motionJson;  // --motion-json: the certified tying motion
  render::ViewOptions view;
  bool azimuthGiven = false;  // --azimuth: else a tying motion chooses one (tyingAzimuth)
  ProgressMode progress = ProgressMode::Auto;
  bool captions = true;
  int crf = 18;
};

// Reads the options; returns a usage message, empty if fine.
std::string readArgs(ArgList& args, CliAnimation& a) {
  a.view.width = 1280;
  a.view.height = 720;
  a.outputs = args.values("-o");
  for (const std::string& o : args.values("--output")) a.outputs.push_back(o);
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
    if (!toNumber(*f, v) || v <= 0 || v > 1000) return "--fps takes frames per second (0 < F <= 1000)";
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
    if (*f != "follow" && *f != "stage") return "--framing takes follow or stage";
    a.options.params["framing"] = *f == "follow" ? 1 : 0;
  }
  if (auto i = args.value("--interpolation")) {
    if (*i != "smooth" && *i != "linear") return "--interpolation takes smooth or linear";
    a.options.params["interpolation"] = *i == "smooth" ? 1 : 0;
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
  if (auto l = args.value("--layout")) a.layout = *l;
  if (auto c = args.value("--cut")) {
    if (!toNumber(*c, v) || v < 0 || v != std::floor(v)) return "--cut takes a pass index (0, 1, ...)";
    a.cut = static_cast<std::size_t>(v);
  }
  if (auto s = args.value("--size")) {
    const auto x = s->find_first_of("xX");
    double w = 0, h = 0;
    if (x == std::string::npos || !toNumber(s->substr(0, x), w) || !toNumber(s->substr(x + 1), h) || w < 1 ||
        h < 1 || w > 16384 || h > 16384 || w != std::floor(w) || h != std::floor(h))
      return "--size takes WxH, e.g. 1280x720";
    a.view.width = static_cast<int>(w);
    a.view.height = static_cast<int>(h);
  }
  if (auto az = args.value("--azimuth")) {
    if (!toNumber(*az, a.view.azimuthDeg)) return "--azimuth takes degrees";
    a.azimuthGiven = true;
  }
  if (auto el = args.value("--elevation"))
    if (!toNumber(*el, a.view.elevationDeg) || std::abs(a.view.elevationDeg) > 90)
      return "--elevation takes degrees between -90 and 90";
  if (auto s = args.value("--samples")) {
    if (!toNumber(*s, v) || v < 1 || v > 16 || v != std::floor(v)) return "--samples takes 1 … 16";
    a.view.samples = static_cast<int>(v);
  }
  if (auto b = args.value("--background")) {
    std::string hex = *b;
    if (!hex.empty() && hex[0] == '#') hex.erase(0, 1);
    if (hex.size() != 6 || hex.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
      return "--background takes a colour RRGGBB, e.g. ffffff";
    a.view.background = render::Color::hex(static_cast<unsigned>(std::stoul(hex, nullptr, 16)));
  }
  a.view.smoothRope = args.flag("--smooth");
  if (args.flag("--spheres")) a.view.fingerShape = render::FingerShape::Sphere;
  if (args.flag("--no-fingers")) a.view.fingers = false;
  if (args.flag("--no-grid")) a.view.grid = false;
  auto pos = args.positionals();
  if (!args.error().empty()) return args.error();
  if (pos.size() != 1) return "takes one KNOT (see 'knotbench animate --help')";
  a.knot = pos[0];
  if (a.outputs.empty()) return "needs an output: -o out.mp4 (or .gif, .webm, 'frames/%04d.png')";
  return {};
}

}  // namespace

int cmdAnimate(ArgList& args) {
  CliAnimation a;
  if (const std::string err = readArgs(args, a); !err.empty()) return reportUsage("animate: " + err);
  for (const std::string& o : a.outputs)
    if (auto kind = render::videoKindForPath(o); !kind) return reportError(kind.error());
  // Motion, parameters and frame range are checked before any layout or rendering.
  if (auto early = planAnimation(optionsForEarlyCheck(a.options), core::CameraPose{}); !early)
    return reportError(early.error());
  if (a.motionJson && !isTyingMotion(a.options.motion))
    return reportUsage("animate: --motion-json needs a tying motion (fold-sliding, fold-fixed, weave, untangle)");
  auto knot = core::resolveKnot(a.knot, a.cut);
  if (!knot) return reportError(knot.error(), a.knot);
  const bool tying = isTyingMotion(a.options.motion);
  const double aspect = double(a.view.width) / a.view.height;
  core::CameraPose start;
  start.azimuth = a.view.azimuthDeg;
  start.elevation = a.view.elevationDeg;

  // The certified diagram and its lift (paper §3), or the certified tying motion
  // (paper §4–§6): nothing uncertified is drawn.
  render::Scene scene;
  std::optional<TyingSetup> setup;
  if (tying) {
    auto diagram = certifiedDiagramFor(knot->code.open, a.layout);
    if (!diagram) return reportError(diagram.error(), a.knot);
    auto prepared = prepareTying(a.options.motion, *diagram, a.options.fps, a.view);
    if (!prepared) return reportError(prepared.error(), a.knot);
    setup = std::move(prepared).value();
    a.options.tying = setup->motion;
    if (!a.azimuthGiven) start.azimuth = tyingAzimuth(*setup->motion, start.azimuth);
  } else {
    auto built = liftSceneFor(knot->code.open, a.layout, a.view.smoothRope, a.view);
    if (!built) return reportError(built.error(), a.knot);
    scene = std::move(built).value();
  }
  auto plan = planForScene(a.options, setup ? setup->bounds : scene, start, aspect);
  if (!plan) return reportError(plan.error());

  auto backend = render::backendFromEnvironment();
  if (!backend) return reportError(backend.error());
  auto renderer = render::Renderer::create(*backend);
  if (!renderer) return reportError(renderer.error());

  AnimationLook look;
  look.settings.width = a.view.width;
  look.settings.height = a.view.height;
  look.settings.background = a.view.background;
  look.settings.samples = a.view.samples;
  look.captions = a.captions;
  AnimationJob job;
  job.timeline = plan->timeline;
  job.range = plan->range;
  job.outputs = a.outputs;
  job.video.width = a.view.width;
  job.video.height = a.view.height;
  job.video.h264Crf = a.crf;
  job.progress = a.progress;
  InterruptGuard guard;
  const FrameSource frames = setup ? tyingFrames(**renderer, *plan, setup->stage, a.view, look)
                                   : renderedFrames(**renderer, scene, *plan, look);
  auto report = runAnimation(job, frames, std::cerr);
  if (!report) return reportError(report.error());
  if (setup) std::cout << setup->summary << '\n';
  if (setup && a.motionJson) {
    // The motion every frame was drawn from, as certified (docs/json.md).
    auto w = render::writeFileAtomic(*a.motionJson, core::motionJson(setup->planned).dump() + "\n");
    if (!w) return reportError(w.error());
    std::cout << "wrote " << *a.motionJson << " (the certified motion)\n";
  }
  for (const std::string& line : report->summary) std::cout << line << '\n';
  return kExitOk;
}

}  // namespace knot::app
