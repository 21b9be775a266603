#include "core/diagram/layout_balanced.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>

#include "core/codes/catalog.hpp"
#include "core/diagram/certificate.hpp"
#include "core/codes/gauss_parser.hpp"
#include "core/diagram/planar_embedding.hpp"
#include "support/random_knots.hpp"
#include "test_support.hpp"

using namespace knot::core;

namespace {

// Documented quality floors (docs/diagrams.md): every balanced layout of a knot in the
// shared table has crossing angles of at least this many degrees, and vertex–edge
// clearance of at least this fraction of the diameter.
constexpr double kTableMinAngleDeg = 25.0;
constexpr double kTableMinClearance = 0.03;
// Teaching floors (docs/diagrams.md, "Reviewed by eye"): the largest turn of a strand at a
// crossing, and the smallest distance between two crossings over the diameter.
constexpr double kCatalogMaxTurnDeg = 10.0;
constexpr double kCatalogMinSpacing = 0.1;
constexpr double kTableMaxTurnDeg = 45.0;
constexpr double kTableMeanTurnDeg = 5.0;
constexpr double kTableMinSpacing = 0.05;

GaussCode code(const std::string& s) {
  auto r = parseGaussCode(s);
  EXPECT_TRUE(r.ok()) << s << ": " << (r.ok() ? "" : r.error().message);
  return r.ok() ? r.value() : GaussCode();
}

// Lemma 4's lower bound on the segments of any polygonal diagram with k crossings.
std::size_t lemma4Bound(int k) {
  return static_cast<std::size_t>(std::ceil((3.0 + std::sqrt(8.0 * k + 1.0)) / 2.0));
}

// The sign of each crossing as drawn (+1 right-handed), the string oriented start to end.
// Strands may bend at a crossing vertex, so each strand's direction there is the chord
// from its incoming to its outgoing unit direction; the under strand then crosses the
// over strand from right to left exactly when the crossing is positive.
std::vector<int> drawnSigns(const Diagram& d) {
  const GaussCode& g = d.code;
  std::vector<int> sign(static_cast<std::size_t>(g.crossingCount()));
  for (int c = 1; c <= g.crossingCount(); ++c) {
    auto through = [&](std::size_t pass) {
      const PassSite& s = d.passes[pass];  // at a vertex: s.segment is the crossing vertex
      const Eigen::Vector2d p = d.vertices[s.segment];
      return Eigen::Vector2d((d.vertices[s.segment + 1] - p).normalized() -
                             (d.vertices[s.segment - 1] - p).normalized());
    };
    const Eigen::Vector2d o = through(g.overPosition(c)), u = through(g.underPosition(c));
    sign[static_cast<std::size_t>(c - 1)] = o.x() * u.y() - o.y() * u.x() > 0 ? 1 : -1;
  }
  return sign;
}

// Checks everything a balanced layout promises for `g`.
void expectGoodLayout(const GaussCode& g, const Diagram& d) {
  EXPECT_TRUE(d.certified);
  EXPECT_EQ(d.method, "balanced");
  EXPECT_EQ(d.code, g.normalized());
  ASSERT_EQ(d.passes.size(), g.size());
  // Crossings are polyline vertices, each visited twice by the string.
  for (std::size_t i = 0; i < d.passes.size(); ++i) EXPECT_TRUE(d.passes[i].atVertex()) << "pass " << i;
  EXPECT_EQ(d.quality.segments, d.segmentCount());
  EXPECT_GE(d.quality.segments, lemma4Bound(g.crossingCount()));
  // Each arc starts with one bend (two on a kink's loop) and the relaxation splits long
  // edges at most twice, each time adding at most half the vertices: a linear bound.
  EXPECT_LE(d.quality.segments, 6 * (g.size() + 1));
  EXPECT_GT(d.quality.minCrossingAngleDeg, 0.0);
  EXPECT_LE(d.quality.minCrossingAngleDeg, 90.0);
  EXPECT_GT(d.quality.minClearance, 0.0);
  // The drawing shows the embedding's signs (same orientation, no mirror).
  auto e = embedDiagram(g);
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(drawnSigns(d), e->sign);
  // Re-certifying the returned vertices gives the same verdict and figures.
  auto again = certifyDiagram(d.code, d.vertices, "balanced");
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again->quality.segments, d.quality.segments);
}

Diagram layout(const std::string& s) {
  const GaussCode g = code(s);
  auto d = layoutBalanced(g);
  EXPECT_TRUE(d.ok()) << s << ": " << (d.ok() ? "" : d.error().message);
  if (!d.ok()) return Diagram();
  expectGoodLayout(g, d.value());
  return d.value();
}

}  // namespace

TEST(LayoutBalanced, Overhand) {
  Diagram d = layout("1+ 2- 3+ 1- 2+ 3-");
  EXPECT_GT(d.quality.minCrossingAngleDeg, 45.0);
  EXPECT_GT(d.quality.minClearance, 0.1);
  // The two ends are the polyline's ends and lie on short tails.
  ASSERT_GE(d.vertices.size(), 3u);
  EXPECT_LT((d.vertices[0] - d.vertices[1]).norm(), (d.vertices[1] - d.vertices[2]).norm() * 2);
}

