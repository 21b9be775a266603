#pragma once
// The Alexander polynomial of a knot diagram, exact: the determinant of the Alexander
// matrix of the diagram (Fox calculus on its Wirtinger presentation, one row per
// crossing and one column per arc) in arbitrary-precision integers. Conventions:
// docs/notation.md ("Invariants").

#include <string>
#include <vector>

#include "core/base/result.hpp"
#include "core/codes/exact_matrix.hpp"
#include "core/codes/signed_code.hpp"

namespace knot::core {

// A Laurent polynomial with arbitrary-precision integer coefficients.
struct BigLaurent {
  int minDegree = 0;                 // exponent of the first coefficient
  std::vector<BigInt> coefficients;  // of t^minDegree, t^(minDegree+1), …; none at either end is zero

  // KnotInfo's text form, as LaurentPolynomial::toString: "-t^(-1)+ 3-t".
  std::string toString(char var = 't') const;
  // The value at t = 1 (x > 0) or t = −1 (x < 0).
  BigInt valueAt(int x) const;
  bool operator==(const BigLaurent& o) const {
    return minDegree == o.minDegree && coefficients == o.coefficients;
  }
};

// The Alexander polynomial Δ(t) of the closure, Conway-normalised: Δ(1/t) = Δ(t) and
// Δ(1) = 1. A mirror image or the reversed knot has the same Δ. The determinant of the
// knot is |Δ(−1)|. Error::internal if the determinant is not of a knot's form (a bug).
Result<BigLaurent> alexanderPolynomial(const SignedCode& code);

// The word operations alexanderPolynomial takes on `code` (exactMatrixCost), for budgets.
double alexanderCost(const SignedCode& code);

}  // namespace knot::core
