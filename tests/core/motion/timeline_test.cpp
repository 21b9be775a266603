#include "core/motion/timeline.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace knot::core;

TEST(FrameRange, ParsesInclusiveRanges) {
  auto r = parseFrameRange("100-199");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->first, 100);
  EXPECT_EQ(r->last, 199);
  EXPECT_EQ(r->count(), 100);
  EXPECT_TRUE(r->contains(100));
  EXPECT_TRUE(r->contains(199));
  EXPECT_FALSE(r->contains(200));
  auto one = parseFrameRange("7-7");
  ASSERT_TRUE(one.ok());
  EXPECT_EQ(one->count(), 1);
}

TEST(FrameRange, RejectsMalformedRanges) {
  for (const char* bad : {"", "-", "5-", "-5", "10-5", "a-b", "1-2-3", " 1-2", "1 - 2", "+1-2"}) {
    auto r = parseFrameRange(bad);
    EXPECT_FALSE(r.ok()) << bad;
    if (!r.ok()) {
      EXPECT_EQ(r.error().kind, ErrorKind::Input);
    }
  }
  EXPECT_EQ(parseFrameRange("10-5").error().message, "frame range '10-5' ends before it starts");
}

TEST(FramesOption, CountOrRange) {
  auto n = parseFramesOption("120");
  ASSERT_TRUE(n.ok());
  EXPECT_EQ(n->count, 120);
  EXPECT_FALSE(n->range.has_value());
  auto r = parseFramesOption("0-59");
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->count.has_value());
  EXPECT_EQ(*r->range, (FrameRange{0, 59}));
  EXPECT_FALSE(parseFramesOption("0").ok());
  EXPECT_FALSE(parseFramesOption("x").ok());
  EXPECT_FALSE(parseFramesOption("2.5").ok());
}

TEST(Timeline, DurationAndFrames) {
  EXPECT_EQ(*framesForDuration(4, 30), 120);
  EXPECT_EQ(*framesForDuration(1.5, 24), 36);
  EXPECT_EQ(*framesForDuration(0.01, 24), 1);  // never zero frames
  EXPECT_EQ(*framesForDuration(1, 29.97), 30);
  EXPECT_FALSE(framesForDuration(0, 30).ok());
  EXPECT_FALSE(framesForDuration(2, 0).ok());
  EXPECT_FALSE(framesForDuration(2, -5).ok());
  EXPECT_DOUBLE_EQ(durationForFrames(120, 30), 4.0);
}

TEST(Timeline, TimeIsFrameOverFps) {
  Timeline tl;
  tl.fps = 24;
  tl.frameCount = 48;
  for (int n : {0, 1, 7, 47}) EXPECT_DOUBLE_EQ(tl.time(n), n / 24.0);
  EXPECT_DOUBLE_EQ(tl.duration(), 2.0);
  FrameTime ft = tl.at(12);
  EXPECT_EQ(ft.frame, 12);
  EXPECT_DOUBLE_EQ(ft.t, 0.5);
}

TEST(Timeline, ProgressClosedReachesOneLoopDoesNot) {
  Timeline tl;
  tl.frameCount = 5;
  EXPECT_DOUBLE_EQ(tl.progress(0), 0);
  EXPECT_DOUBLE_EQ(tl.progress(2), 0.5);
  EXPECT_DOUBLE_EQ(tl.progress(4), 1);
  tl.loop = true;
  EXPECT_DOUBLE_EQ(tl.progress(4), 0.8);  // frame 5 would repeat frame 0
  Timeline single;
  single.frameCount = 1;
  EXPECT_DOUBLE_EQ(single.progress(0), 0);
}

TEST(Timeline, ResolveChecksRangeInsideAnimation) {
  Timeline tl;
  tl.frameCount = 200;
  EXPECT_EQ(*tl.resolve(std::nullopt), (FrameRange{0, 199}));
  EXPECT_EQ(*tl.resolve(FrameRange{100, 199}), (FrameRange{100, 199}));
  auto bad = tl.resolve(FrameRange{100, 200});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("outside the animation's frames 0-199"), std::string::npos);
  tl.fps = 0;
  EXPECT_FALSE(tl.resolve(std::nullopt).ok());
}

