#pragma once
// The balanced layout, knotbench's default: a certified straight-line drawing for every
// realizable code, built from its planar embedding (Tutte placement, relaxation that
// keeps the embedding, bend removal). See docs/diagrams.md.

#include <vector>

#include "core/diagram/diagram.hpp"
#include "core/codes/gauss_code.hpp"
#include "core/base/result.hpp"

namespace knot::core {

// Knobs of the balanced layout. The defaults are what `analyze` uses.
struct BalancedOptions {
  // Relaxation sweeps after the Tutte placement (0: keep it). Drawings of more than 1000
  // vertices get proportionally fewer (at least 20), which keeps the layout near-linear;
  // bend removal adds a third and a quarter as many again.
  int relaxIterations = 120;
  // Delete bend vertices whose straightened segment leaves the drawing valid.
  bool removeBends = true;
  // Length of each free end of the string, in units of the typical edge length.
  double tailLength = 0.8;
};

// Lays out a realizable open Gauss code: crossings are polyline vertices (each visited
// twice by the string), with bend vertices where the drawing needs them; the two ends
// lie in the outer face (Lemma 6). The result is certified exactly (certifyDiagram)
// with method "balanced". Error::input for a code with no planar diagram;
// Error::internal if the certificate fails (a bug).
Result<Diagram> layoutBalanced(const GaussCode& code, const BalancedOptions& options = {});

// Relaxes a certified diagram whose crossings all lie at vertices, with the balanced
// layout's forces and exact move checks (so the embedding and the code are kept), for
// `iterations` sweeps (proportionally fewer, at least 20, beyond 1000 vertices), then straightens strands through their crossings. pinned[i] is 0
// for a free vertex, 1 for one that stays, 2 for one that moves along x only (its y stays
// exactly, so vertices on one horizontal line stay on it); the vertex count and order
// stay. The result is
// certified again. Error::input for an uncertified diagram, a crossing inside a segment or
// a pin list of the wrong size.
Result<Diagram> relaxDiagram(const Diagram& diagram, const std::vector<char>& pinned, int iterations = 120);

}  // namespace knot::core
