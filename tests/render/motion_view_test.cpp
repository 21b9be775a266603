// The scene of a tying motion's frame (no GL): rope at the motion's radius, holding and
// released fingers, fixtures, a grid fixed for the whole motion, and a stage that keeps
// the knot in view while the long straight string runs out of it.
#include <gtest/gtest.h>

#include "render/motion_view.hpp"

#include <algorithm>
#include <cmath>

#include "core/pipeline/pipeline.hpp"
#include "render/camera.hpp"
#include "render/tessellate.hpp"

namespace knot::render {
namespace {

using Eigen::Vector3d;

// A string fed from far along +x (its end at x = 20) into a small loop near the origin, with
// a post and one finger that grips at the end of the motion.
core::Motion feed() {
  core::Motion m;
  m.ropeRadius = 0.02;
  core::MotionPhase p;
  p.duration = 2;
  p.state = [](double s) {
    core::MotionState st;
    const double tail = 20 - 19 * s;  // the string's far end, pulled in to x = 1
    st.chain = {Vector3d(tail, 0, 0), Vector3d(0, 0, 0), Vector3d(0, s, 0), Vector3d(-s, s, 0),
                Vector3d(-s, 0, 0.1)};
    st.fingers = {{0, Vector3d(0, 0, 0), s > 0.5}};
    st.fixtures = {{core::Fixture::Kind::Post, Vector3d(0.5, 0.5, -0.2), Vector3d(0.5, 0.5, 0.3), 0.03}};
    return st;
  };
  m.phases.push_back(p);
  return m;
}

const Node* child(const Scene& s, const std::string& name) {
  for (const Node& n : s.root.children)
    if (n.name == name) return &n;
  return nullptr;
}

TEST(MotionView, StageKeepsTheKnotAndDropsTheFarString) {
  const core::Motion m = feed();
  const MotionStage stage = motionStage(m);
  EXPECT_DOUBLE_EQ(stage.ropeRadius, 0.02);
  // The final loop, the post and the finger are in; the far string of the start is not.
  EXPECT_TRUE(stage.bounds.contains(Vector3d(-1, 1, 0)));
  EXPECT_TRUE(stage.bounds.contains(Vector3d(0.5, 0.5, 0.3)));
  EXPECT_LT(stage.bounds.max().x(), 3.0);
}

TEST(MotionView, FingersHoldOrWaitAndFixturesShow) {
  const core::Motion m = feed();
  const MotionStage stage = motionStage(m);
  ViewOptions view;
  const Scene early = motionScene(m.at(0.2), stage, view);
  const Scene late = motionScene(m.at(2), stage, view);
  // Before the grip the finger waits above the string in grey; then it presses on it.
  ASSERT_NE(child(early, "fingers-released"), nullptr);
  EXPECT_EQ(child(early, "fingers"), nullptr);
  ASSERT_NE(child(late, "fingers"), nullptr);
  const auto& held = std::get<FingersNode>(child(late, "fingers")->kind);
  ASSERT_EQ(held.tips.size(), 1u);
  // On the rope's surface: one radius along the finger from a point of the tube's centre
  // line, which rounds the corner at the grip (0, 0, 0) with a short fillet.
  TubeOptions tube;
  tube.radius = 0.02;
  const CenterLine line = tubeCenterLine(m.at(2).chain, tube);
  const Vector3d grip = held.tips[0] - 0.02 * held.directions[0].normalized();
  double fromLine = 1e300;
  for (std::size_t i = 0; i + 1 < line.points.size(); ++i) {
    const Vector3d a = line.points[i], d = line.points[i + 1] - a;
    const double u = std::clamp((grip - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    fromLine = std::min(fromLine, (grip - (a + u * d)).norm());
  }
  EXPECT_NEAR(fromLine, 0.0, 1e-9);
  EXPECT_LT((held.tips[0] - Vector3d(0, 0, 0)).norm(), 2 * 0.02);
  const auto& waiting = std::get<FingersNode>(child(early, "fingers-released")->kind);
  EXPECT_NEAR((waiting.tips[0] - Vector3d(0, 0, 0)).norm(), 4 * 0.02, 1e-12);
  // The rope is drawn at the radius the certificate used.
  const auto& rope = std::get<RopeNode>(child(late, "rope")->kind);
  EXPECT_DOUBLE_EQ(rope.radius, 0.02);
  EXPECT_EQ(rope.points.size(), 5u);
  // A vertical post is a post.
  const auto& fx = std::get<FixturesNode>(child(late, "fixtures")->kind);
  ASSERT_EQ(fx.posts.size(), 1u);
  EXPECT_NEAR(fx.posts[0].height, 0.5, 1e-12);
  EXPECT_TRUE(fx.rods.empty());
  // The grid does not move between frames.
  ASSERT_NE(child(early, "grid"), nullptr);
  EXPECT_TRUE(child(early, "grid")->transform.isApprox(child(late, "grid")->transform));
  // Without fingers, none are drawn.
  view.fingers = false;
  EXPECT_EQ(child(motionScene(m.at(2), stage, view), "fingers"), nullptr);
}

// Fixed fingers hang the unplaced tail straight down from the knot, far out of the stage:
// the grid still lies under it, so no frame shows the string through the ground; a
// motion that stays above its knot keeps the grid under the stage.
TEST(MotionView, GridLiesUnderTheLowestPointOfTheMotion) {
  core::Motion m;
  m.ropeRadius = 0.02;
  core::MotionPhase p;
  p.duration = 3;
  p.state = [](double s) {
    core::MotionState st;
    // A small zigzag at z = 0 whose tail swings down 10 and back within one second
    // (s in [0.2, 0.53]), its lowest at t = 1.1 s, between the stage's samples.
    const double u = std::clamp((s - 0.2) / (1.0 / 3.0), 0.0, 1.0);
    const double drop = 10 * std::pow(std::sin(3.14159265358979 * u), 2);
    st.chain = {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(1, 1, 0), Vector3d(1, 1, -drop)};
    return st;
  };
  m.phases.push_back(p);
  const MotionStage stage = motionStage(m);
  EXPECT_GT(stage.bounds.min().z(), -1.0);  // the tail is not part of the stage
  EXPECT_LE(stage.floorZ, -9.5);            // but the floor is under it
  const Scene scene = motionScene(m.at(0), stage, ViewOptions{});
  const Node* grid = child(scene, "grid");
  ASSERT_NE(grid, nullptr);
  double lowest = 0;
  for (int n = 0; n <= 3000; ++n) lowest = std::min(lowest, m.at(n / 1000.0).chain.back().z());
  EXPECT_LT(lowest, -9.99);
  EXPECT_LT(grid->transform.translation().z(), lowest - 0.02);  // a rope radius below, at least
  // The feed above stays on a grid 3 rope radii under its stage.
  const core::Motion f = feed();
  const MotionStage fs = motionStage(f);
  const Scene fscene = motionScene(f.at(0), fs, ViewOptions{});
  const Node* fgrid = child(fscene, "grid");
  ASSERT_NE(fgrid, nullptr);
  EXPECT_NEAR(fgrid->transform.translation().z(), fs.bounds.min().z() - 3 * 0.02, 1e-12);
}

TEST(MotionView, BoundsSceneSpansTheStage) {
  const core::Motion m = feed();
  const MotionStage stage = motionStage(m);
  const Eigen::AlignedBox3d b = sceneBounds(motionBoundsScene(m, stage, ViewOptions{}));
  EXPECT_TRUE(b.contains(stage.bounds.min()));
  EXPECT_TRUE(b.contains(stage.bounds.max()));
  EXPECT_LT(b.max().x(), stage.bounds.max().x() + 0.1);
}

TEST(MotionView, FollowFramingKeepsAWindowOfTheMotionInView) {
  const core::Motion m = feed();
  const FollowFraming f(m, 1.0, 8);
  ASSERT_FALSE(f.empty());
  // The instants: t − 1, t, t + 1 and the samples (every 1/8 s) strictly between.
  std::vector<double> at05 = f.times(0.5);
  std::sort(at05.begin(), at05.end());
  ASSERT_EQ(at05.size(), 3u + 11u);  // 0, 0.125 … 1.375 (11 samples), 0.5, 1.5
  EXPECT_DOUBLE_EQ(at05.front(), 0.0);
  EXPECT_DOUBLE_EQ(at05.back(), 1.5);
  // Towards the end the window closes: at the end only the final state counts.
  EXPECT_EQ(f.times(2.0), (std::vector<double>{2.0, 2.0, 2.0}));
  EXPECT_EQ(f.times(7.0), f.times(2.0));
  // w = 0.25: 1.5, 1.75, 2 and the samples 1.625, 1.75, 1.875 (t is a sample too).
  EXPECT_EQ(f.times(1.75).size(), 6u);
  // Every instant's own state is in view; the far end of the start (x = 20) at the start;
  // before the end the view still reaches back to where the far end was; at the end it
  // has closed in on the final state (its far end at x = 1, grown by the rope radius).
  for (int i = 0; i <= 40; ++i) {
    const double t = 2.0 * i / 40;
    EXPECT_TRUE(f.box(t).contains(stateBounds(m.at(t), m.ropeRadius))) << t;
  }
  EXPECT_GE(f.box(0).max().x(), 20.0);
  EXPECT_GT(f.box(1.5).max().x(), 5.0);
  EXPECT_NEAR(f.box(2).max().x(), 1.02, 1e-12);
  // It glides: the box changes little between nearby instants (the far end moves 9.5
  // a second, so 0.0475 per 1/200 s), also when samples enter or leave the window.
  for (int i = 0; i < 400; ++i) {
    const double t = 2.0 * i / 400, u = 2.0 * (i + 1) / 400;
    EXPECT_LT((f.box(u).max() - f.box(t).max()).norm(), 0.2) << t;
    EXPECT_LT((f.box(u).min() - f.box(t).min()).norm(), 0.2) << t;
  }
  // The fitting scene holds every window state's rope, and no grid.
  const Scene s = f.scene(0.5, motionStage(m), ViewOptions{});
  int ropes = 0;
  for (const Node& n : s.root.children) {
    ropes += n.name == "rope";
    EXPECT_NE(n.name, "grid");
  }
  EXPECT_EQ(ropes, 14);
  EXPECT_FALSE(motionStage(m).follow.empty());
  EXPECT_TRUE(FollowFraming(core::Motion{}).empty());
}

// Cameras compared field by field, exactly.
void expectSameCamera(const Camera& a, const Camera& b, double t) {
  EXPECT_EQ(a.target, b.target) << t;
  EXPECT_EQ(a.distance, b.distance) << t;
  EXPECT_EQ(a.orthoHeight, b.orthoHeight) << t;
  EXPECT_EQ(a.azimuthDeg, b.azimuthDeg) << t;
  EXPECT_EQ(a.elevationDeg, b.elevationDeg) << t;
}

TEST(MotionView, KeptInstantsChangeNoCamera) {
  // The framings keep what they computed of each instant of their grid. A camera computed
  // after many frames (its instants kept) is the one a fresh framing computes, and the
  // follow camera is the fit to the follow scene.
  const core::Motion m = feed();
  const MotionStage warm = motionStage(m);
  Camera direction;
  direction.azimuthDeg = -75;
  direction.elevationDeg = 40;
  ViewOptions view;
  for (int i = 0; i <= 60; ++i) {
    const double t = 2.0 * i / 60;
    const Camera kept = warm.follow.workCamera(t, warm, direction, 16.0 / 9);
    const MotionStage fresh = motionStage(m);
    expectSameCamera(kept, fresh.follow.workCamera(t, fresh, direction, 16.0 / 9), t);
    const Camera follow = warm.follow.followCamera(t, warm, view, direction, 16.0 / 9);
    expectSameCamera(follow, fitToScene(direction, warm.follow.scene(t, warm, view), 16.0 / 9), t);
  }
  // The work camera moves with the work (the test would pass on a constant camera otherwise).
  EXPECT_NE(warm.follow.workCamera(0, warm, direction, 16.0 / 9).target,
            warm.follow.workCamera(2, warm, direction, 16.0 / 9).target);
}

TEST(MotionView, StateBoundsCoverStringFingersAndFixtures) {
  const core::Motion m = feed();
  const Eigen::AlignedBox3d b = stateBounds(m.at(2), 0.02);
  EXPECT_TRUE(b.contains(Vector3d(1, 0, 0)));           // the string's far end
  EXPECT_TRUE(b.contains(Vector3d(0, 0, 6 * 0.02)));    // room for the finger's marker
  EXPECT_TRUE(b.contains(Vector3d(0.5, 0.5, 0.3)));     // the post's top
  EXPECT_NEAR(b.min().z(), -0.2 - 0.02, 1e-12);         // the post's foot, grown by r
  EXPECT_TRUE(boxScene(Eigen::AlignedBox3d(), 0.1).root.children.empty());
}

// framing=work keeps the work inside the picture: the overhand folded with sliding
// fingers on the default layout rises into a tall cage of links over its fingers, and at
// 30 fps every point of the string over the work, every finger holding it there and the
// top of its marker project inside a 16:9 picture, seen as tying animations see it by
// default (elevation 20°). Before the last step of workCamera the fits came to 0.6 of
// the work so far and cut the cage's top off.
TEST(MotionView, WorkFramingKeepsTheTallCageOfAFoldInThePicture) {
  core::BuildSpec spec;
  spec.knot.text = "overhand";
  auto planned = core::planMotionFor(spec, core::MotionSpec{core::MotionKind::FoldSliding, 30});
  ASSERT_TRUE(planned.ok()) << planned.error().message;
  const core::Motion& m = planned->planned.motion;
  const MotionStage stage = motionStage(m);
  Camera direction;
  direction.elevationDeg = 20;
  const int w = 640, h = 320;  // the picture above the caption band
  const double aspect = double(w) / h;
  int checked = 0;
  double worst = 0;  // how far outside the picture a point came, in pixels
  for (int n = 0; n / 30.0 <= m.duration(); ++n) {
    const double t = n / 30.0;
    const Camera c = stage.follow.workCamera(t, stage, direction, aspect);
    const Eigen::Matrix4d vp = c.projectionMatrix(aspect, 1e3) * c.viewMatrix();
    for (const Vector3d& p : workInView(m.at(t), stage)) {
      const Vector3d q = projectToPixels(vp, p, w, h);
      worst = std::max({worst, -q.x(), q.x() - w, -q.y(), q.y() - h});
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_LE(worst, 0.0) << "a point of the work came " << worst << " px outside the picture";
}

}  // namespace
}  // namespace knot::render
