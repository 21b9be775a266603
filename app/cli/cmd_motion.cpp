// `knotbench motion`: plans and certifies a tying motion through the Session (the script's
// `export motion` makes the same call) and reports it beside the paper's bounds.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "app/cli/cli.hpp"
#include "app/exec/verbosity.hpp"
#include "app/cli/cli_args.hpp"
#include "app/exec/identify_report.hpp"
#include "app/exec/session.hpp"
#include "app/exec/values.hpp"
#include "render/image.hpp"

namespace knot::app {

namespace {

// One try of the pipeline, for --json.
core::Json attemptJson(const core::Attempt& a) {
  core::Json j = core::Json::object();
  j.set("layout", core::layoutMethodName(a.layout));
  if (a.motion) {
    if (!a.motion->align.empty()) {
      j.set("align", a.motion->align);
      j.set("align_method", a.motion->alignMethod);
    }
    j.set("change", a.motion->change);
    j.set("flattened", a.motion->flattened);
    j.set("spread", a.motion->spread);
    j.set("local_spreads", a.motion->localSpreads);
    j.set("rope_scale", a.motion->ropeScale);
    if (!a.motion->method.empty()) j.set("method", a.motion->method);
  }
  j.set("certified", a.succeeded);
  if (!a.succeeded) j.set("failure", a.failure);
  return j;
}

// "2.4 % of the knot's size (diameter)", and why it is thin when it is under
// core::kReadableRopeShare; `fewerLinksKept`: a fixed-finger fold that kept another
// layout than the default one for its fewer links (MotionReport::fewerLinksKept), whose
// rope the default layout may beat.
std::string ropeText(double share, bool fewerLinksKept) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.2f %% of the knot's size (diameter)", 100 * share);
  std::string out = buf;
  if (share < core::kReadableRopeShare) {
    out += "; thin: the target's strands come this close (the rope is 0.3 of the least clearance)";
    if (fewerLinksKept)
      out += std::string("; the fewest links come with this rope, and --layout ") +
             core::layoutMethodName(core::kDefaultLayout) + " may give a thicker one with more links";
  }
  return out;
}

// "0.8", "0.64": a share of the rope.
std::string fmtShare(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

// "3_1 (chirality table)" or "unknot" for the text report.
std::string tiedText(const core::Identification& id) {
  const auto lines = identificationLines(id, true);
  std::string s = lines.front().second;
  for (const auto& [label, value] : lines)
    if (label == "chirality") s += " (chirality " + value.substr(0, value.find(':')) + ")";
  return s;
}

}  // namespace

int cmdMotion(ArgList& args) {
  KnotArgs knot;
  LayoutArgs layout;
  core::MotionSpec spec;
  const std::string kindName = args.value("--motion").value_or("fold-sliding");
  const std::vector<std::string> outputs = readOutputs(args);
  const bool json = args.flag("--json");
  std::optional<std::string> err = readKnotOptions(args, knot);
  if (!err) err = readLayoutOption(args, layout);
  if (auto f = args.value("--fps"); f && !err) {
    const auto fps = parseNumber(*f);
    if (!fps || !checkFps(*fps)) err = "--fps takes frames per second (0 < F <= " + std::to_string(int(kMaxFps)) + ")";
    else spec.fps = *fps;
  }
  if (!err) err = readKnotPositional(args, knot, "motion");
  if (!err && outputs.size() > 1) err = "writes one file: give -o once";
  const bool toStdout = !outputs.empty() && outputs.front() == "-";
  if (!err && toStdout && json) err = "-o - and --json both write to standard output; give one";
  if (err) return reportUsage("motion: " + *err);
  auto kind = core::parseMotionKind(kindName);
  if (!kind) return reportError(kind.error());
  spec.kind = *kind;
  Session s;
  s.setLayout(layout);
  if (auto ok = s.setKnot(knot); !ok) return reportKnotError(ok.error(), knot);
  auto report = s.planMotion(spec);
  if (!report) return reportError(report.error());
  const core::PlannedMotion& planned = report->built.planned;
  const core::Motion& m = planned.motion;
  const std::string layoutUsed = core::layoutMethodName(report->built.build.layout);
  const int k = report->built.build.knot.code.open.crossingCount();
  const int targetLinks = static_cast<int>(planned.target.vertices.size()) - 1;
  // The knot the final frame ties, named from that frame's projection (signs included).
  const auto tied = core::identifyFinalFrame(planned);
  std::optional<Written> wrote;
  if (!outputs.empty()) {
    auto w = s.writeMotion(outputs.front(), report.value());
    if (!w) return reportError(w.error());
    wrote = *w;
  }
  if (json) {
    core::Json j = core::Json::object();
    j.set("motion", core::motionKindName(m.kind));
    j.set("layout", layoutUsed);
    j.set("target_code", m.target.toString());
    j.set("links", m.links);
    j.set("fingers_used", m.fingersUsed);
    j.set("regrasps", m.regrasps);
    j.set("duration", m.duration());
    j.set("states_checked", static_cast<long long>(planned.statesChecked));
    j.set("min_clearance", planned.minClearance);
    j.set("rope_radius", m.ropeRadius);
    j.set("rope_share", core::ropeDiameterShare(m));
    if (!planned.alignMethod.empty()) {
      j.set("align_method", planned.alignMethod);
      j.set("align_readable", planned.relaxedAlign);
      j.set("rope_thinned", planned.ropeThinned);
    }
    if (!planned.untangleMethod.empty()) j.set("untangle_method", planned.untangleMethod);
    core::Json b = core::Json::object();
    b.set("fold_fixed_links", 6 * k - 3);
    // The proof of Theorem 12 adds at most two links per link of the arc it folds: for a
    // target of S links (2k − 1 on the paper's layout), 3S.
    b.set("target_links", targetLinks);
    b.set("fold_fixed_links_for_target", 3 * targetLinks);
    b.set("fold_fixed_fingers", 6 * k - 2);
    b.set("sliding_fingers", 2 * k);
    b.set("weave_regrasps", planned.weaveRegrasps);
    j.set("bounds", b);
    if (tied) {
      j.set("final_knot", identificationJson(tied.value()));
    } else {
      core::Json e = core::Json::object();
      e.set("error", tied.error().message);
      j.set("final_knot", e);
    }
    core::Json tries = core::Json::array();
    for (const core::Attempt& a : report->built.attempts) tries.push(attemptJson(a));
    j.set("attempts", tries);
    std::cout << j.dump() << '\n';
    return kExitOk;
  }
  // With -o -, standard output holds the motion, and the report goes to standard error.
  std::ostream& os = toStdout ? noteStream() : std::cout;
  std::size_t failed = 0;
  for (const core::Attempt& a : report->built.attempts) failed += !a.succeeded;
  os << "motion:          " << core::motionKindName(m.kind) << " (certified: " << planned.statesChecked
            << " states checked)\n"
            << "layout:          " << layoutUsed << (report->layoutNote.empty() ? "" : " (" + report->layoutNote + ")")
            << '\n'
            << "target:          " << m.target.toString() << '\n'
            << "ties:            " << (tied ? tiedText(tied.value()) : "not named: " + tied.error().message) << '\n'
            << "duration:        " << m.duration() << " s at " << spec.fps << " fps\n"
            << "links:           " << m.links << "   (fixed fingers, Theorem 12: at most " << 6 * k - 3
            << "; its proof on this " << targetLinks << "-link target: " << 3 * targetLinks << ")\n"
            << "fingers:         " << m.fingersUsed << "   (sliding, Theorem 15: " << 2 * k
            << "; fixed, Theorem 12: " << 6 * k - 2 << ")\n"
            << "re-grasps shown: " << m.regrasps << '\n'
            << "rope:            "
            << ropeText(core::ropeDiameterShare(m), report->fewerLinksKept)
            << '\n';
  if (!planned.alignMethod.empty())
    os << "aligned by:      " << planned.alignMethod << (planned.relaxedAlign ? ", readable" : "")
              << (planned.ropeThinned ? " (rope " + fmtShare(planned.ropeScale) + " as thick as it carries)" : "") << '\n';
  if (!planned.untangleMethod.empty()) os << "untangled by:    " << planned.untangleMethod << '\n';
  os << "tries:           " << report->built.attempts.size() << " (" << failed << " did not certify";
  if (failed > 0) os << "; --json lists them";
  os << ")\n";
  if (wrote) noteStream() << wrote->summary << '\n';
  return kExitOk;
}

}  // namespace knot::app
