#include "core/codes/signature.hpp"

#include <gtest/gtest.h>

#include "core/codes/alexander.hpp"
#include "core/codes/jones.hpp"
#include "support/random_moves.hpp"
#include "test_support.hpp"

using namespace knot::core;

namespace {

int sigma(const SignedCode& c) {
  auto s = knotSignature(c);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
  return s.ok() ? s.value() : 999;
}

SignedCode torus2(int n) {
  auto pd = braidClosureDiagram(2, std::vector<int>(n, 1));
  EXPECT_TRUE(pd.ok());
  return signedCodeOfPD(pd.value()).value();
}

}  // namespace

TEST(Signature, PositiveKnotsHaveNegativeSignature) {
  const SignedCode right = knot::test::signedCodeOfPD("[[1,5,2,4],[3,1,4,6],[5,3,6,2]]");
  EXPECT_EQ(sigma(right), -2);
  EXPECT_EQ(sigma(mirrored(right)), 2);
  EXPECT_EQ(sigma(knot::test::signedCodeOfPD("[[4,2,5,1],[8,6,1,5],[6,3,7,4],[2,7,3,8]]")), 0);
  EXPECT_EQ(sigma(SignedCode{}), 0);
  // T(2, n): −(n − 1).
  for (int n : {3, 5, 7, 9, 15}) EXPECT_EQ(sigma(torus2(n)), -(n - 1)) << n;
  // A kink changes nothing.
  EXPECT_EQ(sigma(SignedCode{{{1, true}, {1, false}}, {1}}), 0);
  EXPECT_EQ(sigma(SignedCode{{{1, true}, {1, false}}, {-1}}), 0);
}

TEST(Signature, AddsUnderConnectedSum) {
  const SignedCode t = knot::test::signedCodeOfPD("[[1,5,2,4],[3,1,4,6],[5,3,6,2]]");
  EXPECT_EQ(sigma(connectedSum(t, t)), -4);           // the granny knot
  EXPECT_EQ(sigma(connectedSum(t, mirrored(t))), 0);  // the square knot
  EXPECT_EQ(sigma(connectedSum(torus2(5), mirrored(t))), -2);
}

// For every table knot: both checkerboard colourings agree (knotSignature checks it), the
// mirror image has −σ, σ ≡ 0 (mod 4) exactly when Δ(−1) > 0, and for the alternating ones
// Traczyk's formula from the Jones polynomial: σ = s_A − n₊ − 1, where the all-A state has
// s_A = (2 − c + 3w − 4·mindeg V)/2 circles on a reduced alternating diagram.
TEST(Signature, RelationsOverTheTable) {
  const auto table = knot::test::sharedKnotTable();
  if (table.empty()) GTEST_SKIP() << "shared knot table absent";
  int alternating = 0;
  for (const auto& row : table) {
    SCOPED_TRACE(row.at("name"));
    const SignedCode c = knot::test::signedCodeOfPD(row.at("pd_notation"));
    const int s = sigma(c);
    EXPECT_EQ(sigma(mirrored(c)), -s);
    auto a = alexanderPolynomial(c);
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(s % 4 == 0, a->valueAt(-1) > 0) << "σ = " << s << ", Δ(−1) = " << a->valueAt(-1);
    bool alt = true;
    for (std::size_t i = 0; i < c.passes.size(); ++i)
      alt = alt && c.passes[i].over != c.passes[(i + 1) % c.passes.size()].over;
    if (!alt) {
      EXPECT_EQ(row.at("alternating"), "N");
      continue;
    }
    ++alternating;
    const auto v = parseLaurentPolynomial(row.at("jones_polynomial_knotinfo")).value();
    int w = 0, positive = 0;
    for (int x : c.signs) w += x, positive += x > 0;
    const int n = c.crossingCount();
    const int sA = (2 - n + 3 * w - 4 * v.minDegree()) / 2;
    EXPECT_EQ(s, sA - positive - 1);
  }
  EXPECT_EQ(alternating, 196);  // the alternating prime knots to 10 crossings
}
