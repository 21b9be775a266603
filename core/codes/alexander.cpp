#include "core/codes/alexander.hpp"

#include "core/codes/jones.hpp"

namespace knot::core {

namespace {

// The Alexander matrix A0 + t·A1 with the last row and column deleted. Arcs run from one
// under-pass to the next. At a crossing with over-arc k, incoming under-arc i and
// outgoing under-arc j, the Wirtinger relation x_j = x_k x_i x_k⁻¹ (positive) or
// x_j = x_k⁻¹ x_i x_k (negative) gives the Fox derivatives, abelianised:
//   positive: (1 − t) at k, t at i, −1 at j;   negative (times t): (t − 1) at k, 1 at i, −t at j.
void alexanderMatrix(const SignedCode& code, IntMatrix& a0, IntMatrix& a1) {
  const int n = code.crossingCount();
  const int m = 2 * n;
  int firstUnder = 0;
  while (code.passes[firstUnder].over) ++firstUnder;
  std::vector<int> overArc(n), inArc(n), outArc(n);
  int arc = 0;
  for (int step = 1; step <= m; ++step) {
    const Pass& p = code.passes[(firstUnder + step) % m];
    if (p.over) {
      overArc[p.label - 1] = arc;
    } else {
      inArc[p.label - 1] = arc;
      arc = (arc + 1) % n;
      outArc[p.label - 1] = arc;
    }
  }
  a0.assign(n, std::vector<long long>(n, 0));
  a1 = a0;
  for (int c = 0; c < n; ++c) {
    const int k = overArc[c], i = inArc[c], j = outArc[c];
    if (code.signs[c] > 0) {
      a0[c][k] += 1, a1[c][k] -= 1;
      a1[c][i] += 1;
      a0[c][j] -= 1;
    } else {
      a0[c][k] -= 1, a1[c][k] += 1;
      a0[c][i] += 1;
      a1[c][j] -= 1;
    }
  }
  a0.pop_back();
  a1.pop_back();
  for (auto& row : a0) row.pop_back();
  for (auto& row : a1) row.pop_back();
}

}  // namespace

std::string BigLaurent::toString(char var) const {
  std::vector<std::pair<int, std::string>> terms;
  for (std::size_t i = 0; i < coefficients.size(); ++i)
    if (coefficients[i] != 0) terms.emplace_back(minDegree + static_cast<int>(i), coefficients[i].str());
  return formatLaurentTerms(terms, var);
}

BigInt BigLaurent::valueAt(int x) const {
  BigInt sum = 0;
  for (std::size_t i = 0; i < coefficients.size(); ++i) {
    const bool odd = (minDegree + static_cast<int>(i)) % 2 != 0;
    sum += (x < 0 && odd) ? BigInt(-coefficients[i]) : coefficients[i];
  }
  return sum;
}

double alexanderCost(const SignedCode& code) {
  const int n = code.crossingCount();
  if (n <= 1) return 1;
  IntMatrix a0, a1;
  alexanderMatrix(code, a0, a1);
  return exactMatrixCost(n - 1, primesNeeded(pencilDeterminantBound(a0, a1)));
}

Result<BigLaurent> alexanderPolynomial(const SignedCode& code) {
  const int n = code.crossingCount();
  if (n <= 1) return BigLaurent{0, {BigInt(1)}};
  IntMatrix a0, a1;
  alexanderMatrix(code, a0, a1);
  std::vector<BigInt> det = pencilDeterminant(a0, a1, pencilDeterminantBound(a0, a1));
  std::size_t lo = 0, hi = det.size();
  while (lo < hi && det[lo] == 0) ++lo;
  while (hi > lo && det[hi - 1] == 0) --hi;
  if (lo == hi)
    return Error::internal("alexanderPolynomial(): the Alexander matrix is singular; not a knot diagram");
  BigLaurent d;
  d.coefficients.assign(det.begin() + lo, det.begin() + hi);
  const int span = static_cast<int>(hi - lo) - 1;
  if (span % 2 != 0)
    return Error::internal("alexanderPolynomial(): the determinant has odd span " + std::to_string(span));
  d.minDegree = -span / 2;
  BigInt atOne = d.valueAt(1);
  if (atOne == -1) {
    for (BigInt& c : d.coefficients) c = -c;
    atOne = 1;
  }
  if (atOne != 1) return Error::internal("alexanderPolynomial(): Δ(1) = " + atOne.str() + ", not ±1");
  for (int i = 0; i <= span; ++i)
    if (d.coefficients[i] != d.coefficients[span - i])
      return Error::internal("alexanderPolynomial(): the determinant is not symmetric: " + d.toString());
  return d;
}

}  // namespace knot::core
