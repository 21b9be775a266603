#pragma once
// Realizability and the planar embedding of an open Gauss code (paper §2, Lemma 6).

#include <array>
#include <vector>

#include "core/gauss_code.hpp"
#include "core/result.hpp"

namespace knot::core {

// The combinatorial map of a diagram of an open string whose two ends lie in the outer
// face. The string's pieces are "arcs": arc 0 runs from the start of the string to pass
// 0, arc i (1 ≤ i < 2k) from pass i-1 to pass i, arc 2k from the last pass to the end.
// A half-edge is (arc, side): 2*arc is the arc's end nearer the start of the string,
// 2*arc+1 its end nearer the end of the string.
struct DiagramEmbedding {
  GaussCode code;  // normalised
  // rotation[c]: the four half-edges at crossing label c+1, counter-clockwise.
  std::vector<std::array<int, 4>> rotation;
  // sign[c]: +1 if crossing c+1 is positive (right-handed) with the string oriented
  // from start to end, -1 if negative. Fixed up to one global mirror per knot unit.
  std::vector<int> sign;
  // Cells (faces) of the diagram as counter-clockwise cycles of half-edges; outerFace
  // indexes the exterior cell, which contains both ends of the string.
  std::vector<std::vector<int>> faces;
  int outerFace = -1;
};

// Decides realizability with a planarity test (Boyer–Myrvold) on the crossing graph,
// each crossing replaced by a rigid gadget so that strands cross rather than touch, and
// returns the embedding. Error::input("no planar diagram: …") if there is none.
Result<DiagramEmbedding> embedDiagram(const GaussCode& code);

}  // namespace knot::core
