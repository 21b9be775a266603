#pragma once
// Realizability and the planar embedding of an open Gauss code (paper §2, Lemma 6).

#include <array>
#include <vector>

#include "core/codes/gauss_code.hpp"
#include "core/base/result.hpp"

namespace knot::core {

// The combinatorial map of a diagram of an open string whose two ends lie in the outer
// face. The string's pieces are "arcs": arc 0 runs from the start of the string to pass
// 0, arc i (1 ≤ i < 2k) from pass i-1 to pass i, arc 2k from the last pass to the end.
// A half-edge is (arc, side): 2*arc is the arc's end nearer the start of the string,
// 2*arc+1 its end nearer the end of the string. So pass i is where half-edges 2i+1 (the
// string arriving) and 2i+2 (the string leaving) meet; half-edges 0 and 4k+1 are the two
// free ends of the string. The half-edge at the other end of the same arc is h ^ 1.
// Orientation ("counter-clockwise") is fixed only up to one mirror image of the plane.
struct DiagramEmbedding {
  GaussCode code;  // normalised
  // rotation[c]: the four half-edges at crossing label c+1, counter-clockwise; the two
  // strands alternate (rotation[c][0] and [2] belong to one pass, [1] and [3] to the other).
  std::vector<std::array<int, 4>> rotation;
  // sign[c]: +1 if crossing c+1 is positive (right-handed: the under strand, leaving the
  // crossing, lies counter-clockwise of the leaving over strand) with the string oriented
  // from start to end, -1 if negative. A Gauss code fixes the signs only up to one global
  // mirror per knot unit (a unit can be turned over independently, e.g. granny and square
  // knot share a code); this embedding makes one consistent choice.
  std::vector<int> sign;
  // Cells (faces) of the diagram. Each is the cyclic list of half-edges h on its boundary,
  // in order, each standing for arc h/2 walked away from end h with the cell on its left:
  // interior cells run counter-clockwise, the exterior cell clockwise (it is on the left
  // when walking around the diagram's outside). Every half-edge is in exactly one cell.
  // There are k + 1 cells: k interior ones (Lemma 2) and the exterior one.
  std::vector<std::vector<int>> faces;
  // faceOf[h]: index in `faces` of the cell that half-edge h bounds (size 4k + 2).
  std::vector<int> faceOf;
  // Index of the exterior cell: the one containing both free ends (half-edges 0, 4k+1).
  int outerFace = -1;

  // Number of crossings k.
  int crossingCount() const { return static_cast<int>(rotation.size()); }
  // The half-edge after h on its cell's boundary walk.
  int nextInFace(int h) const;
  // Crossing index (label - 1) at the end of half-edge h, or -1 for a free end.
  int crossingAt(int h) const;
};

// Decides realizability with a planarity test (Boyer–Myrvold) on the crossing graph,
// each crossing replaced by a rigid gadget so that strands cross rather than touch, and
// returns the embedding. A code is realizable exactly when its closure (the ends joined
// outside) is a planar closed curve. Error::input("no planar diagram: …") if there is none.
Result<DiagramEmbedding> embedDiagram(const GaussCode& code);

}  // namespace knot::core
