#pragma once
// The weaving analysis of a knot (paper §5) as JSON and as a readable table, shared by
// `knotbench weave` and the `weaving` object of `knotbench analyze --json` (docs/json.md).

#include <iosfwd>
#include <optional>

#include "core/pipeline/pipeline.hpp"
#include "core/codes/gauss_parser.hpp"
#include "core/base/json.hpp"
#include "core/weave/weaving.hpp"

namespace knot::app {

// Everything `weave` reports for one knot at one cut.
struct WeaveReport {
  core::GaussCode code;                     // the open code analysed (normalised)
  core::WeaveResult right, left, best;      // WEAVE from each end, and the better one
  std::optional<core::CutWeave> bestCut;    // over every cut, for closed inputs
};

// Runs WEAVE from both ends of the parsed code and, for closed inputs, over every cut.
WeaveReport makeWeaveReport(const core::ParsedCode& code);

// One WEAVE result: end, sequences, weft, warp, regrasps, steps, warp check, Lemma 16
// and the Theorem 19 counts.
core::Json weaveResultJson(const core::WeaveResult& r);

// The `weaving` object: the best end's keys at top level, `ends` with both ends, and
// `best_cut` for closed inputs. The `aligned` object is added by the caller.
core::Json weavingJson(const WeaveReport& report);

// The `aligned` object: method, the labels on the line, the certified lift's `vertices`,
// the `line` (two points), `certified`, and the segment count against Lemma 18; for a
// failed alignment `certified` is false and `error` says why.
core::Json alignedJson(const core::Result<core::AlignedDiagram>& aligned);

// One line for the readable outputs, e.g. "straightened, 12 segments (Lemma 18: 2k-1 =
// 15), certified".
std::string alignedSummary(const core::Result<core::AlignedDiagram>& aligned);

// The readable table printed by `knotbench weave`.
void printWeaveReport(std::ostream& os, const WeaveReport& report);

}  // namespace knot::app
