#include "core/diagram/layout_compact.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>
#include <string>

#include "core/codes/catalog.hpp"
#include "core/codes/gauss_parser.hpp"
#include "core/diagram/certificate.hpp"
#include "core/diagram/layout_balanced.hpp"
#include "core/diagram/lift.hpp"
#include "support/random_knots.hpp"
#include "test_support.hpp"

using namespace knot::core;

namespace {

// The readability floors of the compact layout (docs/diagrams.md).
constexpr double kMinAngleDeg = 25.0;
constexpr double kMinClearance = 0.02;
// Largest turn of a strand through a crossing left at a vertex, over the shared table.
constexpr double kTableMaxTurnDeg = 20.0;

// Table knots that may miss the floors at cut 0, each named in docs/diagrams.md with
// the reason. None today; at most 5 % of the table may ever be listed.
const std::set<std::string> kDocumentedMisses = {};

GaussCode code(const std::string& s) {
  auto r = parseGaussCode(s);
  EXPECT_TRUE(r.ok()) << s;
  return r.ok() ? r.value().normalized() : GaussCode();
}

// Lemma 4's lower bound on the segments of any polygonal diagram with k crossings.
std::size_t lemma4Bound(int k) {
  return static_cast<std::size_t>(std::ceil((3.0 + std::sqrt(8.0 * k + 1.0)) / 2.0));
}

// Lemma 9's bound.
std::size_t lemma9Bound(int k) { return static_cast<std::size_t>(2 * k - 1); }

// What every compact (or minimal) layout promises: certified again from its vertices
// alone, the code it was asked for, within 2k − 1 segments, not below Lemma 4's bound,
// and a polygonal lift on its own vertices (Theorem 11).
void expectCompact(const GaussCode& g, const Diagram& d, const std::string& method) {
  EXPECT_TRUE(d.certified);
  EXPECT_EQ(d.method, method);
  EXPECT_EQ(d.code, g);
  auto again = certifyDiagram(g, d.vertices, method);
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again->quality.segments, d.segmentCount());
  EXPECT_LE(d.segmentCount(), lemma9Bound(g.crossingCount()));
  EXPECT_GE(d.segmentCount(), lemma4Bound(g.crossingCount()));
  auto lift = liftPolygonal(d);
  ASSERT_TRUE(lift.ok()) << lift.error().message;
  EXPECT_TRUE(lift->certified);
  EXPECT_EQ(lift->vertices.size(), d.vertices.size());
}

TEST(LayoutCompact, OverhandInFiveReadableSegments) {
  const GaussCode g = code("1+ 2- 3+ 1- 2+ 3-");
  auto d = layoutCompact(g);
  ASSERT_TRUE(d.ok()) << d.error().message;
  expectCompact(g, *d, "compact");
  EXPECT_EQ(d->segmentCount(), 5u);  // 2k − 1; the balanced layout needs 10
  EXPECT_GE(d->quality.minCrossingAngleDeg, kMinAngleDeg);
  EXPECT_GE(d->quality.minClearance, kMinClearance);
  // The crossings lie inside segments, where two straight strands cross.
  for (const PassSite& s : d->passes) EXPECT_FALSE(s.atVertex());
}

TEST(LayoutCompact, PaperDoubleCoinAndFigureEight) {
  for (const char* s : {"1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-", "1+ 2- 3+ 4- 2+ 1- 4+ 3-"}) {
    SCOPED_TRACE(s);
    const GaussCode g = code(s);
    auto d = layoutCompact(g);
    ASSERT_TRUE(d.ok()) << d.error().message;
    expectCompact(g, *d, "compact");
    EXPECT_GE(d->quality.minCrossingAngleDeg, kMinAngleDeg);
    EXPECT_GE(d->quality.minClearance, kMinClearance);
    auto balanced = layoutBalanced(g);
    ASSERT_TRUE(balanced.ok());
    EXPECT_LT(d->segmentCount(), balanced->segmentCount());
  }
}

TEST(LayoutCompact, Deterministic) {
  const GaussCode g = code("1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-");
  auto a = layoutCompact(g), b = layoutCompact(g);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->vertices, b->vertices);
}

TEST(LayoutCompact, NonRealizableIsRejected) {
  auto d = layoutCompact(code("1+ 2- 1- 2+"));
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().kind, ErrorKind::Input);
}

