#pragma once
// The signature of a knot, exact, by Gordon and Litherland's formula from the
// checkerboard colouring of a diagram: σ = sign(G) − μ, with G the Goeritz matrix of the
// unshaded faces and μ the correction of the crossings of type II. Conventions:
// docs/notation.md ("Invariants").

#include "core/base/result.hpp"
#include "core/codes/exact_matrix.hpp"
#include "core/codes/signed_code.hpp"

namespace knot::core {

// The Goeritz matrix of one checkerboard colouring and Gordon–Litherland's correction.
struct GoeritzForm {
  IntMatrix matrix;    // indexed by the faces of colour `white` but the first one
  int correction = 0;  // μ: the sum of η over the crossings of type II
};

// The Goeritz form of the faces of colour `white` (0 or 1, DiagramFaces::colour). At each
// crossing η = +1 if the white corners are those between slots a–b and c–d (the
// under-strand turned counter-clockwise), −1 otherwise; the crossing is of type II when
// each white corner lies between an incoming and an outgoing strand.
GoeritzForm goeritzForm(const SignedCode& code, const DiagramFaces& faces, int white);

// The signature of a symmetric integer matrix (positive minus negative eigenvalues),
// exact: Descartes' rule of signs on its characteristic polynomial, which has only real
// roots.
Result<int> matrixSignature(const IntMatrix& symmetric);

// The signature of the knot: Gordon–Litherland on both colourings, which must agree
// (Error::internal if not: a bug). A positive knot (every crossing positive) has a
// negative signature: the right-handed trefoil has σ = −2. The mirror image has −σ.
// Error::input if the signs give no planar diagram.
Result<int> knotSignature(const SignedCode& code);

// The word operations knotSignature takes on `code`, for budgets.
double signatureCost(const SignedCode& code);

}  // namespace knot::core
