// Frame assembly without GL: the draw lists of a frame, and the cache that keeps what did
// not change between frames.
#include "render/frame_assembly.hpp"

#include <gtest/gtest.h>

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

TEST(FrameAssembly, ASizeOfZeroIsAnInputError) {
  FrameAssembler a;
  auto f = a.assemble(Scene{}, Camera{}, 0, 10);
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.error().kind, core::ErrorKind::Input);
}

}  // namespace
}  // namespace knot::render
