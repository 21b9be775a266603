#include "app/interpreter.hpp"

#include "app/animate_render.hpp"
#include "app/interrupt.hpp"

#include <filesystem>
#include <iostream>

namespace knot::app {

namespace fs = std::filesystem;

Interpreter::Interpreter(InterpreterOptions options) : opt_(std::move(options)) {}

Interpreter::~Interpreter() = default;

std::ostream& Interpreter::out() const { return opt_.out ? *opt_.out : std::cout; }

std::string Interpreter::outputPath(const std::string& path) const {
  fs::path p(path);
  if (p.is_relative()) p = fs::path(opt_.outDir) / p;
  return p.lexically_normal().string();
}

std::string Interpreter::goldenPath(const std::string& path, const SourceLoc& loc) const {
  fs::path p(path);
  if (p.is_relative()) {
    std::string base = opt_.goldenDir;
    if (base.empty()) base = loc.file ? loc.file->dir : ".";
    p = fs::path(base) / p;
  }
  return p.lexically_normal().string();
}

void Interpreter::needKnot(const ParamDict& p) const {
  if (!knot_) throw ScriptError(p.loc(), "'" + p.command() + "' needs a knot first (e.g. knot overhand)");
}

void Interpreter::recompute(const SourceLoc& loc) {
  (void)loc;
}

void Interpreter::knot(ParamDict& p) {
  KnotArgs k = decodeKnot(p);
  knot_ = resolveKnotArgs(k);
  recompute(k.spec.loc);
}

void Interpreter::layout(ParamDict& p) {
  layout_ = decodeLayout(p);
  if (knot_) recompute(layout_.loc);
}

void Interpreter::lift(ParamDict& p) {
  lift_ = decodeLift(p);
  if (knot_) recompute(lift_.loc);
}

void Interpreter::view(ParamDict& p) { settings_.view = decodeView(p); }

void Interpreter::show(ParamDict& p) {
  for (const std::string& part : decodeParts(p)) settings_.parts[part] = true;
}

void Interpreter::hide(ParamDict& p) {
  for (const std::string& part : decodeParts(p)) settings_.parts[part] = false;
}

void Interpreter::camera(ParamDict& p) { settings_.apply(decodeCamera(p)); }

void Interpreter::style(ParamDict& p) { settings_.apply(decodeStyle(p)); }

void Interpreter::size(ParamDict& p) {
  SizeArgs s = decodeSize(p);
  settings_.width = s.width;
  settings_.height = s.height;
}

void Interpreter::msaa(ParamDict& p) { settings_.msaa = decodeMsaa(p); }

void Interpreter::renderTo(const std::string& path, const SourceLoc& loc) {
  throw ScriptError(loc, "rendering '" + path + "': no renderer in this build", DiagnosticKind::Runtime);
}

void Interpreter::render(ParamDict& p) {
  OutputArgs o = decodeRender(p);
  needKnot(p);
  renderTo(outputPath(o.path), o.loc);
}

void Interpreter::exportScene(ParamDict& p) {
  ExportArgs e = decodeExport(p);
  needKnot(p);
  throw ScriptError(e.loc, "export " + e.format + ": not available in this build", DiagnosticKind::Runtime);
}

std::string Interpreter::query(const std::string& name, const SourceLoc& loc) {
  if (name == "view") return settings_.view;
  if (name == "size") return std::to_string(settings_.width) + "x" + std::to_string(settings_.height);
  if (!knot_) throw ScriptError(loc, "'print " + name + "' needs a knot first (e.g. knot overhand)");
  const core::GaussCode& code = knot_->code.open;
  if (name == "name") return knot_->name.empty() ? "(code)" : knot_->name;
  if (name == "code") return code.toString();
  if (name == "closed") return code.closure().toString(core::Notation::Signed);
  if (name == "crossings") return std::to_string(code.crossingCount());
  if (name == "units") return std::to_string(code.knotUnits().size());
  throw ScriptError(loc, "'print " + name + "' is not available in this build", DiagnosticKind::Runtime);
}

void Interpreter::print(ParamDict& p) {
  std::vector<PrintItem> items = decodePrint(p);
  std::string line;
  for (const PrintItem& it : items) {
    std::string piece = it.query ? query(it.name, it.loc) : it.name;
    line += (line.empty() ? "" : " ") + piece;
  }
  out() << line << '\n';
}

void Interpreter::expect(ParamDict& p) {
  ExpectArgs e = decodeExpect(p);
  needKnot(p);
  throw ScriptError(e.loc, "expect golden: no renderer in this build", DiagnosticKind::Runtime);
}

void Interpreter::animate(ParamDict& p) {
  AnimateArgs a = decodeAnimate(p);
  needKnot(p);
  auto fail = [&](const core::Error& e) {
    throw ScriptError(a.loc, e.message,
                      e.kind == core::ErrorKind::Input ? DiagnosticKind::Script : DiagnosticKind::Runtime);
  };
  if (settings_.view != "lift")
    throw ScriptError(a.loc, "animate draws the lift view; say 'view lift' before it (view " + settings_.view +
                                 " is not animated)");
  // The scene of the current knot, layout, lift, size, parts and camera direction.
  render::ViewOptions view;
  view.width = settings_.width;
  view.height = settings_.height;
  view.samples = std::max(1, settings_.msaa);
  view.smoothRope = lift_.method == "smooth";
  view.fingers = settings_.shown("fingers", true);
  view.grid = settings_.shown("grid", true);
  view.axes = settings_.shown("axes", false);
  if (settings_.camera.orbit) view.azimuthDeg = *settings_.camera.orbit;
  if (settings_.camera.elevation) view.elevationDeg = *settings_.camera.elevation;
  if (settings_.camera.ortho && *settings_.camera.ortho) view.projection = render::Projection::Orthographic;
  auto bg = settings_.style.colours.find("background");
  if (bg != settings_.style.colours.end())
    view.background = render::Color{bg->second[0], bg->second[1], bg->second[2], bg->second[3]};
  auto scene = liftSceneFor(knot_->code.open, layout_.method, view.smoothRope, view);
  if (!scene) fail(scene.error());
  core::CameraPose start;
  start.azimuth = view.azimuthDeg;
  start.elevation = view.elevationDeg;
  if (settings_.camera.fov) start.fov = *settings_.camera.fov;
  // Camera keys: fields not given are the starting camera's; no distance = fitted.
  core::CameraPose keyBase = start;
  keyBase.distance = settings_.camera.distance ? *settings_.camera.distance : 0;
  for (const CamkeyArgs& c : camkeys_) a.options.cameraKeys.push_back(c.resolve(keyBase));
  a.options.keyframes.insert(a.options.keyframes.end(), keyframes_.begin(), keyframes_.end());
  camkeys_.clear();
  keyframes_.clear();
  const double aspect = double(view.width) / view.height;
  auto plan = planForScene(a.options, *scene, start, aspect);
  if (!plan) fail(plan.error());
  auto backend = render::backendFromEnvironment();
  if (!backend) fail(backend.error());
  auto renderer = render::Renderer::create(*backend);
  if (!renderer) fail(renderer.error());
  AnimationLook look;
  look.settings.width = view.width;
  look.settings.height = view.height;
  look.settings.background = view.background;
  look.settings.samples = view.samples;
  look.projection = view.projection;
  look.captions = a.captions;
  AnimationJob job;
  job.timeline = plan->timeline;
  job.range = plan->range;
  for (const OutputArgs& o : a.outputs) job.outputs.push_back(outputPath(o.path));
  job.video.width = view.width;
  job.video.height = view.height;
  job.progress = a.progress;
  InterruptGuard guard;
  auto report = runAnimation(job, renderedFrames(**renderer, *scene, *plan, look), std::cerr);
  if (!report) fail(report.error());
  written_.insert(written_.end(), report->files.begin(), report->files.end());
  for (const std::string& line : report->summary) out() << line << '\n';
}

void Interpreter::camkey(ParamDict& p) {
  CamkeyArgs c = decodeCamkey(p);
  if (c.clear) camkeys_.clear();
  else camkeys_.push_back(c);
}

void Interpreter::keyframe(ParamDict& p) {
  KeyframeArgs k = decodeKeyframe(p);
  if (k.clear) keyframes_.clear();
  else keyframes_.push_back(k.keyframe);
}

}  // namespace knot::app
