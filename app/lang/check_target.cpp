#include "app/lang/check_target.hpp"

#include "app/lang/animate_command.hpp"
#include "app/exec/tying.hpp"
#include "app/exec/session.hpp"

namespace knot::app {

void CheckTarget::needKnot(const ParamDict& p) const {
  if (!haveKnot_)
    throw ScriptError(p.loc(), "'" + p.command() + "' needs a knot first (e.g. knot overhand)");
}

void CheckTarget::knot(ParamDict& p) {
  ++commands_;
  KnotCommand k = decodeKnot(p);
  // Resolved and realizable (Lemma 6), as a run checks it; layouts are not computed.
  if (auto knot = resolveKnotArgs(k.args, true); !knot) throwKnotError(knot.error(), k);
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
  scene_.view = decodeView(p);
}

void CheckTarget::show(ParamDict& p) {
  ++commands_;
  for (render::ScenePart part : decodeParts(p)) scene_.parts[part] = true;
}

void CheckTarget::hide(ParamDict& p) {
  ++commands_;
  for (render::ScenePart part : decodeParts(p)) scene_.parts[part] = false;
}

void CheckTarget::camera(ParamDict& p) {
  ++commands_;
  applyCamera(scene_.camera, decodeCamera(p));
}

void CheckTarget::style(ParamDict& p) {
  ++commands_;
  scene_.style.apply(decodeStyle(p));
}

void CheckTarget::size(ParamDict& p) {
  ++commands_;
  const ImageSize s = decodeSize(p);
  scene_.width = s.width;
  scene_.height = s.height;
}

void CheckTarget::msaa(ParamDict& p) {
  ++commands_;
  scene_.samples = decodeMsaa(p);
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
    if (it.query && queryNeedsKnot(*it.query)) needKnot(p);
}

void CheckTarget::expect(ParamDict& p) {
  ++commands_;
  ExpectArgs e = decodeExpect(p);
  CheckResult c;
  c.kind = e.golden.empty() ? CheckKind::Value : CheckKind::Golden;
  c.name = expectName(e);
  c.location = e.loc.str();
  c.line = e.loc.line;
  planned_.push_back(c);
  if (!e.golden.empty()) needKnot(p);
  for (const auto& v : e.values)
    if (queryNeedsKnot(v.query)) needKnot(p);
}

void CheckTarget::animate(ParamDict& p) {
  ++commands_;
  AnimateCommand c = decodeAnimate(p);
  AnimateArgs& a = c.args;
  needKnot(p);
  a.options.cameraKeys = cameraKeys_;
  a.options.keyframes = keyframes_;
  cameraKeys_.clear();
  keyframes_.clear();
  // The same planning as a run, from a default camera: motion parameters, frame range.
  auto plan = planAnimation(optionsForEarlyCheck(a.options), core::CameraPose{});
  if (!plan) throw ScriptError(c.loc, plan.error().message);
}

void CheckTarget::camkey(ParamDict& p) {
  ++commands_;
  CamkeyArgs c = decodeCamkey(p);
  if (c.clear) cameraKeys_.clear();
  else cameraKeys_.push_back(c.resolve(core::CameraPose{}));
}

void CheckTarget::keyframe(ParamDict& p) {
  ++commands_;
  KeyframeArgs k = decodeKeyframe(p);
  if (k.clear) keyframes_.clear();
  else keyframes_.push_back(k.keyframe);
}

}  // namespace knot::app
