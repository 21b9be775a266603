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
#include "core/pipeline/pipeline.hpp"

namespace knot::app {

// Everything `analyze` reports for one open code.
struct AnalyzeReport {
  core::GaussCode code;      // normalised
  core::Diagram diagram;     // certified layout
  core::Lift lift;           // certified Theorem 11 lift of the layout
  core::GraspBounds bounds;  // Theorems 10–15, Corollary 1 for k crossings
  core::GraspUse used;       // what the layout uses
};

// The report of a build: its code, diagram and Theorem 11 lift, and the figures.
AnalyzeReport analyzeReport(const core::BuildResult& built);

// The `input`, `layout`, `lift`, `bounds` and `used` objects of docs/json.md.
core::Json analyzeJson(const AnalyzeReport& report);

}  // namespace knot::app
