#include "app/lang/interpreter.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>

namespace knot::app {

namespace fs = std::filesystem;

namespace {

// What a golden check found, into its test case.
void recordGolden(CheckResult& c, const GoldenResult& r) {
  c.message = r.message;
  c.measured = r.measured;
  c.actual = r.actualPath;
  c.expected = r.expectedPath;
  c.diff = r.diffPath;
  c.candidate = r.candidatePath;
}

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

void Interpreter::size(ParamDict& p) { applySize(session_.scene(), decodeSize(p)); }

void Interpreter::title(ParamDict& p) { session_.scene().title = decodeTitle(p); }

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
  const auto started = std::chrono::steady_clock::now();
  CheckResult check;
  check.kind = e.golden.empty() ? CheckKind::Value : CheckKind::Golden;
  check.name = expectName(e);
  check.location = e.loc.str();
  check.line = e.loc.line;
  auto record = [&](CheckStatus status) {
    check.status = status;
    check.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    checks_.push_back(check);
    awaitingDiagnostic_.reset();
    if (status == CheckStatus::Failed || status == CheckStatus::Error) awaitingDiagnostic_ = checks_.size() - 1;
  };
  try {
    if (check.kind == CheckKind::Golden) {
      needKnot(p);
      expectGolden(e, check);
    } else {
      std::string failed, found;
      for (const auto& v : e.values) {
        const std::string got = query(v.query, v.loc);
        if (got != v.expected) failed += (failed.empty() ? "" : "; ") + v.name + " is '" + got + "', not '" + v.expected + "'";
        found += (found.empty() ? "" : ", ") + v.name + " is '" + got + "'";
      }
      if (!failed.empty()) throw ScriptError(e.loc, "expectation failed: " + failed, DiagnosticKind::Mismatch);
      check.message = found;
    }
  } catch (const ScriptError& err) {
    check.message = err.diagnostic().message;
    for (const auto& n : err.diagnostic().notes) check.notes.push_back(n.second);
    record(err.diagnostic().kind == DiagnosticKind::Mismatch ? CheckStatus::Failed : CheckStatus::Error);
    throw;
  }
  record(CheckStatus::Passed);
}

void Interpreter::expectGolden(const ExpectArgs& e, CheckResult& check) {
  GoldenRequest rq;
  rq.goldenPath = goldenPath(e.golden, e.loc);
  rq.outStem = session_.outputPath(fs::path(e.golden).replace_extension().string());
  rq.tolerance = e.tolerance;
  rq.update = opt_.update;
  check.golden = rq.goldenPath;
  check.allowed = describeAllowed(rq.tolerance);
  GoldenResult r = take(session_.checkGolden(rq), e.loc);
  recordGolden(check, r);
  if (r.write) {
    GoldenRequest again = rq;
    again.update = UpdateGoldens::None;
    // The check is recorded after this returns, at index checks_.size().
    pending_.push_back({std::move(*r.write), again, checks_.size()});
  }
  if (r.passed()) {
    out() << r.message << '\n';
    return;
  }
  Diagnostic d{DiagnosticKind::Mismatch, e.loc, r.message, {}};
  for (const std::string& n : r.notes) d.notes.emplace_back(SourceLoc{}, n);
  throw ScriptError(d);
}

void Interpreter::noteDiagnostic(const Diagnostic& d) {
  if (awaitingDiagnostic_) {
    CheckResult& c = checks_[*awaitingDiagnostic_];
    c.detail = formatDiagnostic(d);
    c.notes.clear();
    for (const auto& n : d.notes) c.notes.push_back(n.first.valid() ? n.first.str() + ": " + n.second : n.second);
    awaitingDiagnostic_.reset();
    return;
  }
  CheckResult c;
  c.kind = CheckKind::Script;
  c.name = d.loc.file ? fs::path(d.loc.file->name).filename().string() : "script";
  c.status = d.kind == DiagnosticKind::Mismatch ? CheckStatus::Failed : CheckStatus::Error;
  c.location = d.loc.valid() ? d.loc.str() : "";
  c.line = d.loc.line;
  c.message = d.message;
  c.detail = formatDiagnostic(d);
  for (const auto& n : d.notes) c.notes.push_back(n.first.valid() ? n.first.str() + ": " + n.second : n.second);
  checks_.push_back(c);
}

core::Result<std::vector<std::string>> Interpreter::finishGoldens(bool commit) {
  std::vector<std::string> lines;
  std::vector<PendingGolden> pending;
  pending.swap(pending_);
  for (PendingGolden& p : pending) {
    CheckResult& c = checks_[p.check];
    if (commit) {
      if (auto w = commitGolden(p.write); !w) return w.error();
      c.written = p.write.path;
      lines.push_back("wrote golden '" + p.write.path + "' and its sidecar");
      continue;
    }
    auto r = checkGolden(p.write.image, p.request);
    if (!r) return r.error();
    const std::string why = "not updated: the script failed";
    c.status = r->passed() ? CheckStatus::Passed : CheckStatus::Failed;
    recordGolden(c, *r);
    c.message += " (" + why + ")";
    c.notes = r->notes;
    lines.push_back("golden '" + p.write.path + "' " + why + ", so it was not written");
  }
  return lines;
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