TEST(LayoutCompact, EveryCatalogKnot) {
  for (const auto& entry : builtinCatalog()) {
    SCOPED_TRACE(entry.name);
    auto knot = resolveKnot(entry.name);
    ASSERT_TRUE(knot.ok()) << knot.error().message;
    const GaussCode& g = knot->code.open;
    auto d = layoutCompact(g);
    ASSERT_TRUE(d.ok()) << d.error().message;
    expectCompact(g, *d, "compact");
    EXPECT_GE(d->quality.minCrossingAngleDeg, kMinAngleDeg);
    EXPECT_GE(d->quality.minClearance, kMinClearance);
  }
}

// The acceptance of docs/diagrams.md: every knot of the shared table, cut at pass 0, within
// 2k − 1 segments, certified, with crossing angles of at least 25° and clearance of at
// least 2 % of the diameter; misses only as documented, at most 5 % of the table.
TEST(LayoutCompact, SharedTableWithinLemma9AndReadable) {
  const auto rows = knot::test::sharedKnotTable();
  if (rows.empty()) GTEST_SKIP() << "shared knot table absent (../shared/data/knots_upto10.tsv)";
  std::size_t count = 0, segments = 0, bound = 0;
  double angleSum = 0, clearSum = 0, minAngle = 90, minClear = 1, maxTurn = 0;
  std::set<std::string> misses;
  for (const auto& row : rows) {
    const std::string& name = row.at("name");
    SCOPED_TRACE(name);
    const GaussCode g = code(row.at("open_string_gauss"));
    auto d = layoutCompact(g);
    ASSERT_TRUE(d.ok()) << d.error().message;
    expectCompact(g, *d, "compact");
    ++count;
    segments += d->segmentCount();
    bound += lemma9Bound(g.crossingCount());
    angleSum += d->quality.minCrossingAngleDeg;
    clearSum += d->quality.minClearance;
    minAngle = std::min(minAngle, d->quality.minCrossingAngleDeg);
    minClear = std::min(minClear, d->quality.minClearance);
    if (d->quality.minCrossingAngleDeg < kMinAngleDeg || d->quality.minClearance < kMinClearance)
      misses.insert(name);
    // Crossings left at vertices: the strands run (nearly) straight through them.
    EXPECT_LE(d->quality.maxStrandTurnDeg, kTableMaxTurnDeg);
    maxTurn = std::max(maxTurn, d->quality.maxStrandTurnDeg);
  }
  std::cout << "compact layout on " << count << " table knots: " << segments << " segments (2k - 1: " << bound
            << "), mean " << static_cast<double>(segments) / static_cast<double>(count) << "; smallest crossing angle "
            << minAngle << " deg (mean " << angleSum / static_cast<double>(count) << "), clearance " << minClear
            << " (mean " << clearSum / static_cast<double>(count) << "); largest strand turn at a crossing " << maxTurn
            << " deg; " << misses.size() << " miss the floors\n";
  EXPECT_EQ(count, 249u);
  for (const std::string& m : misses) EXPECT_TRUE(kDocumentedMisses.count(m)) << m << " misses the floors";
  EXPECT_LE(misses.size(), count / 20);
}

TEST(LayoutCompact, RandomCodesWithinLemma9) {
  for (int k : {20, 60, 150}) {
    SCOPED_TRACE("k " + std::to_string(k));
    const GaussCode g = knot::test::randomKnot(k, 1).code;
    auto d = layoutCompact(g);
    ASSERT_TRUE(d.ok()) << d.error().message;
    expectCompact(g, *d, "compact");
  }
}

TEST(LayoutMinimal, RefusesMoreThanTenCrossings) {
  const GaussCode g = knot::test::randomKnot(11, 1).code;
  auto d = layoutMinimal(g);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().kind, ErrorKind::Refused);
  EXPECT_NE(d.error().message.find("at most 10 crossings"), std::string::npos) << d.error().message;
}

