#include "core/codes/gauss_code.hpp"

#include <gtest/gtest.h>

#include "core/codes/gauss_parser.hpp"

using namespace knot::core;

namespace {
GaussCode code(const char* s) {
  auto r = parseGaussCode(s);
  EXPECT_TRUE(r.ok()) << s << ": " << (r.ok() ? "" : r.error().message);
  return r.ok() ? r.value() : GaussCode();
}
}  // namespace

TEST(GaussCode, OverhandBasics) {
  GaussCode g = code("1+ 2- 3+ 1- 2+ 3-");
  EXPECT_EQ(g.crossingCount(), 3);
  EXPECT_EQ(g.size(), 6u);
  EXPECT_TRUE(g.isNormalized());
  EXPECT_EQ(g.toString(), "1+ 2- 3+ 1- 2+ 3-");
  EXPECT_EQ(g.toString(Notation::OverUnder), "O1 U2 O3 U1 O2 U3");
  EXPECT_EQ(g.toString(Notation::Signed), "1 -2 3 -1 2 -3");
  EXPECT_EQ(g.overPosition(2), 4u);
  EXPECT_EQ(g.underPosition(2), 1u);
}

TEST(GaussCode, NormalizeRelabelsByFirstAppearance) {
  GaussCode g = code("7+ 3- 9+ 7- 3+ 9-");
  EXPECT_FALSE(g.isNormalized());
  EXPECT_EQ(g.normalized().toString(), "1+ 2- 3+ 1- 2+ 3-");
}

TEST(GaussCode, MirrorSwapsOverAndUnder) {
  EXPECT_EQ(code("1+ 2- 3+ 1- 2+ 3-").mirrored().toString(), "1- 2+ 3- 1+ 2- 3+");
}

TEST(GaussCode, ReverseWalksFromTheOtherEnd) {
  EXPECT_EQ(code("1+ 2- 3+ 1- 2+ 3-").reversed().toString(), "1- 2+ 3- 1+ 2- 3+");
  EXPECT_EQ(code("1+ 2- 1- 3+ 2+ 3-").reversed().toString(), "1- 2+ 1+ 3- 2- 3+");
}

TEST(GaussCode, KnotUnitsOfThreeOverhands) {
  // The paper's example (§2.2): three overhand knots tied in sequence.
  GaussCode g = code("1+ 2- 3+ 1- 2+ 3- 4+ 5- 6+ 4- 5+ 6- 7+ 8- 9+ 7- 8+ 9-");
  auto units = g.knotUnits();
  ASSERT_EQ(units.size(), 3u);
  EXPECT_EQ(units[0].begin, 0u);
  EXPECT_EQ(units[0].end, 6u);
  EXPECT_EQ(units[1].begin, 6u);
  EXPECT_EQ(units[2].end, 18u);
}

TEST(GaussCode, KnotUnitOfPrimeKnotIsWhole) {
  auto units = code("1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-").knotUnits();
  ASSERT_EQ(units.size(), 1u);
  EXPECT_EQ(units[0].end, 16u);
}

TEST(GaussCode, ClosureAndCutRoundTrip) {
  GaussCode g = code("1+ 2- 3+ 1- 2+ 3-");
  ClosedGaussCode c = g.closure();
  EXPECT_EQ(c.cut(0), g);
  EXPECT_EQ(c.cut(1).toString(), "1- 2+ 3- 1+ 2- 3+");
  EXPECT_EQ(c.cut(5).toString(), "1- 2+ 3- 1+ 2- 3+");
}

TEST(GaussCode, FromPassesRejectsBadCodes) {
  EXPECT_FALSE(GaussCode::fromPasses({}).ok());
  EXPECT_FALSE(GaussCode::fromPasses({{1, true}, {1, true}}).ok());
  EXPECT_FALSE(GaussCode::fromPasses({{1, true}, {2, false}}).ok());
  EXPECT_TRUE(GaussCode::fromPasses({{1, true}, {1, false}}).ok());
}