TEST(LayoutBalanced, FigureEight) {
  Diagram d = layout("1+ 2- 3+ 1- 4+ 3- 2+ 4-");
  EXPECT_GT(d.quality.minCrossingAngleDeg, 40.0);
}

TEST(LayoutBalanced, DoubleCoin) {
  // The paper's worked example (§3.2, Fig. 6).
  Diagram d = layout("1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-");
  EXPECT_GT(d.quality.minCrossingAngleDeg, 40.0);
}

TEST(LayoutBalanced, Composites) {
  // Granny: two overhand units joined by a bridge; three units; trefoil, kink, figure-eight.
  for (const char* s :
       {"1+ 2- 3+ 1- 2+ 3- 4+ 5- 6+ 4- 5+ 6-", "1+ 2- 3+ 1- 2+ 3- 4+ 5- 6+ 4- 5+ 6- 7+ 8- 9+ 7- 8+ 9-",
        "1+ 2- 3+ 1- 2+ 3- 4+ 4- 5+ 6- 7+ 5- 8+ 7- 6+ 8-"}) {
    SCOPED_TRACE(s);
    Diagram d = layout(s);
    EXPECT_GT(d.quality.minCrossingAngleDeg, 20.0);
  }
}

TEST(LayoutBalanced, KinksAndBigons) {
  for (const char* s : {"1+ 1-", "1- 1+", "1+ 1- 2+ 2-", "1+ 2+ 2- 1-", "1+ 2- 3+ 1- 2+ 4+ 4- 3-",
                        "1+ 1- 2+ 3- 4+ 2- 3+ 4-", "1+ 2+ 3+ 1- 2- 3-", "1- 2- 3+ 1+ 2+ 3-"}) {
    SCOPED_TRACE(s);
    layout(s);
  }
}

TEST(LayoutBalanced, DeeplyNestedLoops) {
  // 1+ 2+ … n+ n- … 1-: each loop inside the last. Tutte's placement shrinks nested cells
  // exponentially, below double precision here; the layout must still certify.
  std::string s;
  const int n = 24;
  for (int i = 1; i <= n; ++i) s += std::to_string(i) + "+ ";
  for (int i = n; i >= 1; --i) s += std::to_string(i) + "- ";
  layout(s);
}

TEST(LayoutBalanced, NonRealizableIsRejected) {
  auto d = layoutBalanced(code("1+ 2- 1- 2+"));
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().kind, ErrorKind::Input);
  EXPECT_EQ(d.error().message.rfind("no planar diagram: ", 0), 0u) << d.error().message;
}

TEST(LayoutBalanced, Deterministic) {
  const GaussCode g = code("1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-");
  auto a = layoutBalanced(g), b = layoutBalanced(g);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->vertices, b->vertices);
}

TEST(LayoutBalanced, OptionsAreHonoured) {
  const GaussCode g = code("1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-");
  BalancedOptions keep;
  keep.removeBends = false;
  auto all = layoutBalanced(g, keep);
  auto fewer = layoutBalanced(g);
  ASSERT_TRUE(all.ok() && fewer.ok());
  // Without bend removal every arc keeps its bend: at least two segments per arc.
  EXPECT_GE(all->quality.segments, 2 * (g.size() + 1));
  EXPECT_LT(fewer->quality.segments, all->quality.segments);
  BalancedOptions tutteOnly;
  tutteOnly.relaxIterations = 0;
  tutteOnly.removeBends = false;
  auto raw = layoutBalanced(g, tutteOnly);
  ASSERT_TRUE(raw.ok()) << raw.error().message;
  expectGoodLayout(g, raw.value());
}

TEST(LayoutBalanced, EveryTableRowAtThreeCuts) {
  auto rows = knot::test::sharedKnotTable();
  if (rows.empty()) GTEST_SKIP() << "shared knot table absent";
  int laidOut = 0;
  for (const auto& row : rows) {
    const GaussCode g = code(row.at("open_string_gauss"));
    const ClosedGaussCode closed = g.closure();
    for (std::size_t cut : {std::size_t{0}, closed.size() / 3, 2 * closed.size() / 3}) {
      SCOPED_TRACE(row.at("name") + " cut " + std::to_string(cut));
      const GaussCode open = closed.cut(cut);
      auto d = layoutBalanced(open);
      ASSERT_TRUE(d.ok()) << d.error().message;
      expectGoodLayout(open, d.value());
      EXPECT_GE(d->quality.minCrossingAngleDeg, kTableMinAngleDeg);
      EXPECT_GE(d->quality.minClearance, kTableMinClearance);
      ++laidOut;
    }
  }
  EXPECT_GT(laidOut, 600);
}

