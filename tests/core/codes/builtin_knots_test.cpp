#include "core/codes/builtin_knots.hpp"

#include <gtest/gtest.h>

#include "core/codes/alexander.hpp"
#include "core/codes/signature.hpp"
#include "test_support.hpp"

using namespace knot::core;

TEST(BuiltinKnots, TheTableHasEveryPrimeKnotToTenCrossings) {
  const auto& knots = builtinKnots();
  ASSERT_TRUE(knots.ok()) << knots.error().message;
  ASSERT_EQ(knots->size(), 249u);
  EXPECT_EQ(knots->front().name, "3_1");
  EXPECT_EQ(knots->back().name, "10_165");
  std::map<int, int> perCrossings;
  for (const TableKnot& k : *knots) ++perCrossings[k.crossings];
  EXPECT_EQ(perCrossings,
            (std::map<int, int>{{3, 1}, {4, 1}, {5, 2}, {6, 3}, {7, 7}, {8, 21}, {9, 49}, {10, 165}}));
  ASSERT_NE(findBuiltinKnot("8_19"), nullptr);
  EXPECT_EQ(findBuiltinKnot("8_19")->crossings, 8);
  EXPECT_EQ(findBuiltinKnot("11_1"), nullptr);
  EXPECT_NE(builtinKnotsSource().find("C. Livingston and A. H. Moore, KnotInfo"), std::string::npos);
}

// The asset's KnotInfo columns are the reference table's, value for value.
TEST(BuiltinKnots, KnotInfosColumnsAreTheReferenceTables) {
  const auto table = knot::test::sharedKnotTable();
  if (table.empty()) GTEST_SKIP() << "shared knot table absent";
  const auto& knots = builtinKnots();
  ASSERT_TRUE(knots.ok());
  ASSERT_EQ(knots->size(), table.size());
  for (std::size_t i = 0; i < table.size(); ++i) {
    const TableKnot& k = (*knots)[i];
    const auto& row = table[i];
    SCOPED_TRACE(row.at("name"));
    EXPECT_EQ(k.name, row.at("name"));
    EXPECT_EQ(std::to_string(k.crossings), row.at("crossings"));
    EXPECT_EQ(k.alternating, row.at("alternating") == "Y");
    EXPECT_EQ(k.dt, row.at("dt_notation"));
    EXPECT_EQ(k.pd.toString(), row.at("pd_notation"));
    EXPECT_EQ(k.jones, parseLaurentPolynomial(row.at("jones_polynomial_knotinfo")).value());
  }
}

// The invariants knotbench added to the asset are what it computes from the PD codes.
TEST(BuiltinKnots, TheAddedInvariantsAreRecomputed) {
  const auto& knots = builtinKnots();
  ASSERT_TRUE(knots.ok());
  for (const TableKnot& k : *knots) {
    SCOPED_TRACE(k.name);
    auto a = alexanderPolynomial(k.code);
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(a->toString(), k.alexander);
    EXPECT_EQ(boost::multiprecision::abs(a->valueAt(-1)), BigInt(k.determinant));
    EXPECT_EQ(knotSignature(k.code).value(), k.signature);
    // |Δ(−1)| = |V(−1)| with KnotInfo's Jones polynomial.
    long long v = 0;
    for (const auto& [e, c] : k.jones.terms()) v += (e % 2 ? -c : c);
    EXPECT_EQ(std::llabs(v), k.determinant);
  }
}
