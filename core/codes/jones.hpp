#pragma once
// The Jones polynomial of a knot, computed exactly through the Kauffman bracket, and
// the Laurent polynomials it lives in. Method and limits: docs/notation.md.

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/codes/gauss_code.hpp"
#include "core/codes/pd_code.hpp"
#include "core/base/result.hpp"

namespace knot::core {

// A Laurent polynomial in one variable with exact 64-bit integer coefficients; no zero
// coefficient is ever stored.
class LaurentPolynomial {
 public:
  LaurentPolynomial() = default;
  // c · t^e.
  static LaurentPolynomial monomial(long long c, int e);
  // The constant c.
  static LaurentPolynomial constant(long long c) { return monomial(c, 0); }

  // Exponent → non-zero coefficient, in increasing exponent.
  const std::map<int, long long>& terms() const { return terms_; }
  // The coefficient of t^e (0 if absent).
  long long coefficient(int e) const;
  bool isZero() const { return terms_.empty(); }
  // Smallest and largest exponent; 0 for the zero polynomial.
  int minDegree() const { return terms_.empty() ? 0 : terms_.begin()->first; }
  int maxDegree() const { return terms_.empty() ? 0 : terms_.rbegin()->first; }

  LaurentPolynomial operator-() const;
  LaurentPolynomial& operator+=(const LaurentPolynomial& o);
  LaurentPolynomial& operator-=(const LaurentPolynomial& o);
  LaurentPolynomial& operator*=(const LaurentPolynomial& o) { return *this = *this * o; }
  friend LaurentPolynomial operator+(LaurentPolynomial a, const LaurentPolynomial& b) { return a += b; }
  friend LaurentPolynomial operator-(LaurentPolynomial a, const LaurentPolynomial& b) { return a -= b; }
  friend LaurentPolynomial operator*(const LaurentPolynomial& a, const LaurentPolynomial& b);
  bool operator==(const LaurentPolynomial& o) const { return terms_ == o.terms_; }
  bool operator!=(const LaurentPolynomial& o) const { return terms_ != o.terms_; }

  // The polynomial with t replaced by 1/t (the Jones polynomial of the mirror image).
  LaurentPolynomial mirrored() const;
  // The polynomial with t replaced by t^k (k ≠ 0).
  LaurentPolynomial substitutePower(int k) const;

  // KnotInfo's text form: increasing exponents, e.g. "t^(-2)-t^(-1)+ 1-t+ t^2" or
  // "t-t^2+ 2*t^3"; "0" for the zero polynomial.
  std::string toString(char var = 't') const;

 private:
  void add(int e, long long c);
  std::map<int, long long> terms_;
};

// KnotInfo's text form of the terms (exponent, signed decimal coefficient), in increasing
// exponent with no zero coefficient: LaurentPolynomial::toString for any coefficient size.
std::string formatLaurentTerms(const std::vector<std::pair<int, std::string>>& terms, char var = 't');

// Parses KnotInfo's text form (see toString); spaces are optional, "t^-2" and "t^{-2}"
// are accepted besides "t^(-2)". Errors carry the byte offset of the bad term.
Result<LaurentPolynomial> parseLaurentPolynomial(std::string_view text, char var = 't');

// Called before each crossing the bracket adds: (crossings added, all crossings).
using BracketProgress = std::function<void(int done, int total)>;

// The Kauffman bracket ⟨D⟩ as a Laurent polynomial in A, normalised so that a diagram
// with one loop and no crossing is 1. Exact; Error::runtime if a coefficient would
// overflow 64 bits.
Result<LaurentPolynomial> kauffmanBracket(const PlanarDiagram& pd, const BracketProgress& progress = {});

// The Jones polynomial V(t) = (−A³)^(−w) ⟨D⟩ with A = t^(−1/4), w the writhe.
Result<LaurentPolynomial> jonesPolynomial(const PlanarDiagram& pd, const BracketProgress& progress = {});

// What the bracket of a diagram will cost, found from its contraction order alone (the
// order kauffmanBracket adds the crossings in) in time linear in the crossings squared.
struct JonesCost {
  int width = 0;    // the most boundary edges after any step: the contraction's width
  double work = 0;  // an upper estimate of the coefficient operations
};
JonesCost estimateJonesCost(const PlanarDiagram& pd);

// The Jones polynomial of the closure of an open Gauss code, with the crossing signs of
// its planar embedding (embedDiagram). A classical code fixes them only up to a mirror
// image of each knot unit, so compare results with jonesUpToMirror. Error::input if the
// code has no planar diagram.
Result<LaurentPolynomial> jonesPolynomial(const GaussCode& code);

// True if the two Jones polynomials are equal or mirror images (V(t) against V(1/t)).
bool jonesUpToMirror(const LaurentPolynomial& a, const LaurentPolynomial& b);

}  // namespace knot::core
