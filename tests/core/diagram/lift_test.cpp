// Tests of the Theorem 11 lift and the smooth rope lift.
#include "core/diagram/lift.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/diagram/certificate.hpp"
#include "core/codes/gauss_parser.hpp"
#include "support/random_knots.hpp"

namespace knot::core {
namespace {

using Poly = std::vector<Eigen::Vector2d>;

Diagram diagram(const char* code, std::initializer_list<std::pair<double, double>> pts) {
  Poly p;
  for (const auto& [x, y] : pts) p.emplace_back(x, y);
  auto d = certifyDiagram(parseGaussCode(code).value(), p, "hand");
  EXPECT_TRUE(d.ok()) << d.error().message;
  return d.value();
}

// Height of the lift at pass i, interpolated along its segment.
double heightAt(const Lift& l, std::size_t i) {
  const PassSite& s = l.passes[i];
  if (s.atVertex()) return l.vertices[s.segment].z();
  return (1 - s.t) * l.vertices[s.segment].z() + s.t * l.vertices[s.segment + 1].z();
}

// Every over pass at least `gap` above its under pass.
void expectOrdered(const Lift& l, double gap) {
  for (std::size_t i = 0; i < l.code.size(); ++i) {
    if (!l.code[i].over) continue;
    const std::size_t u = l.code.underPosition(l.code[i].label);
    EXPECT_GE(heightAt(l, i) - heightAt(l, u), gap) << "crossing " << l.code[i].label;
  }
}

TEST(LiftPolygonal, Theorem11HeightsAtVertexCrossings) {
  // Both passes at vertices 1 and 4: z = +1 over, -1 under, 0 elsewhere.
  Diagram d = diagram("1+ 1-", {{-2, 0}, {0, 0}, {2, 1}, {1, -2}, {0, 0}, {-1, 2}});
  auto l = liftPolygonal(d);
  ASSERT_TRUE(l.ok()) << l.error().message;
  EXPECT_TRUE(l->certified);
  EXPECT_EQ(l->method, "polygonal");
  std::vector<double> z;
  for (const auto& v : l->vertices) z.push_back(v.z());
  EXPECT_EQ(z, (std::vector<double>{0, 1, 0, 0, -1, 0}));
  auto m = liftPolygonal(diagram("1- 1+", {{-2, 0}, {0, 0}, {2, 1}, {1, -2}, {0, 0}, {-1, 2}}));
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->vertices[1].z(), -1.0);
  EXPECT_EQ(m->vertices[4].z(), 1.0);
}

TEST(LiftPolygonal, KeepsTheorem11HeightsWhenTheyOrderAPassInsideASegment) {
  // Pass 1 lies inside segment 0 (heights 0 and 0); pass 2 at vertex 3 (z = -1).
  Diagram d = diagram("1+ 1-", {{0, 0}, {4, 0}, {4, 2}, {2, 0}, {1, -2}});
  auto l = liftPolygonal(d);
  ASSERT_TRUE(l.ok()) << l.error().message;
  std::vector<double> z;
  for (const auto& v : l->vertices) z.push_back(v.z());
  EXPECT_EQ(z, (std::vector<double>{0, 0, 0, -1, 0}));
  expectOrdered(*l, 1.0);
}

TEST(LiftPolygonal, FourSegmentsCannotLiftAnOverhand) {
  // The 4-segment overhand diagram has no straight lift on its own vertices at all: with
  // its exact crossing parameters, 81·gap1 + 91·gap2 + 40·gap3 vanishes identically in the
  // vertex heights (a Farkas certificate), so the three gaps cannot all be positive (in
  // line with Theorem 13's five links). Unbounded heights would only "work" by rounding.
  Diagram d = diagram("1+ 2- 3+ 1- 2+ 3-", {{-2, 2}, {5, 3}, {1, 0}, {2, 4}, {2, 0}});
  auto l = liftPolygonal(d);
  ASSERT_FALSE(l.ok());
  EXPECT_EQ(l.error().kind, ErrorKind::Internal);
  EXPECT_NE(l.error().message.find("lift: no heights within ±8"), std::string::npos) << l.error().message;
}

TEST(LiftPolygonal, SolvesHeightsWhenAllPassesAreInsideSegments) {
  // A random overhand (the first seed whose projection reads 1+ 2- 3+ 1- 2+ 3-): every
  // crossing inside segments, so Theorem 11's zeros order nothing and the linear program
  // raises and lowers vertices.
  const GaussCode overhand = parseGaussCode("1+ 2- 3+ 1- 2+ 3-").value();
  std::uint64_t seed = 1;
  test::RandomKnot knot = test::randomKnot(3, seed);
  while (knot.code != overhand) knot = test::randomKnot(3, ++seed);
  auto d = certifyDiagram(knot.code, knot.projection(), "random");
  ASSERT_TRUE(d.ok()) << d.error().message;
  for (const PassSite& s : d->passes) EXPECT_FALSE(s.atVertex());
  auto l = liftPolygonal(*d);
  ASSERT_TRUE(l.ok()) << l.error().message;
  EXPECT_TRUE(l->certified);
  expectOrdered(*l, 1.0 - 1e-9);
  for (const auto& v : l->vertices) EXPECT_LE(std::abs(v.z()), 8.0);
}

TEST(LiftPolygonal, RejectsUncertifiedDiagrams) {
  Diagram d = diagram("1+ 1-", {{0, 0}, {4, 0}, {4, 2}, {2, 0}, {1, -2}});
  d.certified = false;
  auto l = liftPolygonal(d);
  ASSERT_FALSE(l.ok());
  EXPECT_EQ(l.error().message, "lift: the diagram is not certified");
}

TEST(LiftPolygonal, LiftsRandomDiagrams) {
  // Random projections have every crossing inside segments and many crossings per
  // segment; the generator's own polygon shows a lift exists.
  for (int k : {3, 10, 30}) {
    for (std::uint64_t seed : {1u, 2u}) {
      const auto knot = test::randomKnot(k, seed);
      auto d = certifyDiagram(knot.code, knot.projection(), "random");
      ASSERT_TRUE(d.ok()) << d.error().message;
      auto l = liftPolygonal(*d);
      ASSERT_TRUE(l.ok()) << "k=" << k << " seed=" << seed << ": " << l.error().message;
      expectOrdered(*l, 1.0 - 1e-9);
    }
  }
}

TEST(LiftPolygonal, Theorem11OnCrossingsAtVertices) {
  // Every crossing at a shared vertex: exactly Theorem 11's heights, no linear program.
  const auto knot = test::randomKnot(200, 4);
  auto d = certifyDiagram(knot.code, knot.crossingsAtVertices(), "random");
  ASSERT_TRUE(d.ok()) << d.error().message;
  auto l = liftPolygonal(*d);
  ASSERT_TRUE(l.ok()) << l.error().message;
  std::vector<double> expected(d->vertices.size(), 0.0);
  for (std::size_t i = 0; i < d->passes.size(); ++i) expected[d->passes[i].segment] = d->code[i].over ? 1 : -1;
  for (std::size_t v = 0; v < expected.size(); ++v) ASSERT_EQ(l->vertices[v].z(), expected[v]) << v;
}

TEST(LiftSmooth, SubdividesAndCertifies) {
  // The smooth lift bends between vertices, so even the 4-segment overhand lifts.
  Diagram d = diagram("1+ 2- 3+ 1- 2+ 3-", {{-2, 2}, {5, 3}, {1, 0}, {2, 4}, {2, 0}});
  auto l = liftSmooth(d, 8);
  ASSERT_TRUE(l.ok()) << l.error().message;
  EXPECT_TRUE(l->certified);
  EXPECT_EQ(l->method, "smooth");
  // 4 segments × 8 samples + the last vertex, plus one vertex per pass inside a segment,
  // less the samples too close to those.
  EXPECT_GE(l->vertices.size(), 4u * 8u + 1u);
  EXPECT_LE(l->vertices.size(), 4u * 8u + 1u + 6u);
  // The diagram's vertices are among the lift's, in order, unchanged.
  std::size_t next = 0;
  for (const auto& v : l->vertices) {
    if (next < d.vertices.size() && v.x() == d.vertices[next].x() && v.y() == d.vertices[next].y()) ++next;
  }
  EXPECT_EQ(next, d.vertices.size());
  // Heights: 0 at both ends, within [-1, 1], ±1 at passes.
  EXPECT_EQ(l->vertices.front().z(), 0.0);
  EXPECT_NEAR(l->vertices.back().z(), 0.0, 1e-12);
  for (const auto& v : l->vertices) EXPECT_LE(std::abs(v.z()), 1.0);
  expectOrdered(*l, 1.0);
}

TEST(LiftSmooth, HeightsAreOneAtVertexPasses) {
  Diagram d = diagram("1+ 1-", {{-2, 0}, {0, 0}, {2, 1}, {1, -2}, {0, 0}, {-1, 2}});
  auto l = liftSmooth(d, 4);
  ASSERT_TRUE(l.ok()) << l.error().message;
  EXPECT_EQ(l->vertices.size(), 5u * 4u + 1u);
  EXPECT_EQ(l->vertices[4].z(), 1.0);   // diagram vertex 1
  EXPECT_EQ(l->vertices[16].z(), -1.0); // diagram vertex 4
  // Midway between the two passes (along the string) the rope is at height 0.
  EXPECT_NEAR(l->vertices[10].z(), 0.0, 1e-12);
  EXPECT_FALSE(liftSmooth(d, 0).ok());
}

TEST(LiftSmooth, LiftsRandomDiagrams) {
  for (int k : {5, 40, 150}) {
    const auto knot = test::randomKnot(k, 5);
    auto d = certifyDiagram(knot.code, knot.projection(), "random");
    ASSERT_TRUE(d.ok()) << d.error().message;
    auto l = liftSmooth(*d, 6);
    ASSERT_TRUE(l.ok()) << "k=" << k << ": " << l.error().message;
    expectOrdered(*l, 0.5);
  }
}

}  // namespace
}  // namespace knot::core
