#include "core/codes/reidemeister.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "core/codes/jones.hpp"
#include "support/random_knots.hpp"
#include "support/random_moves.hpp"
#include "test_support.hpp"

using namespace knot::core;

namespace {

LaurentPolynomial jones(const SignedCode& c) {
  if (c.empty()) return LaurentPolynomial::constant(1);
  auto v = jonesPolynomial(planarDiagramOf(c));
  EXPECT_TRUE(v.ok());
  return v.ok() ? v.value() : LaurentPolynomial();
}

const char* kTrefoilPD = "[[1,5,2,4],[3,1,4,6],[5,3,6,2]]";

}  // namespace

TEST(Reidemeister, KinksAndBigonsAreRemoved) {
  // A kink: 1+ 1- then the trefoil.
  const SignedCode t = knot::test::signedCodeOfPD(kTrefoilPD);
  SignedCode kinked = connectedSum(SignedCode{{{1, true}, {1, false}}, {-1}}, t);
  ASSERT_TRUE(diagramFaces(kinked).ok());
  EXPECT_EQ(findKink(kinked), 0);
  Simplification s = simplify(kinked);
  EXPECT_EQ(s.moveI, 1);
  EXPECT_EQ(canonicalKey(s.code, true), canonicalKey(t, true));
  // Two crossings of one strand over another, as a poke leaves them: a bigon.
  knot::test::SplitMix64 rng(1);
  const SignedCode poked = knot::test::addRandomPoke(t, rng);
  auto faces = diagramFaces(poked);
  ASSERT_TRUE(faces.ok());
  EXPECT_FALSE(findBigon(poked, faces.value()).empty());
  s = simplify(poked);
  EXPECT_EQ(s.moveII, 1);
  EXPECT_EQ(s.code.crossingCount(), 3);
  // An alternating diagram has no bigon to remove: its bigons alternate.
  EXPECT_TRUE(findBigon(t, diagramFaces(t).value()).empty());
}

TEST(Reidemeister, TableDiagramsAreAlreadySimplest) {
  const auto table = knot::test::sharedKnotTable();
  if (table.empty()) GTEST_SKIP() << "shared knot table absent";
  for (const auto& row : table) {
    const Simplification s = simplify(knot::test::signedCodeOfPD(row.at("pd_notation")));
    EXPECT_EQ(s.moves(), 0) << row.at("name");
  }
}

// Random kinks and pokes on every table knot: the knot (its exact Jones polynomial) is
// unchanged by the generator and by the simplification, which gets back to the table's
// crossing number (with III moves where the I and II moves alone do not).
TEST(Reidemeister, RandomKinksAndPokesComeOffTheTableKnots) {
  const auto table = knot::test::sharedKnotTable();
  if (table.empty()) GTEST_SKIP() << "shared knot table absent";
  int minimal = 0, total = 0, usedIII = 0;
  for (const auto& row : table) {
    const SignedCode c = knot::test::signedCodeOfPD(row.at("pd_notation"));
    const LaurentPolynomial v = jones(c);
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      SCOPED_TRACE(row.at("name") + " seed " + std::to_string(seed));
      const SignedCode big = knot::test::addRandomMoves(c, 2 + seed % 3, 2 + seed, seed * 7919 + total);
      EXPECT_EQ(big.crossingCount(), c.crossingCount() + 2 + seed % 3 + 2 * (2 + seed));
      EXPECT_EQ(jones(big), v);
      const Simplification s = simplify(big);
      EXPECT_EQ(jones(s.code), v);
      EXPECT_GE(s.code.crossingCount(), c.crossingCount());
      minimal += s.code.crossingCount() == c.crossingCount();
      usedIII += s.moveIII > 0;
      ++total;
    }
  }
  EXPECT_EQ(minimal, total) << usedIII << " used III moves";
}

TEST(Reidemeister, RandomKinkedUnknotsSimplifyToNothing) {
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const int kinks = 1 + static_cast<int>(seed % 4), pokes = static_cast<int>(seed % 7);
    const SignedCode u = knot::test::addRandomMoves(SignedCode{}, kinks, pokes, seed);
    EXPECT_EQ(u.crossingCount(), kinks + 2 * pokes);
    EXPECT_EQ(jones(u), LaurentPolynomial::constant(1));
    const Simplification s = simplify(u);
    EXPECT_TRUE(s.code.empty()) << u.toString() << " -> " << s.code.toString();
    EXPECT_EQ(s.moveI + 2 * s.moveII, kinks + 2 * pokes);
  }
}

// III moves scramble the diagram; the knot stays, and the simplification still reaches
// the crossing number on most of them.
TEST(Reidemeister, MoveIIIKeepsTheKnot) {
  const SignedCode t = knot::test::signedCodeOfPD("[[4,2,5,1],[8,6,1,5],[6,3,7,4],[2,7,3,8]]");
  int minimal = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const SignedCode big = knot::test::addRandomMoves(t, 2, 3, seed, 4);
    EXPECT_EQ(jones(big), jones(t));
    const Simplification with = simplify(big);
    SimplifyOptions noIII;
    noIII.moveIII = false;
    const Simplification without = simplify(big, noIII);
    EXPECT_EQ(jones(with.code), jones(t));
    EXPECT_LE(with.code.crossingCount(), without.code.crossingCount());
    minimal += with.code.crossingCount() == 4;
  }
  EXPECT_GE(minimal, 30);
}

TEST(Reidemeister, LargeCodesStopAtTheBudget) {
  const knot::test::RandomKnot k = knot::test::randomKnot(600, 42);
  auto c = signedCodeOfOpen(k.code);
  ASSERT_TRUE(c.ok());
  const auto start = std::chrono::steady_clock::now();
  const Simplification s = simplify(c.value());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 3.0);
  EXPECT_LE(s.code.crossingCount(), 600);
  EXPECT_TRUE(diagramFaces(s.code).ok());
}

// All kinks at once are the kinks one at a time: the same crossings go, in any order.
TEST(Reidemeister, RemovingEveryKinkInOneSweepIsRemovingThemOneByOne) {
  const SignedCode t = knot::test::signedCodeOfPD(kTrefoilPD);
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    knot::test::SplitMix64 rng(seed);
    SignedCode c = seed % 3 == 0 ? SignedCode{} : t;
    for (int k = 0; k < 12; ++k) c = knot::test::addRandomKink(c, rng);
    SignedCode one = c;
    int count = 0;
    for (int k; (k = findKink(one)) >= 0; ++count)
      one = removePasses(one, {k, (k + 1) % static_cast<int>(one.passes.size())});
    int removed = -1;
    const SignedCode all = removeKinks(c, removed);
    EXPECT_EQ(removed, count) << seed;
    EXPECT_EQ(all.passes, one.passes) << seed;
    EXPECT_EQ(all.signs, one.signs) << seed;
  }
}

// The budget bounds the I and II moves too, not the III search alone.
TEST(Reidemeister, TheBudgetBoundsEveryMove) {
  const SignedCode big = knot::test::addRandomMoves(knot::test::signedCodeOfPD(kTrefoilPD), 0, 150, 5);
  SimplifyOptions small;
  small.budget = 2e4;
  const Simplification cut = simplify(big, small), whole = simplify(big);
  EXPECT_TRUE(cut.budgetReached);
  EXPECT_FALSE(whole.budgetReached);
  EXPECT_LT(cut.moves(), whole.moves());
  EXPECT_GT(cut.code.crossingCount(), whole.code.crossingCount());
  EXPECT_TRUE(diagramFaces(cut.code).ok());
}
