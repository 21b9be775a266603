#include "core/codes/exact_matrix.hpp"

#include <gtest/gtest.h>

#include "core/codes/signature.hpp"
#include "support/random_knots.hpp"

using namespace knot::core;

namespace {

using Poly = std::vector<BigInt>;

Poly add(Poly a, const Poly& b) {
  if (a.size() < b.size()) a.resize(b.size(), 0);
  for (std::size_t i = 0; i < b.size(); ++i) a[i] += b[i];
  return a;
}

Poly mul(const Poly& a, const Poly& b) {
  Poly c(a.size() + b.size() - 1, 0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
  return c;
}

// det of a matrix of polynomials by cofactor expansion along the first row.
Poly bruteDeterminant(const std::vector<std::vector<Poly>>& m) {
  const std::size_t n = m.size();
  if (n == 0) return {1};
  Poly sum = {0};
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<std::vector<Poly>> minor;
    for (std::size_t i = 1; i < n; ++i) {
      std::vector<Poly> row;
      for (std::size_t k = 0; k < n; ++k)
        if (k != j) row.push_back(m[i][k]);
      minor.push_back(row);
    }
    Poly term = mul(m[0][j], bruteDeterminant(minor));
    if (j % 2)
      for (BigInt& c : term) c = -c;
    sum = add(sum, term);
  }
  return sum;
}

Poly trimmed(Poly p, std::size_t size) {
  p.resize(size, 0);
  return p;
}

IntMatrix randomMatrix(knot::test::SplitMix64& rng, int n, long long range) {
  IntMatrix a(n, std::vector<long long>(n));
  for (auto& row : a)
    for (long long& x : row) x = static_cast<long long>(rng.below(2 * range + 1)) - range;
  return a;
}

}  // namespace

TEST(ExactMatrix, PencilDeterminantsEqualCofactorExpansion) {
  knot::test::SplitMix64 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 1 + trial % 6;
    // Small entries, and some past 32 bits, whose determinant passes 64 bits.
    const long long range = trial % 3 == 2 ? 4000000000000LL : 3;
    const IntMatrix a0 = randomMatrix(rng, n, range), a1 = randomMatrix(rng, n, range);
    std::vector<std::vector<Poly>> m(n, std::vector<Poly>(n));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m[i][j] = {BigInt(a0[i][j]), BigInt(a1[i][j])};
    const Poly expected = trimmed(bruteDeterminant(m), n + 1);
    EXPECT_EQ(pencilDeterminant(a0, a1, pencilDeterminantBound(a0, a1)), expected) << "trial " << trial;
  }
}

TEST(ExactMatrix, CharacteristicPolynomialsEqualCofactorExpansion) {
  knot::test::SplitMix64 rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 1 + trial % 7;
    const IntMatrix a = randomMatrix(rng, n, trial % 2 ? 9 : 2000000000LL);
    std::vector<std::vector<Poly>> m(n, std::vector<Poly>(n));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m[i][j] = {BigInt(-a[i][j]), BigInt(i == j ? 1 : 0)};  // x·I − A
    const Poly expected = trimmed(bruteDeterminant(m), n + 1);
    EXPECT_EQ(characteristicPolynomial(a, characteristicPolynomialBound(a)), expected) << "trial " << trial;
  }
}

TEST(ExactMatrix, SignaturesOfSymmetricMatrices) {
  EXPECT_EQ(matrixSignature({}).value(), 0);
  EXPECT_EQ(matrixSignature({{3, 0, 0}, {0, -2, 0}, {0, 0, 5}}).value(), 1);
  EXPECT_EQ(matrixSignature({{0, 1}, {1, 0}}).value(), 0);
  EXPECT_EQ(matrixSignature({{2, -1}, {-1, 2}}).value(), 2);
  EXPECT_EQ(matrixSignature({{0, 0}, {0, 0}}).value(), 0);
  EXPECT_EQ(matrixSignature({{-1, 2, 0}, {2, -4, 0}, {0, 0, -7}}).value(), -2);  // eigenvalues 0, −5, −7
  // Congruence does not change the signature: P·D·Pᵀ for a unimodular P.
  knot::test::SplitMix64 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 2 + trial % 5;
    IntMatrix d(n, std::vector<long long>(n, 0)), p = randomMatrix(rng, n, 2);
    int expected = 0;
    for (int i = 0; i < n; ++i) {
      d[i][i] = static_cast<long long>(rng.below(7)) - 3;
      expected += (d[i][i] > 0) - (d[i][i] < 0);
      for (int j = 0; j < i; ++j) p[i][j] = 0;  // upper triangular, ones on the diagonal
      p[i][i] = 1;
    }
    IntMatrix g(n, std::vector<long long>(n, 0));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) g[i][j] += p[i][k] * d[k][k] * p[j][k];
    EXPECT_EQ(matrixSignature(g).value(), expected) << "trial " << trial;
  }
}

TEST(ExactMatrix, TheBoundsCoverTheResults) {
  knot::test::SplitMix64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const IntMatrix a0 = randomMatrix(rng, 5, 5), a1 = randomMatrix(rng, 5, 5);
    const BigInt bound = pencilDeterminantBound(a0, a1);
    for (const BigInt& c : pencilDeterminant(a0, a1, bound)) EXPECT_LE(boost::multiprecision::abs(c), bound);
  }
  EXPECT_GE(primesNeeded(BigInt(1)), 1);
  EXPECT_GT(primesNeeded(boost::multiprecision::pow(BigInt(2), 600)), 19);
}
