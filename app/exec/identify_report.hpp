#pragma once
// Naming a knot argument, and the report `info` and `identify` print of it: its
// identification (core/codes/identify.hpp) and invariants as lines of text and as JSON
// (docs/json.md).

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/exec/args.hpp"
#include "core/base/json.hpp"
#include "core/base/result.hpp"
#include "core/codes/identify.hpp"

namespace knot::app {

// A knot argument resolved and named.
struct NamedKnot {
  core::ResolvedKnot knot;
  std::optional<core::Identification> identification;
  std::optional<core::Error> error;  // why it could not be named (e.g. no planar diagram)
};

// Resolves the knot of `args` (its table loaded) and names it, comparing it with the
// built-in table and then the knot's table. Errors: the knot's; a knot that resolves but
// cannot be named carries the reason in NamedKnot::error.
core::Result<NamedKnot> nameKnotArgs(const KnotArgs& args, const core::InvariantOptions& invariants);

// Progress of a long Jones polynomial on stderr: a bar when stderr is a terminal.
core::BracketProgress terminalJonesProgress();

// The invariants as keys of `j`: jones, jones_exact, alexander, determinant, signature,
// signature_exact, and for each that is null, <name>_error saying why.
void addInvariantsJson(core::Json& j, const core::KnotInvariants& inv, bool signsKnown);

// The invariants as lines "jones:", "alexander:", "determinant:", "signature:".
std::vector<std::pair<std::string, std::string>> invariantLines(const core::KnotInvariants& inv,
                                                                bool signsKnown);

// The identification as JSON: name, unknot, signs_known, simplified, factors, units.
core::Json identificationJson(const core::Identification& id);

// The identification as labelled lines of text ("knot", "chirality", "match",
// "simplified", "factor 1", "units", ...), `brief` for info's two lines.
std::vector<std::pair<std::string, std::string>> identificationLines(const core::Identification& id,
                                                                     bool brief);

}  // namespace knot::app
