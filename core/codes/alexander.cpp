#include "core/codes/alexander.hpp"

#include <cmath>
#include <cstdlib>

#include "core/codes/jones.hpp"

namespace knot::core {

namespace {

// One entry of the Alexander matrix A0 + t·A1: its row (a crossing), its column (an arc)
// and what it adds to A0 and to A1 there.
struct AlexanderEntry {
  int row, column;
  long long a0, a1;
};

// The entries of the Alexander matrix, three a row (their columns may coincide: they
// add). Arcs run from one under-pass to the next. At a crossing with over-arc k, incoming
// under-arc i and outgoing under-arc j, the Wirtinger relation x_j = x_k x_i x_k⁻¹
// (positive) or x_j = x_k⁻¹ x_i x_k (negative) gives the Fox derivatives, abelianised:
//   positive: (1 − t) at k, t at i, −1 at j;   negative (times t): (t − 1) at k, 1 at i, −t at j.
std::vector<AlexanderEntry> alexanderEntries(const SignedCode& code) {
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
  std::vector<AlexanderEntry> out;
  out.reserve(3 * static_cast<std::size_t>(n));
  for (int c = 0; c < n; ++c) {
    const int k = overArc[c], i = inArc[c], j = outArc[c];
    if (code.signs[c] > 0)
      out.insert(out.end(), {{c, k, 1, -1}, {c, i, 0, 1}, {c, j, -1, 0}});
    else
      out.insert(out.end(), {{c, k, -1, 1}, {c, i, 1, 0}, {c, j, 0, -1}});
  }
  return out;
}

// The Alexander matrix with the last row and column deleted.
void alexanderMatrix(const SignedCode& code, IntMatrix& a0, IntMatrix& a1) {
  const int n = code.crossingCount();
  a0.assign(n - 1, std::vector<long long>(n - 1, 0));
  a1 = a0;
  for (const AlexanderEntry& e : alexanderEntries(code))
    if (e.row < n - 1 && e.column < n - 1) a0[e.row][e.column] += e.a0, a1[e.row][e.column] += e.a1;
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
  // pencilDeterminantBound from each row's three entries, in logarithms: no matrix is
  // built, so the estimate of a large code is cheap.
  const std::vector<AlexanderEntry> entries = alexanderEntries(code);
  double log2Squared = 0;
  for (std::size_t r = 0; r + 1 < static_cast<std::size_t>(n); ++r) {
    const AlexanderEntry* row = &entries[3 * r];
    long long squared = 0;
    for (int a = 0; a < 3; ++a) {
      if (row[a].column == n - 1) continue;
      bool seen = false;  // a column already summed
      long long a0 = 0, a1 = 0;
      for (int b = 0; b < 3; ++b) {
        if (row[b].column != row[a].column) continue;
        if (b < a) seen = true;
        a0 += row[b].a0, a1 += row[b].a1;
      }
      if (!seen) squared += (std::llabs(a0) + std::llabs(a1)) * (std::llabs(a0) + std::llabs(a1));
    }
    if (squared == 0) return exactMatrixCost(n - 1, 1);  // a zero row: the bound is 0
    log2Squared += std::log2(static_cast<double>(squared));
  }
  return exactMatrixCost(n - 1, primesNeededForBits(log2Squared / 2));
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
