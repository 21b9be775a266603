#pragma once
// The compact layout, few segments and readable, and the minimal one, fewer still. It starts from the balanced layout's
// drawing (the planar embedding, strands straight through their crossings), takes the
// crossings off the polyline's vertices, merges bends wherever the merged segment keeps
// the diagram (decided by the exact certificate), and moves vertices for crossing angle
// and clearance, every accepted move certified. See docs/diagrams.md.

#include <cstddef>

#include "core/base/result.hpp"
#include "core/codes/gauss_code.hpp"
#include "core/diagram/diagram.hpp"

namespace knot::core {

// Knobs of the compact layout. The defaults are every command's.
struct CompactOptions {
  // Readability floors: bends are merged only while the smallest crossing angle and the
  // clearance (smallest vertex–segment distance over the diameter) stay at or above
  // min(floor, what they were), and the optimisation aims above them.
  double minAngleDeg = 25;
  double minClearance = 0.02;
  // Sweeps of the position optimisation between merging rounds (0: none).
  int optimiseSweeps = 12;
  // Drawings with more vertices than this are merged in batches and not optimised, which
  // keeps large codes near-linear.
  std::size_t optimiseLimit = 200;
  // layoutMinimal: annealing steps per removal tried.
  int annealIterations = 20000;
};

// Lays out a realizable open Gauss code within 2k − 1 segments (Lemma 9's bound) where it
// can: crossings lie inside segments, the string's ends are free, and the diagram has a
// polygonal lift on its own vertices (Theorem 11). The result is certified exactly
// (certifyDiagram) with method "compact". Error::input for a code with no planar diagram;
// Error::refused if no drawing within 2k − 1 segments was found (none on the shared table).
Result<Diagram> layoutCompact(const GaussCode& code, const CompactOptions& options = {});

// The largest crossing count layoutMinimal searches.
constexpr int kMinimalMaxCrossings = 10;

// A search for fewer segments than 2k − 1, towards Lemma 4's ⌈(3 + √(8k + 1))/2⌉: from the
// compact drawing, vertices are removed (bends and crossings alike) wherever the result is
// certified and liftable, also after moving a nearby vertex by one of a fixed set of
// steps, or onto a crossing of its segments (then it is a crossing at a vertex, as the
// paper's construction has them), or after a search of all positions (simulated
// annealing towards the code's crossing word); then positions are optimised for
// readability with the count fixed. Every candidate goes through the exact
// certificate. Where the search ends with a crossing nearly on a third strand (within 0.5 %
// of the diameter), it returns the last drawing of fewest segments it had without one. Method "minimal". Error::refused for more than kMinimalMaxCrossings
// crossings; otherwise as layoutCompact.
Result<Diagram> layoutMinimal(const GaussCode& code, const CompactOptions& options = {});

}  // namespace knot::core
