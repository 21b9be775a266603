// Frame assembly without GL: the draw lists of a frame, and the cache that keeps what did
// not change between frames.
#include "render/frame_assembly.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "render/views.hpp"
#include "test_scenes.hpp"

namespace knot::render {
namespace {

Scene liftOf(const core::Lift& l) {
  ViewOptions o;
  return liftScene(l, o);
}

TEST(FrameAssembly, DrawListsFollowTheScene) {
  const core::Diagram d = test::overhandDiagram();
  const Scene s = liftOf(test::simpleLift(d, 0.5));
  FrameAssembler a;
  auto f = a.assemble(s, liftCamera(s, ViewOptions{}, 16.0 / 9), 320, 180);
  ASSERT_TRUE(f.ok()) << f.error().message;
  ASSERT_EQ(f->lit.size(), 2u);  // the rope, then the fingers
  EXPECT_EQ(f->lit[0].node, "rope");
  EXPECT_EQ(f->lit[1].node, "fingers");
  EXPECT_TRUE(f->flat.empty());
  EXPECT_FALSE(f->lineBatches.empty());  // the grid
  EXPECT_TRUE(f->labels.empty());
  EXPECT_EQ(f->camera.width, 320);
  EXPECT_FALSE(f->camera.orthographic);
}

TEST(FrameAssembly, AnUnchangedNodeIsNotTessellatedAgain) {
  const core::Diagram d = test::overhandDiagram();
  const core::Lift l = test::simpleLift(d, 0.5);
  const Scene s = liftOf(l);
  const Camera cam = liftCamera(s, ViewOptions{}, 16.0 / 9);
  FrameAssembler a;
  auto first = a.assemble(s, cam, 320, 180);
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(a.lastStats().built, 2u);
  EXPECT_EQ(a.lastStats().reused, 0u);
  auto again = a.assemble(s, cam, 320, 180);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(a.lastStats().built, 0u);
  EXPECT_EQ(a.lastStats().reused, 2u);
  EXPECT_EQ(again->lit[0].mesh, first->lit[0].mesh);  // the very same mesh
  // The rope moves, the fingers stay: only the rope is tessellated again.
  Scene moved = s;
  for (Node& n : moved.root.children)
    if (auto* rope = std::get_if<RopeNode>(&n.kind)) rope->points.back().x() += 0.01;
  auto third = a.assemble(moved, cam, 320, 180);
  ASSERT_TRUE(third.ok());
  EXPECT_EQ(a.lastStats().built, 1u);
  EXPECT_EQ(a.lastStats().reused, 1u);
  EXPECT_NE(third->lit[0].mesh, first->lit[0].mesh);
  EXPECT_EQ(third->lit[1].mesh, first->lit[1].mesh);
  // A cached mesh equals a fresh one.
  FrameAssembler fresh;
  auto f = fresh.assemble(moved, cam, 320, 180);
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f->lit[0].mesh->positions, third->lit[0].mesh->positions);
  EXPECT_EQ(f->lit[0].mesh->indices, third->lit[0].mesh->indices);
}

TEST(FrameAssembly, FingertipsGetFewerTrianglesWhenSmallOnScreen) {
  // The same lift in a large and a small image: its fingertips cover fewer pixels in the
  // small one and are drawn at a coarser level of detail (render/tessellate.hpp); the
  // rope's sides follow its size too.
  const core::Diagram d = test::overhandDiagram();
  const Scene s = liftOf(test::simpleLift(d, 0.5));
  const Camera cam = liftCamera(s, ViewOptions{}, 16.0 / 9);
  FrameAssembler a;
  auto fingers = [&](int w, int h) {
    auto f = a.assemble(s, cam, w, h);
    EXPECT_TRUE(f.ok());
    return f->lit.at(1).mesh->triangleCount();
  };
  const std::size_t tips = std::get<FingersNode>(s.root.children.at(1).kind).tips.size();
  ASSERT_EQ(s.root.children.at(1).name, "fingers");
  ASSERT_GT(tips, 0u);
  EXPECT_EQ(fingers(3840, 2160), 896 * tips);
  EXPECT_EQ(fingers(160, 90), 116 * tips);
  EXPECT_LT(fingers(640, 360), 896 * tips + 1);
}

TEST(FrameAssembly, TheRopesBendsGetFewerRingsWhenSmallOnScreenUnlessAToleranceIsSet) {
  // The rope's rings at its bends follow its size on screen (adaptiveRingAngle), as its
  // sides do; a rope node's own angleTolerance is kept at every size. (Its sides are fixed
  // here, so the triangle count changes with the rings alone.)
  const core::Diagram d = test::overhandDiagram();
  Scene s = liftOf(test::simpleLift(d, 0.5));
  const Camera cam = liftCamera(s, ViewOptions{}, 16.0 / 9);
  ASSERT_EQ(s.root.children.at(0).name, "rope");
  RopeNode& rope = std::get<RopeNode>(s.root.children.at(0).kind);
  rope.sides = 12;
  FrameAssembler a;
  auto ropeTriangles = [&](int w, int h) {
    auto f = a.assemble(s, cam, w, h);
    EXPECT_TRUE(f.ok());
    return f->lit.at(0).mesh->triangleCount();
  };
  const std::size_t large = ropeTriangles(3840, 2160), small = ropeTriangles(640, 360);
  EXPECT_GT(large, small);
  rope.angleTolerance = 8;
  const std::size_t fixedLarge = ropeTriangles(3840, 2160), fixedSmall = ropeTriangles(640, 360);
  EXPECT_EQ(fixedLarge, fixedSmall);
  EXPECT_GT(fixedSmall, small);
}

TEST(FrameAssembly, ADiagramsLabelsAreLaidOutInPixels) {
  const core::Diagram d = test::overhandDiagram();
  ViewOptions o;
  const Scene s = diagramScene(d, o);
  FrameAssembler a;
  auto f = a.assemble(s, diagramCamera(s, o, 640.0 / 400), 640, 400);
  ASSERT_TRUE(f.ok()) << f.error().message;
  ASSERT_EQ(f->flat.size(), 1u);
  EXPECT_EQ(f->flat[0].node, "diagram");
  ASSERT_EQ(f->labels.size(), static_cast<std::size_t>(d.code.crossingCount()));
  for (const FrameLabel& l : f->labels) {
    EXPECT_GT(l.pixel.x(), 0);
    EXPECT_LT(l.pixel.x(), 640);
    EXPECT_GT(l.pixel.y(), 0);
    EXPECT_LT(l.pixel.y(), 400);
  }
  ASSERT_EQ(f->text.size(), 1u);  // one glyph size
  EXPECT_EQ(f->text[0].pixelSize, 18);
}

TEST(FrameAssembly, ScreenLabelsStayAtTheirPixels) {
  Scene s;
  LabelsNode labels;
  labels.screen = true;
  Label l;
  l.text = "a caption";
  l.position = Eigen::Vector3d(120, 30, 0);
  labels.labels.push_back(l);
  s.root.add(makeNode("band", labels));
  FrameAssembler a;
  // Whatever the camera looks at, a screen label is where it was put.
  for (double az : {-60.0, 10.0}) {
    Camera cam;
    cam.azimuthDeg = az;
    auto f = a.assemble(s, cam, 240, 60);
    ASSERT_TRUE(f.ok()) << f.error().message;
    ASSERT_EQ(f->labels.size(), 1u);
    EXPECT_DOUBLE_EQ(f->labels[0].pixel.x(), 120);
    EXPECT_DOUBLE_EQ(f->labels[0].pixel.y(), 30);
  }
}

// A lift scene with the depth cues asked for.
Scene liftWith(bool shadows, bool outline) {
  ViewOptions o;
  o.shadows = shadows;
  o.outline = outline;
  return liftScene(test::simpleLift(test::overhandDiagram(), 0.5), o);
}

TEST(FrameAssembly, TheShadowMapHoldsEveryLitMeshAndTheGround) {
  const Scene s = liftWith(true, false);
  const Camera cam = liftCamera(s, ViewOptions{}, 16.0 / 9);
  FrameAssembler a;
  auto f = a.assemble(s, cam, 640, 360);
  ASSERT_TRUE(f.ok()) << f.error().message;
  ASSERT_TRUE(f->shadow.has_value());
  ASSERT_TRUE(f->ground.has_value());
  const ShadowSetup& sh = *f->shadow;
  // The light comes from at least 55 degrees above the ground.
  EXPECT_GE(sh.toLight.z(), std::sin(55.0 * M_PI / 180) - 1e-9);
  EXPECT_NEAR(sh.toLight.norm(), 1, 1e-12);
  // Every vertex of every lit mesh is inside the light's view, away from its edge.
  for (const DrawMesh& dm : f->lit)
    for (const Eigen::Vector3f& p : dm.mesh->positions) {
      const Eigen::Vector4d c = sh.lightViewProj * (dm.model * p.cast<double>()).homogeneous();
      EXPECT_LT(std::abs(c.x()), 1.0);
      EXPECT_LT(std::abs(c.y()), 1.0);
      EXPECT_LT(std::abs(c.z()), 1.0);
    }
  // The ground (the grid's plane) lies inside the depth range, behind the meshes.
  const GroundPlane& g = *f->ground;
  const Eigen::Vector4d c = sh.lightViewProj * Eigen::Vector3d(g.center.x(), g.center.y(), g.z).homogeneous();
  EXPECT_LT(std::abs(c.z()), 1.0);
  // The ground is drawn only where shadows can fall: inside its square, over the
  // casters' own footprint and where the light casts them.
  ASSERT_FALSE(g.area.isEmpty());
  const Eigen::AlignedBox2d square(g.center - Eigen::Vector2d::Constant(g.halfExtent),
                                   g.center + Eigen::Vector2d::Constant(g.halfExtent));
  EXPECT_TRUE(square.contains(g.area));
  EXPECT_LT(g.area.volume(), square.volume());
  for (const DrawMesh& dm : f->lit)
    for (const Eigen::Vector3f& p : dm.mesh->positions) {
      const Eigen::Vector3d w = dm.model * p.cast<double>();
      const Eigen::Vector3d cast = w - sh.toLight * (w.z() - g.z) / sh.toLight.z();
      EXPECT_TRUE(g.area.contains(Eigen::Vector2d(w.head<2>())));
      EXPECT_TRUE(g.area.contains(Eigen::Vector2d(cast.head<2>())) || !square.contains(Eigen::Vector2d(cast.head<2>())));
    }
  EXPECT_EQ(sh.size, 1024);  // the lift fills the picture: 1.6 × 640 to a power of two
  EXPECT_GT(sh.contactRange, 0);
  // The map is square: its texel covers the same distance across and along.
  EXPECT_NEAR(sh.texelWorld * sh.size, (2 / sh.lightViewProj.block<1, 3>(0, 0).norm()), 1e-9);
}

TEST(FrameAssembly, TheGroundsShadowsAreShadedCoarserOnlyWhereTheRopeIsWideOnScreen) {
  // The same lift at three sizes: the ground's shadow layer is at half the resolution
  // where the rope's radius covers kGroundLayerRopePixels or more, else at every pixel.
  const Scene s = liftWith(true, false);
  const Camera cam = liftCamera(s, ViewOptions{}, 16.0 / 9);
  FrameAssembler a;
  int coarse = 0, fine = 0;
  for (auto [w, h] : {std::pair{160, 90}, {640, 360}, {1280, 720}}) {
    auto f = a.assemble(s, cam, w, h);
    ASSERT_TRUE(f.ok()) << f.error().message;
    ASSERT_TRUE(f->ground.has_value());
    const double ropePixels = f->shadow->contactRange / 6 * f->camera.ppu;  // 6 rope radii
    EXPECT_EQ(f->ground->layerScale, ropePixels >= kGroundLayerRopePixels ? 2 : 1) << w << "x" << h;
    (f->ground->layerScale == 2 ? coarse : fine) += 1;
  }
  EXPECT_GE(coarse, 1);  // 1280x720
  EXPECT_GE(fine, 1);    // 160x90
}

TEST(FrameAssembly, TheShadowMapHasTheTexelsTheCastersCoverOnScreen) {
  // The same lift from ever further away: its map shrinks with what it covers on screen,
  // in steps of kShadowMapStep, from the image's bound down to 512, and never grows.
  const Scene s = liftWith(true, false);
  const Camera near = liftCamera(s, ViewOptions{}, 16.0 / 9);
  FrameAssembler a;
  int last = 1 << 30;
  std::vector<int> sizes;
  for (double away : {1.0, 2.0, 4.0, 8.0}) {
    Camera cam = near;
    cam.distance *= away;
    auto f = a.assemble(s, cam, 1280, 720);
    ASSERT_TRUE(f.ok()) << f.error().message;
    ASSERT_TRUE(f->shadow.has_value());
    const int size = f->shadow->size;
    EXPECT_LE(size, 2048);  // 1.6 × 1280 to a power of two
    EXPECT_GE(size, 512);
    EXPECT_TRUE(size % kShadowMapStep == 0) << size;
    EXPECT_LE(size, last) << "camera distance × " << away;
    // Each texel is at most 1 / kShadowTexelsPerPixel of a pixel at the target, unless
    // the map is at a bound.
    if (size > 512 && size < 2048) {
      EXPECT_LE(f->shadow->texelWorld * f->camera.ppu, 1 / kShadowTexelsPerPixel + 1e-9) << away;
    }
    last = size;
    sizes.push_back(size);
  }
  EXPECT_EQ(sizes.front(), 2048);
  EXPECT_LT(sizes.back(), sizes.front());
  EXPECT_TRUE(std::any_of(sizes.begin(), sizes.end(), [](int n) { return n > 512 && n < 2048; }));
}

TEST(FrameAssembly, DepthCuesOnlyWhenAsked) {
  const Camera cam = liftCamera(liftWith(false, false), ViewOptions{}, 16.0 / 9);
  FrameAssembler a;
  auto plain = a.assemble(liftWith(false, false), cam, 320, 180);
  ASSERT_TRUE(plain.ok());
  EXPECT_FALSE(plain->shadow.has_value());
  EXPECT_FALSE(plain->effects.outline);
  for (const DrawMesh& dm : plain->lit) EXPECT_FALSE(dm.outline);
  auto cued = a.assemble(liftWith(true, true), cam, 320, 180);
  ASSERT_TRUE(cued.ok());
  EXPECT_TRUE(cued->shadow.has_value());
  // The outline goes round the rope, not the fingers.
  ASSERT_EQ(cued->lit.size(), 2u);
  EXPECT_TRUE(cued->lit[0].outline);
  EXPECT_FALSE(cued->lit[1].outline);
  // A diagram alone has nothing lit, so no shadow map.
  ViewOptions o;
  Scene d = diagramScene(test::overhandDiagram(), o);
  d.effects.shadows = true;
  auto flat = a.assemble(d, diagramCamera(d, o, 2.0), 320, 160);
  ASSERT_TRUE(flat.ok());
  EXPECT_FALSE(flat->shadow.has_value());
}

TEST(FrameAssembly, ASizeOfZeroIsAnInputError) {
  FrameAssembler a;
  auto f = a.assemble(Scene{}, Camera{}, 0, 10);
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.error().kind, core::ErrorKind::Input);
}

}  // namespace
}  // namespace knot::render
