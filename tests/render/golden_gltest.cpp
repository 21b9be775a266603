// Golden frames of hand-made scenes (they do not depend on any layout algorithm), compared
// with the layered tolerance of render/golden.hpp. A missing golden fails and writes a
// candidate; KNOT_UPDATE_GOLDENS=missing|all writes into tests/golden/render/ (never in CI).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "render/golden.hpp"
#include "render/renderer.hpp"
#include "render/scene_spec.hpp"
#include "gl_support.hpp"
#include "golden_check.hpp"
#include "test_scenes.hpp"

namespace knot::render {
namespace {

void checkGolden(const std::string& name, const Image& actual) {
  knot::test::checkGoldenImage("render", name, actual,
                               std::string("GoldenGLTest.") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
}

SceneSpec small(int w, int h, View view) {
  SceneSpec o;
  o.width = w;
  o.height = h;
  o.view = view;
  return o;
}

core::Result<Image> draw(const SceneSpec& spec, const core::Diagram& d, const core::Lift& l) {
  const core::BuildResult b = test::built(d, l);
  return renderScene(test::sharedRenderer(), {b, std::nullopt}, spec);
}

TEST(GoldenGLTest, OverhandDiagramWithCellsAndLabels) {
  SceneSpec o = small(640, 400, View::Diagram);
  o.parts[ScenePart::Cells] = true;
  const core::Diagram d = test::overhandDiagram(15);
  auto img = draw(o, d, test::simpleLift(d, 0.5));
  ASSERT_TRUE(img.ok()) << img.error().message;
  checkGolden("overhand_diagram", img.value());
}

TEST(GoldenGLTest, OverhandLiftWithFingertips) {
  SceneSpec o = small(640, 400, View::Lift);
  const core::Diagram d = test::overhandDiagram(15);
  const core::Lift l = test::simpleLift(d, 0.5);
  auto img = draw(o, d, l);
  ASSERT_TRUE(img.ok()) << img.error().message;
  checkGolden("overhand_lift", img.value());
}

TEST(GoldenGLTest, OverhandTopViewWithDiagramBeneath) {
  SceneSpec o = small(480, 360, View::Top);
  o.parts[ScenePart::Exterior] = true;
  o.style.background = Color::hex(0xf4f1ea);
  const core::Diagram d = test::overhandDiagram(15);
  const core::Lift l = test::simpleLift(d, 0.5);
  auto img = draw(o, d, l);
  ASSERT_TRUE(img.ok()) << img.error().message;
  checkGolden("overhand_top", img.value());
}

TEST(GoldenGLTest, OrbitingChangesTheFrameBeyondTolerance) {
  // The tolerance must catch a real change: a 3 degree orbit is not "within tolerance".
  SceneSpec o = small(640, 400, View::Lift);
  const core::Diagram d = test::overhandDiagram(15);
  const core::Lift l = test::simpleLift(d, 0.5);
  auto a = draw(o, d, l);
  o.camera.azimuth = -60 + 3;
  auto b = draw(o, d, l);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_FALSE(compareImages(b.value(), a.value()).withinTolerance);
}

TEST(GoldenGLTest, RemovingAntiAliasingFailsTheComparison) {
  SceneSpec o = small(640, 400, View::Lift);
  const core::Diagram d = test::overhandDiagram(15);
  const core::Lift l = test::simpleLift(d, 0.5);
  auto a = draw(o, d, l);
  o.samples = 1;
  auto b = draw(o, d, l);
  ASSERT_TRUE(a.ok() && b.ok());
  const GoldenComparison c = compareImages(b.value(), a.value());
  EXPECT_FALSE(c.withinTolerance) << c.summary;
}

}  // namespace
}  // namespace knot::render
