#include "core/motion/motion_spread.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/codes/catalog.hpp"
#include "core/diagram/certificate.hpp"
#include "core/diagram/layout_balanced.hpp"
#include "core/diagram/layout_paper.hpp"
#include "core/diagram/lift.hpp"
#include "core/diagram/polyline_geometry.hpp"
#include "core/weave/weaving.hpp"
#include "support/random_knots.hpp"

using namespace knot::core;

namespace {

Diagram paperDiagram(const char* name) {
  auto knot = resolveKnot(name);
  EXPECT_TRUE(knot.ok());
  auto d = layoutPaper(knot->code.open);
  EXPECT_TRUE(d.ok()) << (d.ok() ? "" : d.error().message);
  return d.value();
}

// The chain's projection certifies as a diagram of the code and the chain as its lift.
void expectCertified(const Lift& l) {
  std::vector<Eigen::Vector2d> xy;
  for (const auto& p : l.vertices) xy.emplace_back(p.x(), p.y());
  auto d = certifyDiagram(l.code, xy, "check");
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_TRUE(certifyLift(d.value(), l.vertices, "check").ok());
}

}  // namespace

TEST(MotionSpread, OpensTheSharpCornerOfALift) {
  // 7_4's Theorem 11 lift on the paper layout has a corner the sliding fold cannot pass.
  auto lift = liftPolygonal(paperDiagram("7_4"));
  ASSERT_TRUE(lift.ok());
  const SpreadReport before = spreadFigures(lift->vertices);
  EXPECT_LT(before.cornerBefore, 29.0);
  SpreadReport r;
  auto s = spreadLift(lift.value(), {}, &r);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(r.cornerBefore, before.cornerBefore);
  EXPECT_GT(r.cornerAfter, r.cornerBefore);
  EXPECT_GT(r.moves, 0);
  EXPECT_EQ(s->vertices.size(), lift->vertices.size());
  EXPECT_EQ(s->code.toString(), lift->code.toString());
  expectCertified(s.value());
}

TEST(MotionSpread, WidensASqueezedAlignedConfigurationAndKeepsItsStretch) {
  // 8_2's aligned configuration (paper layout) has non-adjacent segments 1.5e-4 of its
  // size apart.
  const Diagram d = paperDiagram("8_2");
  const WeaveResult w = weaveBest(d.code);
  auto a = alignDiagram(d, w);
  ASSERT_TRUE(a.ok()) << a.error().message;
  SpreadReport r;
  auto s = spreadAligned(a.value(), {}, &r);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_LT(r.clearanceBefore, 2e-4);
  EXPECT_GT(r.clearanceAfter, 5 * r.clearanceBefore);
  expectCertified(s->lift);
  // The straight stretch is where it was: its weft crossings stay on the drag line.
  const auto toLift = alignedLiftIndices(a.value());
  ASSERT_EQ(s->stretchBegin, toLift[a->stretchBegin]);
  ASSERT_EQ(s->stretchEnd, toLift[a->stretchEnd]);
  for (std::size_t v = s->stretchBegin; v <= s->stretchEnd; ++v)
    EXPECT_EQ(s->lift.vertices[v], a->lift.vertices[v]);
  // The diagram is the spread lift's projection.
  ASSERT_EQ(s->diagram.vertices.size(), s->lift.vertices.size());
  for (std::size_t i = 0; i < s->lift.vertices.size(); ++i)
    EXPECT_EQ(s->diagram.vertices[i], s->lift.vertices[i].head<2>());
}

TEST(MotionSpread, LeavesARoomyConfigurationAlone) {
  auto lift = liftPolygonal(paperDiagram("overhand"));
  ASSERT_TRUE(lift.ok());
  SpreadOptions o;
  o.targetClearance = 0.01;  // the overhand's lift has 0.037
  o.minCornerDeg = 10;
  SpreadReport r;
  auto s = spreadLift(lift.value(), o, &r);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(r.moves, 0);
  EXPECT_EQ(s->vertices, lift->vertices);
}

namespace {
// Least distance in projection between non-adjacent segments that do not cross there.
double planarClearance(const std::vector<Eigen::Vector3d>& c) {
  std::vector<Eigen::Vector3d> f;
  for (const auto& p : c) f.emplace_back(p.x(), p.y(), 0.0);
  double lo = std::numeric_limits<double>::infinity(), size = 0;
  for (const auto& p : f) size = std::max(size, p.norm());
  for (std::size_t i = 0; i + 1 < f.size(); ++i)
    for (std::size_t j = i + 2; j + 1 < f.size(); ++j) {
      const double d = segmentSegmentDistance(f[i], f[i + 1], f[j], f[j + 1]);
      if (d > 1e-12 * size) lo = std::min(lo, d);
    }
  return lo;
}
}  // namespace

TEST(MotionSpread, PlanarSpreadingWidensTheProjectionAndKeepsTheHeights) {
  // 8_5's paper layout nearly touches itself in projection (5.5e-3 apart); its lift, made
  // nearly flat (heights a millionth of what they were), is spread in the plane.
  auto lift = liftPolygonal(paperDiagram("8_5"));
  ASSERT_TRUE(lift.ok());
  Lift flat = lift.value();
  for (auto& p : flat.vertices) p.z() *= 1e-6;
  expectCertified(flat);
  SpreadOptions o;
  o.planar = true;
  SpreadReport r;
  auto s = spreadLift(flat, o, &r);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_GT(r.moves, 0);
  EXPECT_LT(planarClearance(flat.vertices), 6e-3);
  EXPECT_GT(planarClearance(s->vertices), 10 * planarClearance(flat.vertices));
  ASSERT_EQ(s->vertices.size(), flat.vertices.size());
  for (std::size_t i = 0; i < flat.vertices.size(); ++i) EXPECT_EQ(s->vertices[i].z(), flat.vertices[i].z()) << i;
  expectCertified(s.value());
}

