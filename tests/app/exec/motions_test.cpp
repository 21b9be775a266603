#include "app/exec/motions.hpp"

#include <gtest/gtest.h>

using namespace knot::app;
using namespace knot;

TEST(Motions, OrbitDefaultsToAFullLoopOfFourSeconds) {
  AnimateOptions o;
  core::CameraPose base;
  base.azimuth = -60;
  auto plan = planAnimation(o, base);
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_EQ(plan->timeline.frameCount, 120);
  EXPECT_DOUBLE_EQ(plan->timeline.fps, 30);
  EXPECT_TRUE(plan->timeline.loop);
  const auto& tl = plan->timeline;
  EXPECT_DOUBLE_EQ(plan->camera.poseAt(tl, tl.at(0)).azimuth, -60);
  EXPECT_DOUBLE_EQ(plan->camera.poseAt(tl, tl.at(60)).azimuth, 120);
  EXPECT_DOUBLE_EQ(plan->camera.poseAt(tl, tl.at(119)).azimuth, -60 + 357);
}

TEST(Motions, PartialOrbitEndsAtItsAngle) {
  AnimateOptions o;
  o.params["angle"] = 90;
  o.frames = 10;
  o.easing = core::Easing::EaseInOut;
  auto plan = planAnimation(o, core::CameraPose{});
  ASSERT_TRUE(plan.ok());
  EXPECT_FALSE(plan->timeline.loop);
  const auto& tl = plan->timeline;
  EXPECT_DOUBLE_EQ(plan->camera.poseAt(tl, tl.at(9)).azimuth, core::CameraPose{}.azimuth + 90);
  // Eased: the first step is much smaller than a tenth of the way.
  EXPECT_LT(plan->camera.poseAt(tl, tl.at(1)).azimuth - core::CameraPose{}.azimuth, 2.0);
}

TEST(Motions, OrbitWithRiseAndZoomDoesNotLoop) {
  AnimateOptions o;
  o.params["elevation_to"] = 70;
  o.params["zoom"] = 0.5;
  o.duration = 2;
  o.fps = 10;
  core::CameraPose base;
  base.elevation = 20;
  base.distance = 6;
  auto plan = planAnimation(o, base);
  ASSERT_TRUE(plan.ok());
  EXPECT_EQ(plan->timeline.frameCount, 20);
  EXPECT_FALSE(plan->timeline.loop);
  const auto& tl = plan->timeline;
  const core::CameraPose end = plan->camera.poseAt(tl, tl.at(19));
  EXPECT_DOUBLE_EQ(end.elevation, 70);
  EXPECT_NEAR(end.distance, 3, 1e-12);
}

TEST(Motions, ElevationZoomKeysAndStill) {
  AnimateOptions e;
  e.motion = "elevation";
  e.params = {{"from", 0}, {"to", 90}};
  e.frames = 3;
  auto pe = planAnimation(e, core::CameraPose{});
  ASSERT_TRUE(pe.ok());
  EXPECT_DOUBLE_EQ(pe->camera.poseAt(pe->timeline, pe->timeline.at(1)).elevation, 45);

  AnimateOptions z;
  z.motion = "zoom";
  z.params = {{"factor", 4}};
  z.frames = 3;
  core::CameraPose base;
  base.distance = 2;
  auto pz = planAnimation(z, base);
  ASSERT_TRUE(pz.ok());
  EXPECT_NEAR(pz->camera.poseAt(pz->timeline, pz->timeline.at(2)).distance, 8, 1e-12);

  AnimateOptions k;
  k.motion = "keys";
  core::CameraPose a, b;
  b.azimuth = a.azimuth + 180;
  k.cameraKeys = {{0, a}, {3, b}};
  auto pk = planAnimation(k, core::CameraPose{});
  ASSERT_TRUE(pk.ok());
  EXPECT_EQ(pk->timeline.frameCount, 90);  // the keys' span: 3 s at 30 fps
  EXPECT_NEAR(pk->camera.poseAt(pk->timeline, pk->timeline.at(45)).azimuth, a.azimuth + 90, 1e-9);  // 1.5 s
  EXPECT_NEAR(pk->camera.poseAt(pk->timeline, pk->timeline.at(0)).azimuth, a.azimuth, 1e-12);

  AnimateOptions s;
  s.motion = "still";
  s.keyframes = {{"intro", 0, "The double coin", 0}};
  auto ps = planAnimation(s, base);
  ASSERT_TRUE(ps.ok());
  EXPECT_EQ(ps->timeline.captionAt(1.0), "The double coin");
  EXPECT_DOUBLE_EQ(ps->camera.poseAt(ps->timeline, ps->timeline.at(50)).distance, 2);
}

TEST(Motions, ErrorsNameTheProblem) {
  AnimateOptions o;
  o.motion = "orbitt";
  auto r = planAnimation(o, core::CameraPose{});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("unknown motion 'orbitt'"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("orbit"), std::string::npos);

  o.motion = "orbit";
  o.params["factor"] = 2;
  r = planAnimation(o, core::CameraPose{});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "motion 'orbit' has no parameter 'factor' (it takes angle, elevation_to, zoom)");

  AnimateOptions keys;
  keys.motion = "keys";
  EXPECT_FALSE(planAnimation(keys, core::CameraPose{}).ok());

  AnimateOptions range;
  range.range = core::FrameRange{100, 199};  // the default 120 frames end at 119
  r = planAnimation(range, core::CameraPose{});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("outside the animation's frames 0-119"), std::string::npos);
  range.duration = 10;
  EXPECT_TRUE(planAnimation(range, core::CameraPose{}).ok());

  AnimateOptions zoom;
  zoom.motion = "zoom";
  zoom.params["factor"] = -1;
  EXPECT_FALSE(planAnimation(zoom, core::CameraPose{}).ok());
}

TEST(Motions, RegistryStaysOpen) {
  const std::size_t before = motions().size();
  registerMotion({"test-spin", "a test motion", {"turns"}, [](const AnimateOptions& o, MotionPlan& plan) {
                    plan.camera.paths.push_back(core::OrbitPath{360 * o.params.at("turns"), {}});
                    plan.duration = 1;
                    return core::Result<void>(core::success());
                  }});
  EXPECT_EQ(motions().size(), before + 1);
  AnimateOptions o;
  o.motion = "test-spin";
  o.params["turns"] = 2;
  auto plan = planAnimation(o, core::CameraPose{});
  ASSERT_TRUE(plan.ok());
  EXPECT_EQ(plan->timeline.frameCount, 30);
}
