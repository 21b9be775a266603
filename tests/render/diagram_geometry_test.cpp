#include "render/diagram_geometry.hpp"

#include <gtest/gtest.h>

#include "test_scenes.hpp"

namespace knot::render {
namespace {

TEST(DiagramGeometryTest, OverhandHasThreeInteriorCellsNamedAlongTheString) {
  const core::Diagram d = test::overhandDiagram();
  ASSERT_EQ(d.code.toString(), "1+ 2- 3+ 1- 2+ 3-");
  const DiagramDrawing dd = drawDiagram(d, DiagramStyle{});
  // Lemma 2 (paper §2.2): a diagram with k crossings has k interior cells.
  ASSERT_EQ(dd.cells.size(), 3u);
  EXPECT_EQ(dd.cells[0].name, "A");
  EXPECT_EQ(dd.cells[2].name, "C");
  for (const CellMark& c : dd.cells) EXPECT_GT(c.area, 0);
}

TEST(DiagramGeometryTest, EveryUnderPassLiesInAGap) {
  const core::Diagram d = test::overhandDiagram();
  const DiagramDrawing dd = drawDiagram(d, DiagramStyle{});
  double total = 0;
  for (std::size_t i = 1; i < d.vertices.size(); ++i) total += (d.vertices[i] - d.vertices[i - 1]).norm();
  for (std::size_t i = 0; i < d.code.size(); ++i) {
    double s = 0;
    for (std::size_t v = 1; v <= d.passes[i].segment; ++v) s += (d.vertices[v] - d.vertices[v - 1]).norm();
    const double share = s / total;
    bool covered = false;
    for (const StrokeRun& r : dd.runs) covered = covered || (r.along.front() <= share && share <= r.along.back());
    EXPECT_EQ(covered, d.code[i].over) << "pass " << i;
  }
  // Three gaps split the string into four visible stretches; the three over passes split
  // those once more.
  EXPECT_EQ(dd.runs.size(), 7u);
}

TEST(DiagramGeometryTest, GapsAreAtLeastTheOverStrokePlusClearance) {
  const core::Diagram d = test::overhandDiagram();
  DiagramStyle st;
  st.strokeWidth = 0.05;
  st.gapMargin = 1.0;
  const DiagramDrawing dd = drawDiagram(d, st);
  double total = 0;
  std::vector<double> cum{0};
  for (std::size_t i = 1; i < d.vertices.size(); ++i) cum.push_back(total += (d.vertices[i] - d.vertices[i - 1]).norm());
  for (std::size_t i = 0; i < d.code.size(); ++i) {
    if (d.code[i].over) continue;
    const double s = cum[d.passes[i].segment];
    double nearest = 1e300;
    for (const StrokeRun& r : dd.runs)
      for (double a : {r.along.front(), r.along.back()}) nearest = std::min(nearest, std::abs(a * total - s));
    // Half a gap is at least (1/2 + margin) stroke widths along the string.
    EXPECT_GE(nearest, 1.5 * st.strokeWidth - 1e-9) << "pass " << i;
    EXPECT_LT(nearest, 6 * st.strokeWidth) << "pass " << i;
  }
}

TEST(DiagramGeometryTest, AllTrefoilCrossingsAreExterior) {
  DiagramStyle st;
  st.highlightExterior = true;
  const DiagramDrawing dd = drawDiagram(test::overhandDiagram(), st);
  ASSERT_EQ(dd.crossings.size(), 3u);
  for (const CrossingMark& c : dd.crossings) EXPECT_TRUE(c.exterior) << c.label;
  // Arcs 1 … 5 join the six passes; the outer lobes (2 and 4's arcs) touch the exterior.
  EXPECT_FALSE(dd.exteriorArcs.empty());
  bool anyHighlighted = false;
  for (const StrokeRun& r : dd.runs) anyHighlighted = anyHighlighted || r.exterior;
  EXPECT_TRUE(anyHighlighted);
}

TEST(DiagramGeometryTest, LabelsPointIntoFreeSpace) {
  const core::Diagram d = test::overhandDiagram();
  const DiagramDrawing dd = drawDiagram(d, DiagramStyle{});
  for (const CrossingMark& c : dd.crossings) {
    EXPECT_NEAR(c.labelDirection.norm(), 1.0, 1e-9);
    // The label spot, one unit of stroke away, is farther from every vertex than the crossing.
    const Eigen::Vector2d spot = c.point + c.labelDirection * 0.3;
    for (const auto& v : d.vertices) {
      if ((v - c.point).norm() < 1e-9) continue;
      EXPECT_GT((spot - v).norm(), 0.05);
    }
  }
}

TEST(DiagramGeometryTest, StrokeMeshIsFlatAndCoversTheRun) {
  StrokeRun run;
  run.points = {{0, 0}, {1, 0}, {1, 1}};
  run.along = {0, 0.5, 1};
  run.roundStart = run.roundEnd = true;
  const TriMesh m = strokeMesh(run, 0.1, Color::hex(0x000000), false, {}, {});
  EXPECT_EQ(m.colors.size(), m.positions.size());
  for (const auto& p : m.positions) EXPECT_EQ(p.z(), 0.0f);
  // Two quads and three round discs.
  EXPECT_EQ(m.triangleCount(), 4u + 3u * 20u);
}

}  // namespace
}  // namespace knot::render
