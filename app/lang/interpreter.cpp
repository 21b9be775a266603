#include "app/lang/interpreter.hpp"

#include <filesystem>
#include <iostream>

namespace knot::app {

namespace fs = std::filesystem;

namespace {

SessionOptions sessionOptions(const InterpreterOptions& o) {
  SessionOptions s;
  s.outDir = o.outDir;
  s.renderer = o.renderer;
  return s;
}

}  // namespace

Interpreter::Interpreter(InterpreterOptions options) : opt_(std::move(options)), session_(sessionOptions(opt_)) {}

Interpreter::~Interpreter() = default;

std::ostream& Interpreter::out() const { return opt_.out ? *opt_.out : std::cout; }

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
  if (!session_.hasKnot()) throw ScriptError(p.loc(), "'" + p.command() + "' needs a knot first (e.g. knot overhand)");
}

void Interpreter::fail(const core::Error& e, const SourceLoc& loc) const {
  throwSessionError(e, loc, {knotLoc_, layoutLoc_, liftLoc_}, session_);
}

void Interpreter::knot(ParamDict& p) {
  KnotCommand k = decodeKnot(p);
  // Resolved, and realizable (Lemma 6: both ends in the outer face) whatever the layout;
  // a failing knot leaves the previous one.
  if (auto ok = session_.setKnot(k.args); !ok) throwKnotError(ok.error(), k);
  knotLoc_ = k.spec.loc;
}

void Interpreter::layout(ParamDict& p) {
  LayoutCommand c = decodeLayout(p);
  session_.setLayout(c.args);
  layoutLoc_ = c.loc;
}

void Interpreter::lift(ParamDict& p) {
  LiftCommand c = decodeLift(p);
  session_.setLift(c.spec);
  liftLoc_ = c.loc;
}

void Interpreter::view(ParamDict& p) { session_.scene().view = decodeView(p); }

void Interpreter::show(ParamDict& p) {
  for (render::ScenePart part : decodeParts(p)) session_.scene().parts[part] = true;
}

void Interpreter::hide(ParamDict& p) {
  for (render::ScenePart part : decodeParts(p)) session_.scene().parts[part] = false;
}

void Interpreter::camera(ParamDict& p) { applyCamera(session_.scene().camera, decodeCamera(p)); }

void Interpreter::style(ParamDict& p) { session_.scene().style.apply(decodeStyle(p)); }

void Interpreter::size(ParamDict& p) {
  const ImageSize s = decodeSize(p);
  session_.scene().width = s.width;
  session_.scene().height = s.height;
}

void Interpreter::msaa(ParamDict& p) { session_.scene().samples = decodeMsaa(p); }

void Interpreter::renderTo(const std::string& path, const SourceLoc& loc) { take(session_.writeImage(path), loc); }

void Interpreter::render(ParamDict& p) {
  OutputArgs o = decodeRender(p);
  needKnot(p);
  take(session_.writeImage(o.path), o.loc);
}

void Interpreter::exportScene(ParamDict& p) {
  ExportCommand e = decodeExport(p);
  needKnot(p);
  take(session_.exportFile(e.args), e.loc);
}

std::string Interpreter::query(Query q, const SourceLoc& loc) { return take(session_.query(q), loc); }

void Interpreter::print(ParamDict& p) {
  std::string line;
  for (const PrintItem& it : decodePrint(p)) line += (line.empty() ? "" : " ") + (it.query ? query(*it.query, it.loc) : it.text);
  out() << line << '\n';
}

// ---- golden frames ----

void Interpreter::expect(ParamDict& p) {
  ExpectArgs e = decodeExpect(p);
  if (!e.values.empty()) {
    std::string failed;
    for (const auto& v : e.values) {
      const std::string got = query(v.query, v.loc);
      if (got != v.expected) failed += (failed.empty() ? "" : "; ") + v.name + " is '" + got + "', not '" + v.expected + "'";
    }
    if (!failed.empty()) throw ScriptError(e.loc, "expectation failed: " + failed, DiagnosticKind::Mismatch);
    return;
  }
  needKnot(p);
  GoldenRequest rq;
  rq.goldenPath = goldenPath(e.golden, e.loc);
  rq.outStem = session_.outputPath(fs::path(e.golden).replace_extension().string());
  rq.tolerance = e.tolerance;
  rq.update = opt_.update;
  const GoldenResult r = take(session_.checkGolden(rq), e.loc);
  if (r.passed()) {
    out() << r.message << '\n';
    return;
  }
  Diagnostic d{DiagnosticKind::Mismatch, e.loc, r.message, {}};
  for (const std::string& n : r.notes) d.notes.emplace_back(SourceLoc{}, n);
  throw ScriptError(d);
}

// ---- animation (docs/animation.md) ----

void Interpreter::animate(ParamDict& p) {
  AnimateCommand a = decodeAnimate(p);
  needKnot(p);
  // Camera keys: fields not given are the starting camera's; no distance = fitted.
  const core::CameraPose keyBase = session_.startPose();
  for (const CamkeyArgs& c : camkeys_) a.args.options.cameraKeys.push_back(c.resolve(keyBase));
  a.args.options.keyframes.insert(a.args.options.keyframes.end(), keyframes_.begin(), keyframes_.end());
  camkeys_.clear();
  keyframes_.clear();
  for (const std::string& line : take(session_.animate(a.args, std::cerr), a.loc)) out() << line << '\n';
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
