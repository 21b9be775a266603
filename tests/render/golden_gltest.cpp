// Golden frames of hand-made scenes (they do not depend on any layout algorithm), compared
// with the layered tolerance of render/golden.hpp. A missing golden fails and writes a
// candidate; KNOT_UPDATE_GOLDENS=missing|all writes into tests/golden/render/ (never in CI).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "render/golden.hpp"
#include "render/renderer.hpp"
#include "render/views.hpp"
#include "gl_support.hpp"
#include "golden_check.hpp"
#include "test_scenes.hpp"

namespace knot::render {
namespace {

void checkGolden(const std::string& name, const Image& actual) {
  knot::test::checkGoldenImage("render", name, actual,
                               std::string("GoldenGLTest.") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
}

ViewOptions small(int w, int h) {
  ViewOptions o;
  o.width = w;
  o.height = h;
  return o;
}

TEST(GoldenGLTest, OverhandDiagramWithCellsAndLabels) {
  ViewOptions o = small(640, 400);
  o.diagramStyle.cellLabels = true;
  const core::Diagram d = test::overhandDiagram(15);
  auto img = renderView(test::sharedRenderer(), View::Diagram, d, nullptr, o);
  ASSERT_TRUE(img.ok()) << img.error().message;
  checkGolden("overhand_diagram", img.value());
}

TEST(GoldenGLTest, OverhandLiftWithFingertips) {
  ViewOptions o = small(640, 400);
  const core::Diagram d = test::overhandDiagram(15);
  const core::Lift l = test::simpleLift(d, 0.5);
  auto img = renderView(test::sharedRenderer(), View::Lift, d, &l, o);
  ASSERT_TRUE(img.ok()) << img.error().message;
  checkGolden("overhand_lift", img.value());
}

TEST(GoldenGLTest, OverhandTopViewWithDiagramBeneath) {
  ViewOptions o = small(480, 360);
  o.diagramStyle.highlightExterior = true;
  o.background = Color::hex(0xf4f1ea);
  const core::Diagram d = test::overhandDiagram(15);
  const core::Lift l = test::simpleLift(d, 0.5);
  auto img = renderView(test::sharedRenderer(), View::Top, d, &l, o);
  ASSERT_TRUE(img.ok()) << img.error().message;
  checkGolden("overhand_top", img.value());
}

TEST(GoldenGLTest, OrbitingChangesTheFrameBeyondTolerance) {
  // The tolerance must catch a real change: a 3 degree orbit is not "within tolerance".
  ViewOptions o = small(640, 400);
  const core::Diagram d = test::overhandDiagram(15);
  const core::Lift l = test::simpleLift(d, 0.5);
  auto a = renderView(test::sharedRenderer(), View::Lift, d, &l, o);
  o.azimuthDeg += 3;
  auto b = renderView(test::sharedRenderer(), View::Lift, d, &l, o);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_FALSE(compareImages(b.value(), a.value()).withinTolerance);
}

TEST(GoldenGLTest, RemovingAntiAliasingFailsTheComparison) {
  ViewOptions o = small(640, 400);
  const core::Diagram d = test::overhandDiagram(15);
  const core::Lift l = test::simpleLift(d, 0.5);
  auto a = renderView(test::sharedRenderer(), View::Lift, d, &l, o);
  o.samples = 1;
  auto b = renderView(test::sharedRenderer(), View::Lift, d, &l, o);
  ASSERT_TRUE(a.ok() && b.ok());
  const GoldenComparison c = compareImages(b.value(), a.value());
  EXPECT_FALSE(c.withinTolerance) << c.summary;
}

}  // namespace
}  // namespace knot::render
