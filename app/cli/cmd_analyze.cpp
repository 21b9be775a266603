#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/exec/analyze_report.hpp"
#include "app/cli/cli.hpp"
#include "app/lang/commands.hpp"
#include "app/exec/weave_report.hpp"
#include "core/codes/catalog.hpp"

namespace knot::app {

namespace {

std::string fixed(double x, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << x;
  return os.str();
}

std::string yesNo(bool b) { return b ? "within" : "OUTSIDE"; }

void printReport(std::ostream& os, const AnalyzeReport& r) {
  const core::Diagram& d = r.diagram;
  const core::GraspBounds& b = r.bounds;
  os << "code:         " << r.code.toString() << '\n';
  os << "crossings:    " << r.code.crossingCount() << '\n';
  os << "layout:       " << d.method << ", " << d.segmentCount() << " segments, "
     << (d.certified ? "certified" : "NOT certified") << '\n';
  os << "  min crossing angle " << fixed(d.quality.minCrossingAngleDeg, 1) << " deg, min clearance "
     << std::setprecision(3) << d.quality.minClearance << " of the diameter, max strand turn at a crossing "
     << fixed(d.quality.maxStrandTurnDeg, 1) << " deg\n";
  os << "lift:         " << r.lift.method << " (Theorem 11), " << r.lift.vertices.size() << " vertices, "
     << (r.lift.certified ? "certified" : "NOT certified") << '\n';
  os << "segments:     " << r.used.segments << " used; bounds " << b.segmentsLower << " .. " << b.segmentsUpper
     << " (Theorem 10), " << yesNo(r.used.segmentsWithinBounds) << '\n';
  os << "fingers:      " << r.used.fingers << " to immobilise; bounds " << b.fingersLower << " .. " << b.fingersUpper
     << " (Corollary 1), " << yesNo(r.used.fingersWithinBounds) << '\n';
  os << "folding:      " << b.foldLinks << " links and " << b.foldFingers << " fixed fingers (Theorem 12), "
     << b.slidingFingers << " sliding fingers (Theorem 15)\n";
}

}  // namespace

// `knotbench analyze KNOT [--layout paper|balanced] [--cut N] [--json]` (paper §3).
int cmdAnalyze(ArgList& args) {
  const bool json = args.flag("--json");
  const std::string method = args.value("--layout").value_or("balanced");
  std::size_t cut = 0;
  if (!readCutOption(args, cut)) return reportUsage("--cut takes a pass index (0, 1, ...)");
  auto pos = args.positionals();
  if (!args.error().empty()) return reportUsage(args.error());
  if (pos.size() != 1) return reportUsage("analyze takes one KNOT (see 'knotbench analyze --help')");
  bool known = false;
  for (const auto& m : layoutMethods()) known = known || m == method;
  if (!known) return reportUsage("unknown layout '" + method + "' (balanced or paper)");
  auto knot = core::resolveKnot(pos[0], cut);
  if (!knot) return reportError(knot.error(), pos[0]);

  auto report = analyzeCode(knot->code.open, method);
  if (!report) return reportError(report.error());
  if (json) {
    core::Json j = core::Json::object();
    j.set("name", knot->name);
    core::Json body = analyzeJson(*report);
    if (knot->code.closed) body["input"].set("cut", cut);
    // Keys in documented order: name, input, layout, lift, bounds, used, weaving.
    for (const char* key : {"input", "layout", "lift", "bounds", "used"}) j.set(key, body[key]);
    const WeaveReport weaving = makeWeaveReport(knot->code);
    core::Json w = weavingJson(weaving);
    w.set("aligned", alignedJson(alignFirstSequence(report->diagram, weaving.best)));
    j.set("weaving", w);
    std::cout << j.dump() << '\n';
    return kExitOk;
  }
  if (!knot->name.empty()) std::cout << "name:         " << knot->name << '\n';
  if (knot->code.closed) std::cout << "cut:          " << cut << " of " << knot->code.closed->size() << '\n';
  printReport(std::cout, *report);
  return kExitOk;
}

}  // namespace knot::app
