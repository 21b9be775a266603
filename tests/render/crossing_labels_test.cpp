#include "render/crossing_labels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/codes/catalog.hpp"
#include "core/diagram/layout_balanced.hpp"
#include "render/frame_assembly.hpp"
#include "render/views.hpp"
#include "support/random_knots.hpp"
#include "test_scenes.hpp"

namespace knot::render {
namespace {

using Eigen::Vector2d;

// Distance from p to the box (centre c, half size h).
double boxDistance(const Vector2d& p, const Vector2d& c, const Vector2d& h) {
  return ((p - c).cwiseAbs() - h).cwiseMax(0.0).norm();
}

// The smallest distance from a label box to the string, sampling each segment densely
// (an upper bound on the true distance, by at most half a sample step).
double stringDistance(const std::vector<Vector2d>& v, const Vector2d& c, const Vector2d& h, double step) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    const int n = std::max(2, static_cast<int>((v[i + 1] - v[i]).norm() / step) + 1);
    for (int j = 0; j <= n; ++j)
      best = std::min(best, boxDistance(v[i] + (v[i + 1] - v[i]) * (double(j) / n), c, h));
  }
  return best;
}

// Label sizes as a 600-pixel render of the diagram gives them (18-pixel labels).
LabelBoxSize sizeFor(const core::Diagram& d) {
  double diameter = 0;
  for (const auto& a : d.vertices)
    for (const auto& b : d.vertices) diameter = std::max(diameter, (a - b).norm());
  const double unitsPerPx = diameter / 540.0;
  return {0.32 * 18 * unitsPerPx, 0.37 * 18 * unitsPerPx, 2.7 * unitsPerPx};
}

TEST(CrossingLabelsTest, NoLabelTouchesTheStringOnAnyCatalogKnot) {
  // Reviewed by eye (docs/diagrams.md): numbers placed at a fixed offset along the widest
  // free angle sat on the strokes of narrow wedges (7_3's twists, the double coin's 2 and 8).
  for (const core::CatalogEntry& entry : core::builtinCatalog()) {
    SCOPED_TRACE(entry.name);
    auto k = core::resolveKnot(entry.name);
    ASSERT_TRUE(k.ok()) << k.error().message;
    auto d = core::layoutBalanced(k->code.open);
    ASSERT_TRUE(d.ok()) << d.error().message;
    const DiagramDrawing dd = drawDiagram(d.value(), DiagramStyle{});
    const LabelBoxSize size = sizeFor(d.value());
    const std::vector<Vector2d> at = placeCrossingLabels(dd, d->vertices, size);
    ASSERT_EQ(at.size(), dd.crossings.size());
    std::vector<Vector2d> halves;
    for (std::size_t i = 0; i < at.size(); ++i) {
      const CrossingMark& m = dd.crossings[i];
      const Vector2d half(size.digitHalfWidth * double(std::to_string(m.label).size()), size.halfHeight);
      halves.push_back(half);
      EXPECT_GE(stringDistance(d->vertices, at[i], half, size.halfHeight / 20) - dd.strokeWidth / 2,
                size.margin * 0.99)
          << "label " << m.label;
      // Beside its own crossing: nearer to it than to any other, and within a few sizes.
      for (const CrossingMark& o : dd.crossings) {
        if (o.label == m.label) continue;
        EXPECT_LT((at[i] - m.point).norm(), (at[i] - o.point).norm()) << "label " << m.label;
      }
      EXPECT_LT((at[i] - m.point).norm(), 8 * size.halfHeight + dd.strokeWidth) << "label " << m.label;
    }
    // No two labels overlap.
    for (std::size_t i = 0; i < at.size(); ++i)
      for (std::size_t j = i + 1; j < at.size(); ++j)
        EXPECT_GT(((at[i] - at[j]).cwiseAbs() - halves[i] - halves[j]).maxCoeff(), 0.0)
            << dd.crossings[i].label << " and " << dd.crossings[j].label;
  }
}

