#include "core/codes/alexander.hpp"

#include <gtest/gtest.h>

#include "core/codes/jones.hpp"
#include "core/codes/invariants.hpp"
#include "core/codes/signature.hpp"
#include "support/random_moves.hpp"
#include "test_support.hpp"

using namespace knot::core;

namespace {

SignedCode braidClosure(int strands, const std::vector<int>& word) {
  auto pd = braidClosureDiagram(strands, word);
  EXPECT_TRUE(pd.ok());
  return signedCodeOfPD(pd.value()).value();
}

// (σ1 σ2⁻¹)^k, an alternating 3-braid: a knot for k not a multiple of 3.
std::vector<int> alternatingWord(int k) {
  std::vector<int> word;
  for (int i = 0; i < k; ++i) {
    word.push_back(1);
    word.push_back(-2);
  }
  return word;
}

std::string alexander(const SignedCode& c) {
  auto a = alexanderPolynomial(c);
  EXPECT_TRUE(a.ok()) << (a.ok() ? "" : a.error().message);
  return a.ok() ? a->toString() : "";
}

BigInt valueAtMinusOne(const LaurentPolynomial& v) {
  BigInt s = 0;
  for (const auto& [e, c] : v.terms()) s += (e % 2 != 0) ? BigInt(-c) : BigInt(c);
  return s;
}

}  // namespace

TEST(Alexander, KnownPolynomials) {
  EXPECT_EQ(alexander(SignedCode{}), "1");
  EXPECT_EQ(alexander(knot::test::signedCodeOfPD("[[1,5,2,4],[3,1,4,6],[5,3,6,2]]")), "t^(-1)-1+ t");
  EXPECT_EQ(alexander(knot::test::signedCodeOfPD("[[4,2,5,1],[8,6,1,5],[6,3,7,4],[2,7,3,8]]")), "-t^(-1)+ 3-t");
  // Torus knots T(2,5), T(3,4) = 8_19 and T(3,5) = 10_124: (t^(pq) − 1)(t − 1)/((t^p − 1)(t^q − 1)).
  EXPECT_EQ(alexander(braidClosure(2, {1, 1, 1, 1, 1})), "t^(-2)-t^(-1)+ 1-t+ t^2");
  EXPECT_EQ(alexander(braidClosure(3, {1, 2, 1, 2, 1, 2, 1, 2})), "t^(-3)-t^(-2)+ 1-t^2+ t^3");
  EXPECT_EQ(alexander(braidClosure(3, {1, 2, 1, 2, 1, 2, 1, 2, 1, 2})),
            "t^(-4)-t^(-3)+ t^(-1)-1+ t-t^3+ t^4");
}

TEST(Alexander, MirrorImagesReversalAndSums) {
  const SignedCode t = knot::test::signedCodeOfPD("[[1,5,2,4],[3,1,4,6],[5,3,6,2]]");
  const SignedCode e = knot::test::signedCodeOfPD("[[4,2,5,1],[8,6,1,5],[6,3,7,4],[2,7,3,8]]");
  EXPECT_EQ(alexander(mirrored(t)), alexander(t));
  SignedCode reversed = t;
  std::reverse(reversed.passes.begin(), reversed.passes.end());
  EXPECT_EQ(alexander(normalizedSignedCode(reversed.passes, {0, 1, 1, 1})), alexander(t));
  // Δ of a connected sum is the product: (t^(-1) − 1 + t)(−t^(-1) + 3 − t).
  EXPECT_EQ(alexander(connectedSum(t, e)), "-t^(-2)+ 4*t^(-1)-5+ 4*t-t^2");
}

TEST(Alexander, DeterminantIsTheJonesPolynomialAtMinusOneForEveryTableKnot) {
  const auto table = knot::test::sharedKnotTable();
  if (table.empty()) GTEST_SKIP() << "shared knot table absent";
  int checked = 0;
  for (const auto& row : table) {
    SCOPED_TRACE(row.at("name"));
    auto a = alexanderPolynomial(knot::test::signedCodeOfPD(row.at("pd_notation")));
    ASSERT_TRUE(a.ok()) << a.error().message;
    auto v = parseLaurentPolynomial(row.at("jones_polynomial_knotinfo"));
    ASSERT_TRUE(v.ok());
    // |Δ(−1)| = |V(−1)|, against KnotInfo's Jones polynomial.
    EXPECT_EQ(boost::multiprecision::abs(a->valueAt(-1)),
              boost::multiprecision::abs(valueAtMinusOne(v.value())));
    EXPECT_EQ(a->valueAt(1), 1);
    EXPECT_EQ(a->minDegree, -static_cast<int>(a->coefficients.size() / 2));
    ++checked;
  }
  EXPECT_EQ(checked, 249);
}

TEST(Alexander, FamousCoincidences) {
  const auto table = knot::test::sharedKnotTable();
  if (table.empty()) GTEST_SKIP() << "shared knot table absent";
  std::map<std::string, std::string> a;
  for (const auto& row : table) a[row.at("name")] = alexander(knot::test::signedCodeOfPD(row.at("pd_notation")));
  EXPECT_EQ(a["10_132"], a["5_1"]);                     // the same Alexander (and Jones) polynomial
  EXPECT_EQ(a["8_20"], "t^(-2)-2*t^(-1)+ 3-2*t+ t^2");  // the granny's: (t^(-1) − 1 + t)²
  EXPECT_EQ(a["6_1"], a["9_46"]);                       // slice knots with Δ = −2t^(-1) + 5 − 2t
  EXPECT_EQ(a["8_19"], "t^(-3)-t^(-2)+ 1-t^2+ t^3");
}

TEST(Alexander, LargeDeterminantsAreExact) {
  // (σ1 σ2⁻¹)^50: an alternating knot of 100 crossings whose determinant passes 64 bits;
  // the Goeritz matrix's determinant (its characteristic polynomial at 0) is the same number.
  const SignedCode c = braidClosure(3, alternatingWord(50));
  auto a = alexanderPolynomial(c);
  ASSERT_TRUE(a.ok()) << a.error().message;
  const BigInt det = boost::multiprecision::abs(a->valueAt(-1));
  EXPECT_GT(det, BigInt(std::numeric_limits<long long>::max()));
  auto faces = diagramFaces(c);
  ASSERT_TRUE(faces.ok());
  const IntMatrix g = goeritzForm(c, faces.value(), 0).matrix;
  const std::vector<BigInt> chi = characteristicPolynomial(g, characteristicPolynomialBound(g));
  EXPECT_EQ(boost::multiprecision::abs(chi[0]), det);
  EXPECT_EQ(a->valueAt(1), 1);
}

TEST(Alexander, CostGrowsWithTheCrossings) {
  const SignedCode small = braidClosure(3, alternatingWord(4)), large = braidClosure(3, alternatingWord(40));
  EXPECT_LT(alexanderCost(small), alexanderCost(large));
  EXPECT_LT(alexanderCost(large), InvariantOptions().exactBudget);  // within the default budget
}
