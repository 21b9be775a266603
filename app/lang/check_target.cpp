#include "app/lang/check_target.hpp"

#include "app/exec/tying.hpp"

namespace knot::app {

namespace {

// A session that never draws: a check must not need a GL context.
SessionOptions checkOnly() {
  SessionOptions o;
  o.renderer = []() -> core::Result<std::unique_ptr<render::Renderer>> {
    return core::Error::internal("knotbench check draws nothing");
  };
  return o;
}

}  // namespace

CheckTarget::CheckTarget() : session_(checkOnly()) {}

void CheckTarget::needKnot(const ParamDict& p) const {
  if (!session_.hasKnot())
    throw ScriptError(p.loc(), "'" + p.command() + "' needs a knot first (e.g. knot overhand)");
}

void CheckTarget::check(core::Result<void> r, const SourceLoc& loc) const {
  if (!r) throwSessionError(r.error(), loc, {knotLoc_, layoutLoc_, liftLoc_}, session_);
}

void CheckTarget::knot(ParamDict& p) {
  ++commands_;
  KnotCommand k = decodeKnot(p);
  // Resolved and realizable (Lemma 6), as a run checks it; layouts are not computed.
  if (auto ok = session_.setKnot(k.args); !ok) throwKnotError(ok.error(), k);
  knotLoc_ = k.spec.loc;
}

void CheckTarget::layout(ParamDict& p) {
  ++commands_;
  LayoutCommand c = decodeLayout(p);
  session_.setLayout(c.args);
  layoutLoc_ = c.loc;
}

void CheckTarget::lift(ParamDict& p) {
  ++commands_;
  LiftCommand c = decodeLift(p);
  session_.setLift(c.spec);
  liftLoc_ = c.loc;
}

void CheckTarget::view(ParamDict& p) {
  ++commands_;
  session_.scene().view = decodeView(p);
}

void CheckTarget::show(ParamDict& p) {
  ++commands_;
  for (render::ScenePart part : decodeParts(p)) session_.scene().parts[part] = true;
}

void CheckTarget::hide(ParamDict& p) {
  ++commands_;
  for (render::ScenePart part : decodeParts(p)) session_.scene().parts[part] = false;
}

void CheckTarget::camera(ParamDict& p) {
  ++commands_;
  applyCamera(session_.scene().camera, decodeCamera(p));
}

void CheckTarget::style(ParamDict& p) {
  ++commands_;
  session_.scene().style.apply(decodeStyle(p));
}

void CheckTarget::size(ParamDict& p) {
  ++commands_;
  applySize(session_.scene(), decodeSize(p));
}

void CheckTarget::title(ParamDict& p) {
  ++commands_;
  session_.scene().title = decodeTitle(p);
}

void CheckTarget::msaa(ParamDict& p) {
  ++commands_;
  session_.scene().samples = decodeMsaa(p);
}

void CheckTarget::render(ParamDict& p) {
  ++commands_;
  OutputArgs o = decodeRender(p);
  needKnot(p);
  check(session_.checkImage(), o.loc);
  check(session_.checkBuild(), o.loc);
}

void CheckTarget::exportScene(ParamDict& p) {
  ++commands_;
  ExportCommand e = decodeExport(p);
  needKnot(p);
  check(session_.checkBuild(), e.loc);
}

void CheckTarget::print(ParamDict& p) {
  ++commands_;
  for (const PrintItem& it : decodePrint(p)) {
    if (!it.query) continue;
    check(session_.checkQuery(*it.query), it.loc);
    if (queryNeedsKnot(*it.query)) check(session_.checkBuild(), it.loc);
  }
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
  if (!e.golden.empty()) {
    needKnot(p);
    check(session_.checkImage(), e.loc);
    check(session_.checkBuild(), e.loc);
  }
  for (const auto& v : e.values) {
    check(session_.checkQuery(v.query), v.loc);
    if (queryNeedsKnot(v.query)) check(session_.checkBuild(), v.loc);
  }
}

void CheckTarget::animate(ParamDict& p) {
  ++commands_;
  AnimateCommand c = decodeAnimate(p);
  needKnot(p);
  const core::CameraPose keyBase = session_.startPose();
  for (const CamkeyArgs& k : camkeys_) c.args.options.cameraKeys.push_back(k.resolve(keyBase));
  c.args.options.keyframes.insert(c.args.options.keyframes.end(), keyframes_.begin(), keyframes_.end());
  camkeys_.clear();
  keyframes_.clear();
  check(session_.checkAnimate(c.args), c.loc);
}

void CheckTarget::camkey(ParamDict& p) {
  ++commands_;
  CamkeyArgs c = decodeCamkey(p);
  if (c.clear) camkeys_.clear();
  else camkeys_.push_back(c);
}

void CheckTarget::keyframe(ParamDict& p) {
  ++commands_;
  KeyframeArgs k = decodeKeyframe(p);
  if (k.clear) keyframes_.clear();
  else keyframes_.push_back(k.keyframe);
}

}  // namespace knot::app
