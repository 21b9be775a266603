#include <iostream>

#include "app/cli.hpp"
#include "app/weave_report.hpp"
#include "core/catalog.hpp"

namespace knot::app {

// `knotbench weave KNOT [--cut N] [--json]`: Algorithm 4 from both ends (paper §5).
int cmdWeave(ArgList& args) {
  const bool json = args.flag("--json");
  std::size_t cut = 0;
  if (!readCutOption(args, cut)) return reportUsage("--cut takes a pass index (0, 1, ...)");
  auto pos = args.positionals();
  if (!args.error().empty()) return reportUsage(args.error());
  if (pos.size() != 1) return reportUsage("weave takes one KNOT (see 'knotbench weave --help')");
  auto knot = core::resolveKnot(pos[0], cut);
  if (!knot) return reportError(knot.error(), pos[0]);

  const WeaveReport report = makeWeaveReport(knot->code);
  if (json) {
    core::Json j = core::Json::object();
    j.set("name", knot->name);
    j.set("code", report.code.toString());
    j.set("crossings", report.code.crossingCount());
    if (knot->code.closed) j.set("cut", cut);
    j.set("weaving", weavingJson(report));
    std::cout << j.dump() << '\n';
    return kExitOk;
  }
  if (!knot->name.empty()) std::cout << "name:        " << knot->name << '\n';
  if (knot->code.closed) std::cout << "cut:         " << cut << " of " << knot->code.closed->size() << '\n';
  printWeaveReport(std::cout, report);
  return kExitOk;
}

}  // namespace knot::app