TEST(Easing, EndpointsMonotoneAndSymmetric) {
  for (Easing e : {Easing::Linear, Easing::EaseIn, Easing::EaseOut, Easing::EaseInOut}) {
    EXPECT_DOUBLE_EQ(applyEasing(e, 0), 0) << easingName(e);
    EXPECT_DOUBLE_EQ(applyEasing(e, 1), 1) << easingName(e);
    EXPECT_DOUBLE_EQ(applyEasing(e, -3), 0);
    EXPECT_DOUBLE_EQ(applyEasing(e, 7), 1);
    double prev = 0;
    for (int i = 1; i <= 100; ++i) {
      const double v = applyEasing(e, i / 100.0);
      EXPECT_GE(v, prev);
      prev = v;
    }
    EXPECT_EQ(*parseEasing(easingName(e)), e);
  }
  EXPECT_DOUBLE_EQ(applyEasing(Easing::EaseInOut, 0.5), 0.5);
  EXPECT_NEAR(applyEasing(Easing::EaseInOut, 0.25) + applyEasing(Easing::EaseInOut, 0.75), 1, 1e-12);
  // Ease-in-out starts slowly: the first 10 % of time covers far less than 10 % of the way.
  EXPECT_LT(applyEasing(Easing::EaseInOut, 0.1), 0.01);
  EXPECT_DOUBLE_EQ(applyEasing(Easing::Linear, 0.3), 0.3);
  auto bad = parseEasing("bounce");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "unknown easing 'bounce' (expected linear, ease-in, ease-out or ease-in-out)");
}

TEST(Keyframes, CaptionActiveUntilNextKeyframeOrHold) {
  Timeline tl;
  tl.fps = 10;
  tl.frameCount = 100;
  tl.keyframes = {{"regrasp", 5.0, "re-grasp 1", 0}, {"start", 0.0, "", 0}, {"link", 2.0, "thread link 4", 1.0}};
  EXPECT_EQ(tl.captionAt(0.0), "start");  // empty caption shows the name
  EXPECT_EQ(tl.captionAt(1.99), "start");
  EXPECT_EQ(tl.captionAt(2.0), "thread link 4");
  EXPECT_EQ(tl.captionAt(2.9), "thread link 4");
  EXPECT_EQ(tl.captionAt(3.5), "");  // hold of 1 s has run out
  EXPECT_EQ(tl.captionAt(5.0), "re-grasp 1");
  EXPECT_EQ(tl.captionAt(9.9), "re-grasp 1");
  // Frame times land exactly on keyframes despite floating point: frame 20 at 10 fps is 2 s.
  EXPECT_EQ(tl.captionAt(tl.time(20)), "thread link 4");
  EXPECT_EQ(tl.captionAt(tl.time(19)), "start");
  ASSERT_NE(tl.keyframe("link"), nullptr);
  EXPECT_EQ(tl.frameOf(*tl.keyframe("link")), 20);
  EXPECT_EQ(tl.keyframe("nope"), nullptr);
  Timeline none;
  EXPECT_EQ(none.captionAt(1.0), "");
  Keyframe late{"late", 1000.0, "", 0};
  EXPECT_EQ(tl.frameOf(late), 99);  // clamped to the last frame
}

TEST(Keyframes, FrameOfRoundsUpToTheFirstFrameShowingIt) {
  Timeline tl;
  tl.fps = 30;
  tl.frameCount = 90;
  Keyframe k{"k", 0.51, "", 0};
  const int n = tl.frameOf(k);
  EXPECT_EQ(n, 16);  // 0.51 s * 30 = 15.3 -> frame 16 is the first at or after it
  tl.keyframes = {k};
  EXPECT_EQ(tl.captionAt(tl.time(n)), "k");
  EXPECT_EQ(tl.captionAt(tl.time(n - 1)), "");
}

TEST(CameraPose, EyeFollowsAzimuthAndElevation) {
  CameraPose p;
  p.distance = 2;
  p.elevation = 0;
  p.azimuth = 0;
  EXPECT_TRUE(p.eye().isApprox(Eigen::Vector3d(2, 0, 0)));
  p.azimuth = 90;
  EXPECT_NEAR((p.eye() - Eigen::Vector3d(0, 2, 0)).norm(), 0, 1e-12);
  p.azimuth = -90;
  EXPECT_NEAR((p.eye() - Eigen::Vector3d(0, -2, 0)).norm(), 0, 1e-12);
  p.elevation = 90;
  EXPECT_NEAR((p.eye() - Eigen::Vector3d(0, 0, 2)).norm(), 0, 1e-12);
  p.target = Eigen::Vector3d(1, 1, 1);
  EXPECT_NEAR((p.eye() - Eigen::Vector3d(1, 1, 3)).norm(), 0, 1e-12);
}

TEST(CameraPaths, OrbitLoopsWithoutRepeatingFrameZero) {
  Timeline tl;
  tl.frameCount = 36;
  tl.loop = true;
  CameraAnimation anim;
  anim.base.azimuth = 15;
  anim.paths.push_back(OrbitPath{360, {}});
  EXPECT_DOUBLE_EQ(anim.poseAt(tl, tl.at(0)).azimuth, 15);
  EXPECT_DOUBLE_EQ(anim.poseAt(tl, tl.at(1)).azimuth, 25);
  EXPECT_DOUBLE_EQ(anim.poseAt(tl, tl.at(35)).azimuth, 365);
  // Elevation, distance and target are untouched by an orbit.
  EXPECT_DOUBLE_EQ(anim.poseAt(tl, tl.at(20)).elevation, anim.base.elevation);
  EXPECT_DOUBLE_EQ(anim.poseAt(tl, tl.at(20)).distance, anim.base.distance);
}

