#include "app/check_target.hpp"

namespace knot::app {

void CheckTarget::needKnot(const ParamDict& p) const {
  if (!haveKnot_)
    throw ScriptError(p.loc(), "'" + p.command() + "' needs a knot first (e.g. knot overhand)");
}

void CheckTarget::knot(ParamDict& p) {
  ++commands_;
  resolveKnotArgs(decodeKnot(p));
  haveKnot_ = true;
}

void CheckTarget::layout(ParamDict& p) {
  ++commands_;
  decodeLayout(p);
}

void CheckTarget::lift(ParamDict& p) {
  ++commands_;
  decodeLift(p);
}

void CheckTarget::view(ParamDict& p) {
  ++commands_;
  settings_.view = decodeView(p);
}

void CheckTarget::show(ParamDict& p) {
  ++commands_;
  for (const std::string& part : decodeParts(p)) settings_.parts[part] = true;
}

void CheckTarget::hide(ParamDict& p) {
  ++commands_;
  for (const std::string& part : decodeParts(p)) settings_.parts[part] = false;
}

void CheckTarget::camera(ParamDict& p) {
  ++commands_;
  settings_.apply(decodeCamera(p));
}

void CheckTarget::style(ParamDict& p) {
  ++commands_;
  settings_.apply(decodeStyle(p));
}

void CheckTarget::size(ParamDict& p) {
  ++commands_;
  SizeArgs s = decodeSize(p);
  settings_.width = s.width;
  settings_.height = s.height;
}

void CheckTarget::msaa(ParamDict& p) {
  ++commands_;
  settings_.msaa = decodeMsaa(p);
}

void CheckTarget::render(ParamDict& p) {
  ++commands_;
  decodeRender(p);
  needKnot(p);
}

void CheckTarget::exportScene(ParamDict& p) {
  ++commands_;
  decodeExport(p);
  needKnot(p);
}

void CheckTarget::print(ParamDict& p) {
  ++commands_;
  for (const PrintItem& it : decodePrint(p))
    if (it.query) needKnot(p);
}

void CheckTarget::expect(ParamDict& p) {
  ++commands_;
  decodeExpect(p);
  needKnot(p);
}

}  // namespace knot::app
