// `knotbench identify`: names a knot from its code (core/codes/identify.hpp): the closure
// simplified by Reidemeister moves, its factors' invariants and diagrams looked up in the
// built-in table and in --table.
#include <iostream>
#include <optional>

#include "app/cli/cli.hpp"
#include "app/cli/cli_args.hpp"
#include "app/exec/identify_report.hpp"

namespace knot::app {

int cmdIdentify(ArgList& args) {
  const bool json = args.flag("--json");
  KnotArgs knotArgs;
  int exitCode = kExitOk;
  const std::optional<NamedKnot> named = readNamedKnot(args, "identify", knotArgs, exitCode);
  if (!named) return exitCode;
  if (named->error) return reportKnotError(*named->error, knotArgs);
  const core::Identification& id = *named->identification;
  if (json) {
    core::Json j = identificationJson(id);
    j.set("code", named->knot.code.open.toString());
    j.set("crossings", named->knot.code.open.crossingCount());
    addInvariantsJson(j, id.invariants, id.signsKnown);
    std::cout << j.dump() << '\n';
    return kExitOk;
  }
  auto print = [](const std::string& label, const std::string& value) {
    std::cout << label << ':' << std::string(label.size() < 13 ? 13 - label.size() : 1, ' ') << value << '\n';
  };
  for (const auto& [label, value] : identificationLines(id, false)) print(label, value);
  for (const auto& [label, value] : invariantLines(id.invariants, id.signsKnown)) print(label, value);
  return kExitOk;
}

}  // namespace knot::app