TEST(LayoutBalanced, RandomProjectedPolygons) {
  // Seeded random realizable codes (projections of random 3D polygons), up to 200 crossings.
  for (int k : {5, 20, 50, 100, 200}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      SCOPED_TRACE("k " + std::to_string(k) + " seed " + std::to_string(seed));
      const GaussCode g = knot::test::randomKnot(k, seed).code;
      auto d = layoutBalanced(g);
      ASSERT_TRUE(d.ok()) << d.error().message;
      expectGoodLayout(g, d.value());
    }
  }
}

namespace {

// The smallest distance between two crossings over the diameter of the vertices.
double crossingSpacing(const Diagram& d) {
  double diameter = 0, best = 1e300;
  for (const auto& a : d.vertices)
    for (const auto& b : d.vertices) diameter = std::max(diameter, (a - b).norm());
  for (std::size_t i = 0; i < d.passes.size(); ++i)
    for (std::size_t j = i + 1; j < d.passes.size(); ++j)
      if (d.code[i].label != d.code[j].label) best = std::min(best, (d.passPoint(i) - d.passPoint(j)).norm());
  return diameter > 0 && best < 1e300 ? best / diameter : 1.0;
}

// Teaching figures of a set of balanced layouts: the largest strand turn at a crossing
// (a strand that bends at its crossing reads as two strands meeting at a corner).
struct TurnFigures {
  double worst = 0, sum = 0, segments = 0, minAngle = 90, minClearance = 1, gapSum = 0, minGap = 1,
         angleSum = 0, clearanceSum = 0;
  int count = 0;
  std::string worstName;
  void add(const Diagram& d, const std::string& name) {
    sum += d.quality.maxStrandTurnDeg;
    segments += static_cast<double>(d.quality.segments);
    minAngle = std::min(minAngle, d.quality.minCrossingAngleDeg);
    angleSum += d.quality.minCrossingAngleDeg;
    clearanceSum += d.quality.minClearance;
    minClearance = std::min(minClearance, d.quality.minClearance);
    const double gap = crossingSpacing(d);
    gapSum += gap;
    minGap = std::min(minGap, gap);
    ++count;
    if (d.quality.maxStrandTurnDeg > worst) worst = d.quality.maxStrandTurnDeg, worstName = name;
  }
  double mean() const { return count ? sum / count : 0; }
};

}  // namespace

TEST(LayoutBalanced, StrandsRunNearlyStraightThroughCrossingsOnTheCatalog) {
  TurnFigures f;
  for (const CatalogEntry& entry : builtinCatalog()) {
    SCOPED_TRACE(entry.name);
    auto k = resolveKnot(entry.name);
    ASSERT_TRUE(k.ok()) << k.error().message;
    auto d = layoutBalanced(k->code.open);
    ASSERT_TRUE(d.ok()) << d.error().message;
    f.add(d.value(), entry.name);
    // Reviewed by eye (docs/diagrams.md): strands read straight through their crossings,
    // and no two crossings crowd each other.
    EXPECT_LE(d->quality.maxStrandTurnDeg, kCatalogMaxTurnDeg);
    EXPECT_GE(crossingSpacing(d.value()), kCatalogMinSpacing);
  }
  std::cout << "catalog: max strand turn at a crossing " << f.mean() << " deg on average, at most " << f.worst
            << " (" << f.worstName << "); segments " << f.segments / f.count << " on average, angles "
            << f.angleSum / f.count << " on average, >= " << f.minAngle << " deg, clearance "
            << f.clearanceSum / f.count << " on average, >= " << f.minClearance << ", crossing spacing "
            << f.gapSum / f.count << " on average, >= " << f.minGap << "\n";
}

TEST(LayoutBalanced, StrandsRunNearlyStraightThroughCrossingsOnTheTable) {
  auto rows = knot::test::sharedKnotTable();
  if (rows.empty()) GTEST_SKIP() << "shared knot table absent";
  TurnFigures f;
  for (const auto& row : rows) {
    const ClosedGaussCode closed = code(row.at("open_string_gauss")).closure();
    for (std::size_t cut : {std::size_t{0}, closed.size() / 3, 2 * closed.size() / 3}) {
      auto d = layoutBalanced(closed.cut(cut));
      ASSERT_TRUE(d.ok()) << d.error().message;
      f.add(d.value(), row.at("name") + " cut " + std::to_string(cut));
      EXPECT_LE(d->quality.maxStrandTurnDeg, kTableMaxTurnDeg) << row.at("name") << " cut " << cut;
      EXPECT_GE(crossingSpacing(d.value()), kTableMinSpacing) << row.at("name") << " cut " << cut;
    }
  }
  EXPECT_LE(f.mean(), kTableMeanTurnDeg);
  std::cout << "table: max strand turn at a crossing " << f.mean() << " deg on average, at most " << f.worst
            << " (" << f.worstName << "); segments " << f.segments / f.count << " on average, angles "
            << f.angleSum / f.count << " on average, >= " << f.minAngle << " deg, clearance "
            << f.clearanceSum / f.count << " on average, >= " << f.minClearance << ", crossing spacing "
            << f.gapSum / f.count << " on average, >= " << f.minGap << "\n";
}