TEST(CameraPaths, ElevationSweepAndZoomWithWindowsAndEasing) {
  Timeline tl;
  tl.fps = 10;
  tl.frameCount = 41;  // 0..4 s, closed
  CameraAnimation anim;
  anim.base.distance = 8;
  anim.paths.push_back(ElevationPath{10, 50, {0, -1, Easing::Linear}});
  anim.paths.push_back(ZoomPath{0.25, {1.0, 3.0, Easing::EaseInOut}});
  CameraPose p0 = anim.poseAt(tl, tl.at(0));
  EXPECT_DOUBLE_EQ(p0.elevation, 10);
  EXPECT_DOUBLE_EQ(p0.distance, 8);  // zoom has not started
  CameraPose mid = anim.poseAt(tl, tl.at(20));
  EXPECT_DOUBLE_EQ(mid.elevation, 30);
  EXPECT_NEAR(mid.distance, 4, 1e-12);  // halfway (eased 0.5) of a geometric 8 -> 2
  CameraPose early = anim.poseAt(tl, tl.at(12));
  EXPECT_GT(early.distance, 8 * std::pow(0.25, 0.1));  // ease-in-out: slow start
  CameraPose end = anim.poseAt(tl, tl.at(40));
  EXPECT_DOUBLE_EQ(end.elevation, 50);
  EXPECT_NEAR(end.distance, 2, 1e-12);
  EXPECT_NEAR(anim.poseAt(tl, tl.at(35)).distance, 2, 1e-12);  // held after the window
}

TEST(CameraPaths, KeyframedPosesInterpolate) {
  Timeline tl;
  tl.fps = 10;
  tl.frameCount = 41;
  CameraPose a, b, c;
  a.azimuth = 0;
  a.distance = 4;
  b.azimuth = 90;
  b.distance = 16;
  b.target = Eigen::Vector3d(1, 0, 0);
  c.azimuth = 180;
  c.distance = 4;
  KeyframedPath lin;
  lin.interpolation = KeyInterpolation::Linear;
  lin.keys = {{2.0, b}, {0.0, a}, {4.0, c}};  // unsorted on purpose
  CameraAnimation anim;
  anim.paths.push_back(lin);
  CameraPose q = anim.poseAt(tl, tl.at(10));  // 1 s: halfway a -> b
  EXPECT_DOUBLE_EQ(q.azimuth, 45);
  EXPECT_NEAR(q.distance, 8, 1e-12);  // geometric
  EXPECT_NEAR(q.target.x(), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(anim.poseAt(tl, tl.at(20)).azimuth, 90);
  EXPECT_DOUBLE_EQ(anim.poseAt(tl, tl.at(40)).azimuth, 180);

  KeyframedPath smooth = lin;
  smooth.interpolation = KeyInterpolation::Smooth;
  anim.paths = {smooth};
  // The smooth path passes through every key ...
  EXPECT_NEAR(anim.poseAt(tl, tl.at(0)).azimuth, 0, 1e-12);
  EXPECT_NEAR(anim.poseAt(tl, tl.at(20)).azimuth, 90, 1e-12);
  EXPECT_NEAR(anim.poseAt(tl, tl.at(40)).azimuth, 180, 1e-12);
  // ... starts at rest (zero tangent at the first key) and keeps moving through the middle one.
  const double a1 = anim.poseAt(tl, tl.at(1)).azimuth;
  EXPECT_LT(a1, 4.5);  // linear would give 4.5
  const double before = anim.poseAt(tl, tl.at(19)).azimuth, after = anim.poseAt(tl, tl.at(21)).azimuth;
  EXPECT_NEAR(after - 90, 90 - before, 1e-9);  // symmetric keys: same speed either side
  EXPECT_GT(after - before, 8.0);
}

TEST(CameraPaths, CheckRejectsUnusableCameras) {
  CameraAnimation ok;
  ok.paths.push_back(OrbitPath{});
  EXPECT_FALSE(ok.check().has_value());
  CameraAnimation zoom;
  zoom.paths.push_back(ZoomPath{0, {}});
  ASSERT_TRUE(zoom.check().has_value());
  EXPECT_EQ(zoom.check()->message, "zoom factor must be positive");
  CameraAnimation keys;
  keys.paths.push_back(KeyframedPath{});
  ASSERT_TRUE(keys.check().has_value());
  CameraAnimation dist;
  dist.base.distance = -1;
  EXPECT_TRUE(dist.check().has_value());
}
