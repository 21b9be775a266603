#include <iostream>

#include "app/cli/cli.hpp"
#include "app/cli/cli_args.hpp"
#include "app/exec/session.hpp"
#include "app/exec/weave_report.hpp"

namespace knot::app {

// `knotbench weave KNOT [--cut N] [--table FILE] [--layout M] [--plain] [--json]`:
// Algorithm 4 from both ends and Algorithm 5 on the chosen layout (paper §5).
int cmdWeave(ArgList& args) {
  const bool json = args.flag("--json");
  const bool plain = args.flag("--plain");
  KnotArgs knot;
  LayoutArgs layout;
  std::optional<std::string> err = readKnotOptions(args, knot);
  if (!err) err = readLayoutOption(args, layout);
  if (!err) err = readKnotPositional(args, knot, "weave");
  if (err) return reportUsage("weave: " + *err);
  auto resolved = resolveKnotArgs(knot, false);
  if (!resolved) return reportKnotError(resolved.error(), knot);
  const WeaveReport report = makeWeaveReport(resolved->code);
  // ALIGN of the first weaving sequence of the better end, on the layout; a code the
  // layout declines, or one without weaving sequence, is reported as not aligned.
  Session s;
  s.setLayout(layout);
  if (auto ok = s.setKnot(knot); !ok) return reportKnotError(ok.error(), knot);
  core::Result<core::AlignedDiagram> aligned = core::Error::input("no layout");
  if (auto built = s.build(); !built) aligned = built.error();
  else aligned = core::alignBuilt(**built, core::AlignSpec{0, !plain});
  if (!aligned && !aligned.error().userSide()) return reportError(aligned.error());
  if (json) {
    core::Json j = core::Json::object();
    j.set("name", resolved->name);
    j.set("code", report.code.toString());
    j.set("crossings", report.code.crossingCount());
    if (resolved->code.closed) j.set("cut", knot.spec.cut);
    core::Json w = weavingJson(report);
    w.set("aligned", alignedJson(aligned));
    j.set("weaving", w);
    std::cout << j.dump() << '\n';
    return kExitOk;
  }
  if (!resolved->name.empty()) std::cout << "name:        " << resolved->name << '\n';
  if (resolved->code.closed) std::cout << "cut:         " << knot.spec.cut << " of " << resolved->code.closed->size() << '\n';
  printWeaveReport(std::cout, report);
  std::cout << "aligned:     " << alignedSummary(aligned) << '\n';
  return kExitOk;
}

}  // namespace knot::app