TEST(CrossingLabelsTest, LabelsKeepClearOfBoxesToAvoid) {
  const core::Diagram d = test::overhandDiagram();
  DiagramStyle st;
  st.cellLabels = true;
  const DiagramDrawing dd = drawDiagram(d, st);
  const LabelBoxSize size = sizeFor(d);
  std::vector<std::pair<Vector2d, Vector2d>> avoid;
  for (const CellMark& c : dd.cells)
    avoid.push_back({c.labelPoint, Vector2d(size.halfHeight, size.halfHeight)});
  const std::vector<Vector2d> at = placeCrossingLabels(dd, d.vertices, size, avoid);
  ASSERT_EQ(at.size(), 3u);
  const Vector2d half(size.digitHalfWidth, size.halfHeight);
  for (const Vector2d& p : at)
    for (const auto& [c, h] : avoid) EXPECT_GT(((p - c).cwiseAbs() - half - h).maxCoeff(), 0.0);
}

TEST(CrossingLabelsTest, LabelsStayInTheFrame) {
  // Reviewed by eye (docs/weaving.md): in a 240x160 thumbnail of 4_1 aligned, the number of
  // the topmost crossing went above the image. A frame that cuts off the highest label
  // (half a label height below its top) moves it, and no label is left outside.
  const core::Diagram d = test::overhandDiagram();
  const DiagramDrawing dd = drawDiagram(d, DiagramStyle{});
  const LabelBoxSize size = sizeFor(d);
  const std::vector<Vector2d> free = placeCrossingLabels(dd, d.vertices, size);
  double highest = -1e300;
  for (const Vector2d& p : free) highest = std::max(highest, p.y() + size.halfHeight);
  const double limit = highest - size.halfHeight;
  const LabelFrameTest inFrame = [&](const Vector2d& c, const Vector2d& half) { return c.y() + half.y() <= limit; };
  const std::vector<Vector2d> at = placeCrossingLabels(dd, d.vertices, size, {}, inFrame);
  ASSERT_EQ(at.size(), dd.crossings.size());
  for (std::size_t i = 0; i < at.size(); ++i)
    EXPECT_LE(at[i].y() + size.halfHeight, limit + 1e-12) << "label " << dd.crossings[i].label;
}

TEST(CrossingLabelsTest, NoTwoLabelsOverlapOnCrowdedRandomCodes) {
  // Reviewed by eye: in 640x360 pictures of 30-crossing random walks (`render CODE --view
  // both`), where no spot beside a crossing was clear, its number took the spot with the
  // most room even when that lay on another number ("14" on "15"). A number over a stroke
  // stays readable; two numbers on each other do not. The diagram as that picture draws
  // it: its half, 320x360, with 18-pixel labels. (The old rule: 28 pairs, in 14 of the 18.)
  for (const test::SweepCase& c : test::sweepCases({20, 30}, 3)) {
    SCOPED_TRACE(c.label());
    const test::RandomKnot k = test::randomKnot(c);
    auto d = core::layoutBalanced(k.code);
    ASSERT_TRUE(d.ok()) << d.error().message;
    ViewOptions o;
    o.width = 320;
    o.height = 360;
    const Scene s = diagramScene(d.value(), o);
    FrameAssembler a;
    auto f = a.assemble(s, diagramCamera(s, o, 320.0 / 360), 320, 360);
    ASSERT_TRUE(f.ok()) << f.error().message;
    ASSERT_EQ(f->labels.size(), static_cast<std::size_t>(d->code.crossingCount()));
    // Label boxes in pixels (DejaVu Sans digits: 0.64 em wide, 0.73 em tall).
    auto half = [](const FrameLabel& l) {
      return Vector2d(0.32 * l.pixelSize * double(l.text.size()), 0.37 * l.pixelSize);
    };
    for (std::size_t i = 0; i < f->labels.size(); ++i)
      for (std::size_t j = i + 1; j < f->labels.size(); ++j)
        EXPECT_GT(((f->labels[i].pixel - f->labels[j].pixel).cwiseAbs() - half(f->labels[i]) - half(f->labels[j]))
                      .maxCoeff(),
                  0.0)
            << f->labels[i].text << " and " << f->labels[j].text;
  }
}

}  // namespace
}  // namespace knot::render