namespace {
// Interior angle at vertex v, degrees.
double cornerDeg(const std::vector<Eigen::Vector3d>& c, std::size_t v) {
  const Eigen::Vector3d a = c[v - 1] - c[v], b = c[v + 1] - c[v];
  return std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0)) * 180 / M_PI;
}
}  // namespace

TEST(MotionSpread, FlatteningScalesTheHeightsToTheSlopeAndKeepsTheLift) {
  // A random 40-crossing code on the balanced layout: Theorem 11's ±1 over a drawing about
  // two units wide zigzags almost vertically.
  const auto knot = knot::test::randomKnot(40, 1);
  auto d = layoutBalanced(knot.code);
  ASSERT_TRUE(d.ok()) << d.error().message;
  auto lift = liftPolygonal(d.value());
  ASSERT_TRUE(lift.ok());
  const double scale = flatteningScale(lift->vertices);
  EXPECT_LT(scale, 0.05);
  auto flat = flattenLift(lift.value());
  ASSERT_TRUE(flat.ok()) << flat.error().message;
  ASSERT_EQ(flat->vertices.size(), lift->vertices.size());
  double steepest = 0;
  for (std::size_t i = 0; i < flat->vertices.size(); ++i) {
    const Eigen::Vector3d &p = flat->vertices[i], &q = lift->vertices[i];
    EXPECT_EQ(p.head<2>(), q.head<2>()) << i;  // the same projection
    EXPECT_NEAR(p.z(), scale * q.z(), 1e-15) << i;
    if (i > 0) {
      const Eigen::Vector3d e = p - flat->vertices[i - 1];
      steepest = std::max(steepest, std::atan2(std::abs(e.z()), e.head<2>().norm()) * 180 / M_PI);
    }
  }
  EXPECT_NEAR(steepest, kFlatSlopeDeg, 1e-9);
  expectCertified(flat.value());
  // Its sharpest corner is now about the projection's, a rope can follow it.
  EXPECT_LT(spreadFigures(lift->vertices).cornerBefore, 10.0);
  EXPECT_GT(spreadFigures(flat->vertices).cornerBefore, 2 * spreadFigures(lift->vertices).cornerBefore);
  // A lift no steeper than the slope is left as it is.
  auto again = flattenLift(flat.value());
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->vertices, flat->vertices);
}

TEST(MotionSpread, ALocalSpreadMovesOnlyItsVerticesAndMakesNothingThereWorse) {
  // 7_4's lift on the paper layout: open its sharpest corner, moving only the corner and
  // its two neighbours.
  auto lift = liftPolygonal(paperDiagram("7_4"));
  ASSERT_TRUE(lift.ok());
  const auto& c = lift->vertices;
  std::size_t v = 1;
  for (std::size_t w = 1; w + 1 < c.size(); ++w)
    if (cornerDeg(c, w) < cornerDeg(c, v)) v = w;
  const double before = cornerDeg(c, v);
  EXPECT_LT(before, 29.0);
  SpreadOptions o;
  o.movable = {v - 1, v, v + 1};
  SpreadReport r;
  auto s = spreadLift(lift.value(), o, &r);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_GT(r.moves, 0);
  ASSERT_EQ(s->vertices.size(), c.size());
  for (std::size_t w = 0; w < c.size(); ++w) {
    if (w + 1 < v || w > v + 1) {
      EXPECT_EQ(s->vertices[w], c[w]) << w;
    }
  }
  // The corners it measures (those its vertices move) are no sharper than before, and
  // the sharpest of them is opened.
  double sharpestBefore = 180, sharpestAfter = 180;
  for (std::size_t w = v - 2; w <= v + 2; ++w) {
    if (w < 1 || w + 1 >= c.size()) continue;
    sharpestBefore = std::min(sharpestBefore, cornerDeg(c, w));
    sharpestAfter = std::min(sharpestAfter, cornerDeg(s->vertices, w));
  }
  EXPECT_EQ(sharpestBefore, before);
  EXPECT_GT(sharpestAfter, before + 1);
  EXPECT_GT(cornerDeg(s->vertices, v), before);
  // Its least distance to the rest of the string is no smaller.
  auto nearest = [](const std::vector<Eigen::Vector3d>& ch, std::size_t lo, std::size_t hi) {
    double m = std::numeric_limits<double>::infinity();
    for (std::size_t i = lo; i <= hi && i + 1 < ch.size(); ++i)
      for (std::size_t j = 0; j + 1 < ch.size(); ++j)
        if (j + 1 < i || j > i + 1) m = std::min(m, segmentSegmentDistance(ch[i], ch[i + 1], ch[j], ch[j + 1]));
    return m;
  };
  EXPECT_GE(nearest(s->vertices, v - 2, v + 1), nearest(c, v - 2, v + 1) * (1 - 1e-9));
  expectCertified(s.value());
}
