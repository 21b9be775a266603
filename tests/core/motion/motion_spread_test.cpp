#include "core/motion/motion_spread.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "core/codes/catalog.hpp"
#include "core/diagram/certificate.hpp"
#include "core/diagram/layout_paper.hpp"
#include "core/diagram/lift.hpp"
#include "core/diagram/polyline_geometry.hpp"
#include "core/weave/weaving.hpp"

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
