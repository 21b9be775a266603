#pragma once
// Closed Gauss codes with crossing signs: a knot diagram on the sphere, as the invariants
// and the Reidemeister simplification read it. The faces (cells) of the diagram, its
// checkerboard colouring, mirror images, connected sums and canonical forms for
// comparing diagrams. Conventions: docs/notation.md ("Invariants").

#include <array>
#include <string>
#include <vector>

#include "core/base/result.hpp"
#include "core/codes/gauss_code.hpp"
#include "core/codes/pd_code.hpp"

namespace knot::core {

// A closed code with the sign of every crossing. Pass i is followed by pass i+1 and the
// last by the first; edge i runs from pass i to pass i+1 (mod 2n). Labels are 1..n by
// first appearance; signs[label-1] is +1 (positive, right-handed) or -1. No passes: the
// unknot drawn without crossings.
struct SignedCode {
  std::vector<Pass> passes;
  std::vector<int> signs;

  int crossingCount() const { return static_cast<int>(signs.size()); }
  bool empty() const { return passes.empty(); }
  // The passes as an open code cut before pass 0 (the empty code for no crossings).
  std::string toString(Notation n = Notation::Signed) const;
  bool operator==(const SignedCode& o) const { return passes == o.passes && signs == o.signs; }
};

// Passes of any positive labels (each twice, once over and once under) with the sign of
// each label (signByLabel[label], other entries unused), relabelled 1..n by first appearance.
SignedCode normalizedSignedCode(const std::vector<Pass>& passes, const std::vector<int>& signByLabel);

// The signed code of a PD diagram (gaussCodeFromPD).
Result<SignedCode> signedCodeOfPD(const PlanarDiagram& pd);

// The closure of an open code with the crossing signs of its planar embedding
// (embedDiagram): a Gauss code fixes them only up to a mirror image of each knot unit.
// Error::input("no planar diagram: …") if there is none.
Result<SignedCode> signedCodeOfOpen(const GaussCode& open);

// The PD diagram of a signed code (planarDiagramFromPasses); requires a crossing.
PlanarDiagram planarDiagramOf(const SignedCode& code);

// The mirror image: every sign negated (the diagram reflected in a line of the plane).
SignedCode mirrored(const SignedCode& code);

// The connected sum: the passes of `b` after those of `a` (both cut before pass 0 and
// joined end to end, as long knots are).
SignedCode connectedSum(const SignedCode& a, const SignedCode& b);

// The passes [begin, end) of a closed code, read cyclically (end may exceed 2n), as a
// code of their own; the stretch must hold both passes of each of its labels.
SignedCode subCode(const SignedCode& code, std::size_t begin, std::size_t end);

// The four slots of a crossing in counter-clockwise order, as in a PD code: slot 0 the
// incoming under-strand (a), 1 b, 2 the outgoing under-strand (c), 3 d.
// A dart is one end of an edge: 2e is the start of edge e (where it leaves pass e), 2e+1
// its end (where it enters pass e+1).
struct DiagramFaces {
  std::vector<std::array<int, 4>> slotDart;  // per crossing (label-1), the dart at each slot
  // Corner (c, s) is the angle between slots s and s+1 of crossing c, index 4c+s.
  std::vector<int> faceOfCorner;
  std::vector<std::vector<int>> faces;  // each face's corners, in walking order
  // Checkerboard colour of each face (0 or 1), faces sharing an edge differing; the face
  // of corner 0 of crossing 1 has colour 0.
  std::vector<int> colour;

  // The face of the corner between slots s and s+1 of crossing c.
  int face(int c, int s) const { return faceOfCorner[4 * c + (s & 3)]; }
};

// The faces of a signed code on the sphere, by walking corners: from corner (c, s) along
// the edge at slot s+1 (the face on the right) to the corner it arrives in. A signed code
// is a planar diagram exactly when it has n + 2 faces; Error::input otherwise (signs that
// no planar drawing has).
Result<DiagramFaces> diagramFaces(const SignedCode& code);

// A canonical key of the diagram up to rotation of the closed code, reversal of the
// string, relabelling and turning the drawing over (over and under swapped at every
// crossing, the signs kept: the knot rotated by a half turn about a line of the plane).
// With `signs` the key includes the crossing signs, and the mirror image has the key of
// mirrored(code); without, it is the key of the classical code, the same for a diagram
// and its mirror image.
std::string canonicalKey(const SignedCode& code, bool signs);

// The finest split of a closed code into diagram factors: stretches of the closed code
// (read cyclically) that hold both passes of each of their labels, the connected sum of
// which is the knot (a diagram of a connected sum). A factor is what no such stretch
// separates: a stretch less the factors nested in it. The factors come in the order of
// their first passes in `code`, each read from there; a code with no split is one factor
// (itself); no crossings, none. O(m log m) for m passes.
std::vector<SignedCode> diagramFactors(const SignedCode& code);

}  // namespace knot::core
