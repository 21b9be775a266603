#include "app/interpreter.hpp"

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
  throw ScriptError(a.loc, "animate: no renderer in this build", DiagnosticKind::Runtime);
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
