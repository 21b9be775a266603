#include <iostream>

#include "app/exec/analyze_report.hpp"
#include "app/cli/cli.hpp"
#include "app/exec/weave_report.hpp"
#include "core/codes/catalog.hpp"

namespace knot::app {

// `knotbench weave KNOT [--cut N] [--layout M] [--plain] [--json]`: Algorithm 4 from both
// ends and Algorithm 5 on the chosen layout (paper §5).
int cmdWeave(ArgList& args) {
  const bool json = args.flag("--json");
  const bool plain = args.flag("--plain");
  const std::string method = args.value("--layout").value_or("balanced");
  std::size_t cut = 0;
  if (!readCutOption(args, cut)) return reportUsage("--cut takes a pass index (0, 1, ...)");
  auto pos = args.positionals();
  if (!args.error().empty()) return reportUsage(args.error());
  if (pos.size() != 1) return reportUsage("weave takes one KNOT (see 'knotbench weave --help')");
  auto knot = core::resolveKnot(pos[0], cut);
  if (!knot) return reportError(knot.error(), pos[0]);

  const WeaveReport report = makeWeaveReport(knot->code);
  // ALIGN needs a certified layout; a layout missing from this build leaves it out.
  core::Result<core::AlignedDiagram> aligned = core::Error::runtime("no layout");
  auto layout = layoutByMethod(report.code, method);
  if (layout) {
    aligned = alignFirstSequence(*layout, report.best, plain);
    if (!aligned && aligned.error().kind == core::ErrorKind::Internal) return reportError(aligned.error());
  } else if (layout.error().kind == core::ErrorKind::Refused) {
    aligned = layout.error();
  } else {
    return reportError(layout.error());
  }
  if (json) {
    core::Json j = core::Json::object();
    j.set("name", knot->name);
    j.set("code", report.code.toString());
    j.set("crossings", report.code.crossingCount());
    if (knot->code.closed) j.set("cut", cut);
    core::Json w = weavingJson(report);
    w.set("aligned", alignedJson(aligned));
    j.set("weaving", w);
    std::cout << j.dump() << '\n';
    return kExitOk;
  }
  if (!knot->name.empty()) std::cout << "name:        " << knot->name << '\n';
  if (knot->code.closed) std::cout << "cut:         " << cut << " of " << knot->code.closed->size() << '\n';
  printWeaveReport(std::cout, report);
  std::cout << "aligned:     " << alignedSummary(aligned) << '\n';
  return kExitOk;
}

}  // namespace knot::app
