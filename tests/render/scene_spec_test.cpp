// The scene spec: what each view's scene holds for a spec and a pipeline result, without
// GL, and the ViewOptions a spec gives.
#include "render/scene_spec.hpp"

#include <gtest/gtest.h>

namespace knot::render {
namespace {

const core::BuildResult& built(bool aligned = false) {
  static const core::BuildResult plain = [] {
    core::BuildSpec s;
    s.knot.text = "double-coin-paper";
    return core::build(s).value();
  }();
  static const core::BuildResult withAlign = [] {
    core::BuildSpec s;
    s.knot.text = "double-coin-paper";
    s.align = core::AlignSpec{0, true};
    return core::build(s).value();
  }();
  return aligned ? withAlign : plain;
}

std::vector<std::string> names(const Scene& s) {
  std::vector<std::string> out;
  for (const Node& n : s.root.children) out.push_back(n.name + (n.visible ? "" : " (hidden)"));
  return out;
}

TEST(SceneSpec, TheLiftViewHoldsRopeFingersAndGrid) {
  SceneSpec spec;
  EXPECT_EQ(names(buildScene({built(), std::nullopt}, spec, View::Lift)),
            (std::vector<std::string>{"rope", "fingers", "grid"}));
  spec.parts[ScenePart::Fingers] = false;
  spec.parts[ScenePart::Grid] = false;
  spec.parts[ScenePart::Axes] = true;
  spec.parts[ScenePart::Diagram] = true;
  EXPECT_EQ(names(buildScene({built(), std::nullopt}, spec, View::Lift)),
            (std::vector<std::string>{"rope", "axes", "diagram"}));
  spec.parts[ScenePart::Rope] = false;
  EXPECT_EQ(names(buildScene({built(), std::nullopt}, spec, View::Lift)).front(), "rope (hidden)");
}

TEST(SceneSpec, TheTopViewShowsTheDiagramBeneathAndNoFingers) {
  SceneSpec spec;
  spec.view = View::Top;
  EXPECT_EQ(names(buildScene({built(), std::nullopt}, spec, View::Top)), (std::vector<std::string>{"rope", "diagram"}));
  const Scene s = buildScene({built(), std::nullopt}, spec, View::Top);
  const Camera c = sceneCamera(s, spec, View::Top, 1.0);
  EXPECT_EQ(c.projection, Projection::Orthographic);
  EXPECT_DOUBLE_EQ(c.elevationDeg, 90);
}

TEST(SceneSpec, TheDragLineOfAnAlignedDiagramInBothViews) {
  SceneSpec spec;
  spec.parts[ScenePart::DragLine] = true;
  EXPECT_EQ(names(buildScene({built(), std::nullopt}, spec, View::Diagram)), (std::vector<std::string>{"diagram"}));
  const Scene d = buildScene({built(true), std::nullopt}, spec, View::Diagram);
  ASSERT_EQ(names(d), (std::vector<std::string>{"diagram", "dragline"}));
  // One ring round each aligned crossing (5, 8, 3, 7, 1), and the labels keep clear of them.
  EXPECT_EQ(d.root.children[1].children[1].children.size(), 5u);
  EXPECT_FALSE(std::get<DiagramNode>(d.root.children[0].kind).style.labelAvoid.empty());
  const Scene l = buildScene({built(true), std::nullopt}, spec, View::Lift);
  EXPECT_EQ(names(l).back(), "dragline");
}

TEST(SceneSpec, StyleAndCameraBecomeViewOptions) {
  SceneSpec spec;
  spec.style.apply([] {
    SceneStyle s;
    s.rope = Color::hex(0x2a6fdb);
    s.labelSize = 24;
    s.heightScale = 1;
    return s;
  }());
  spec.camera.azimuth = 30;
  spec.camera.projection = Projection::Orthographic;
  const ViewOptions o = spec.viewOptions(false);
  ASSERT_TRUE(o.ropeColor);
  EXPECT_EQ(*o.ropeColor, Color::hex(0x2a6fdb));
  EXPECT_FALSE(o.ropeGradient);  // a plain rope colour turns the gradient off
  EXPECT_FALSE(o.diagramStyle.gradient);
  EXPECT_FLOAT_EQ(o.diagramStyle.labelPixelSize, 24);
  EXPECT_DOUBLE_EQ(o.heightScale, 1);
  EXPECT_DOUBLE_EQ(o.azimuthDeg, 30);
  EXPECT_EQ(o.projection, Projection::Orthographic);
  EXPECT_EQ(o.width, 1280);
  EXPECT_EQ(o.height, 720);
}

TEST(SceneSpec, AConstructionStepIsDrawnByTheDiagramViewOnly) {
  core::BuildSpec s;
  s.knot.text = "double-coin-paper";
  s.layout.method = core::LayoutMethod::Paper;
  s.layout.keepTrace = true;
  const core::BuildResult b = core::build(s).value();
  SceneSpec spec;
  spec.view = View::Diagram;
  const Scene step = buildScene({b, ConstructionStep::Exterior}, spec, View::Diagram);
  EXPECT_NE(names(step), (std::vector<std::string>{"diagram"}));  // the construction's figure
  EXPECT_FALSE(step.root.children.empty());
}

}  // namespace
}  // namespace knot::render