TEST(LayoutMinimal, NoMoreSegmentsThanCompactAndFewerOnSome) {
  std::size_t fewer = 0;
  for (const char* s : {"1+ 2- 3+ 1- 2+ 3-", "1+ 2- 3+ 4- 2+ 1- 4+ 3-", "1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-"}) {
    SCOPED_TRACE(s);
    const GaussCode g = code(s);
    auto c = layoutCompact(g);
    auto m = layoutMinimal(g);
    ASSERT_TRUE(c.ok() && m.ok()) << (m.ok() ? "" : m.error().message);
    expectCompact(g, *m, "minimal");
    EXPECT_LE(m->segmentCount(), c->segmentCount());
    if (m->segmentCount() < c->segmentCount()) ++fewer;
  }
  EXPECT_GE(fewer, 1u);
}

// The least distance of a crossing point from a segment not through it, over the
// diameter (floating point).
double crossingClearance(const Diagram& d) {
  const auto& v = d.vertices;
  double diam = 0;
  for (const auto& a : v)
    for (const auto& b : v) diam = std::max(diam, (a - b).norm());
  double least = diam;
  for (std::size_t i = 0; i < d.code.size(); ++i) {
    const auto pos = d.code.positionsOf(d.code[i].label);
    const Eigen::Vector2d p = d.passPoint(i);
    for (std::size_t seg = 0; seg + 1 < v.size(); ++seg) {
      bool through = false;
      for (std::size_t q : {pos[0], pos[1]}) {
        const PassSite& s = d.passes[q];
        through = through || seg == s.segment || (s.atVertex() && seg + 1 == s.segment);
      }
      if (through) continue;
      const Eigen::Vector2d a = v[seg], b = v[seg + 1];
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      least = std::min(least, (a + t * (b - a) - p).norm());
    }
  }
  return least / diam;
}

// The minimal search decides on segments, the certificate and a lift; on the 8-crossing
// random walks of seeds 1 and 2 it ended with two crossings about 3e-4 of the size apart,
// a crossing nearly on a third strand, which neither reads nor leaves room for a rope
// (every motion but fold-sliding refused it). It now ends on the last drawing of fewest
// segments whose crossings keep 0.5 % of the diameter from third strands.
TEST(LayoutMinimal, KeepsCrossingsClearOfThirdStrands) {
  for (std::uint64_t seed : {1u, 2u}) {
    const GaussCode g = knot::test::randomKnot({knot::test::RandomFamily::Walk, 8, seed}).code;
    SCOPED_TRACE(g.toString());
    auto m = layoutMinimal(g);
    ASSERT_TRUE(m.ok()) << m.error().message;
    expectCompact(g, *m, "minimal");
    EXPECT_GE(crossingClearance(*m), 0.005);
    auto c = layoutCompact(g);
    ASSERT_TRUE(c.ok()) << c.error().message;
    EXPECT_LT(m->segmentCount(), c->segmentCount());
  }
}

double diameter(const Diagram& d) {
  double diam = 0;
  for (const auto& a : d.vertices)
    for (const auto& b : d.vertices) diam = std::max(diam, (a - b).norm());
  return diam;
}

// The minimal search's annealing takes every move that keeps the word's cost, so its
// vertices wander: the 5-crossing random walks of seeds 1 and 3 ended 13 times the size of
// their compact drawing, the box of 9 crossings (seed 1) 4 times, and their fixed-finger
// folds, fed one diagram unit per second, ran 107 s, 121 s and 61 s where others of their
// size run 15 s to 25 s. The minimal drawing now keeps the compact one's size (within the
// power of two it is scaled by).
TEST(LayoutMinimal, KeepsTheCompactDrawingsSize) {
  using knot::test::RandomFamily;
  for (const knot::test::SweepCase& sc : {knot::test::SweepCase{RandomFamily::Walk, 5, 1},
                                          knot::test::SweepCase{RandomFamily::Walk, 5, 3},
                                          knot::test::SweepCase{RandomFamily::Box, 9, 1}}) {
    const GaussCode g = knot::test::randomKnot(sc).code;
    SCOPED_TRACE(sc.label() + ": " + g.toString());
    auto m = layoutMinimal(g);
    auto c = layoutCompact(g);
    ASSERT_TRUE(m.ok() && c.ok()) << (m.ok() ? c.error().message : m.error().message);
    expectCompact(g, *m, "minimal");
    const double ratio = diameter(*m) / diameter(*c);
    EXPECT_GT(ratio, 0.7);
    EXPECT_LT(ratio, 1.42);
  }
}

}  // namespace
