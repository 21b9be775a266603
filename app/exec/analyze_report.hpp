#pragma once
// The analysis behind `knotbench analyze` (paper §3): a certified layout, its Theorem 11
// lift and the grasp/fold figures, as one report and as the JSON of docs/json.md.

#include <string>
#include <vector>

#include "core/diagram/bounds.hpp"
#include "core/diagram/diagram.hpp"
#include "core/codes/gauss_code.hpp"
#include "core/base/json.hpp"
#include "core/base/result.hpp"

namespace knot::app {

// Everything `analyze` reports for one open code.
struct AnalyzeReport {
  core::GaussCode code;      // normalised
  core::Diagram diagram;     // certified layout
  core::Lift lift;           // certified Theorem 11 lift of the layout
  core::GraspBounds bounds;  // Theorems 10–15, Corollary 1 for k crossings
  core::GraspUse used;       // what the layout uses
};

// Lays out `code` with `method` ("balanced" or "paper"). Input error "no planar
// diagram: …" if the code has no diagram with both ends outside; an internal error if
// a layout or its certificate fails.
core::Result<core::Diagram> layoutByMethod(const core::GaussCode& code, const std::string& method);

// Realizability check, layout, re-certification, lift and figures.
core::Result<AnalyzeReport> analyzeCode(const core::GaussCode& code, const std::string& method);

// The `input`, `layout`, `lift`, `bounds` and `used` objects of docs/json.md.
core::Json analyzeJson(const AnalyzeReport& report);

}  // namespace knot::app
