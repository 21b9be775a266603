#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/cli/cli.hpp"
#include "app/cli/cli_args.hpp"
#include "app/exec/analyze_report.hpp"
#include "app/exec/session.hpp"
#include "app/exec/weave_report.hpp"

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

// `knotbench analyze KNOT [--layout paper|balanced] [--cut N] [--table FILE] [--json]` (paper §3).
int cmdAnalyze(ArgList& args) {
  const bool json = args.flag("--json");
  KnotArgs knot;
  LayoutArgs layout;
  std::optional<std::string> err = readKnotOptions(args, knot);
  if (!err) err = readLayoutOption(args, layout);
  if (!err) err = readKnotPositional(args, knot, "analyze");
  if (err) return reportUsage("analyze: " + *err);
  Session s;
  s.setLayout(layout);
  if (auto ok = s.setKnot(knot); !ok) return reportKnotError(ok.error(), knot);
  auto built = s.build();
  if (!built) return reportError(built.error());
  const core::BuildResult& b = **built;
  const AnalyzeReport report = analyzeReport(b);
  if (json) {
    core::Json j = core::Json::object();
    j.set("name", b.knot.name);
    core::Json body = analyzeJson(report);
    if (b.knot.code.closed) body["input"].set("cut", knot.spec.cut);
    // Keys in documented order: name, input, layout, lift, bounds, used, weaving.
    for (const char* key : {"input", "layout", "lift", "bounds", "used"}) j.set(key, body[key]);
    const WeaveReport weaving = makeWeaveReport(b.knot.code);
    core::Json w = weavingJson(weaving);
    w.set("aligned", alignedJson(core::alignBuilt(b, core::AlignSpec{0, true})));
    j.set("weaving", w);
    std::cout << j.dump() << '\n';
    return kExitOk;
  }
  if (!b.knot.name.empty()) std::cout << "name:         " << b.knot.name << '\n';
  if (b.knot.code.closed) std::cout << "cut:          " << knot.spec.cut << " of " << b.knot.code.closed->size() << '\n';
  printReport(std::cout, report);
  return kExitOk;
}

}  // namespace knot::app
