// The clock of tying motions in animations: motion time against timeline time, the hold,
// easing, captions from the motion's phases, and options checked before planning.
#include <gtest/gtest.h>

#include "app/exec/tying.hpp"

namespace knot::app {
namespace {

// A motion of two phases, 3 s and 1 s, whose string is a straight segment moving in x.
std::shared_ptr<const core::Motion> twoPhases() {
  core::Motion m;
  for (double d : {3.0, 1.0}) {
    core::MotionPhase p;
    p.caption = d == 3.0 ? "first" : "second";
    p.duration = d;
    p.state = [](double s) {
      core::MotionState st;
      st.chain = {Eigen::Vector3d(s, 0, 0), Eigen::Vector3d(s + 1, 0, 0)};
      return st;
    };
    m.phases.push_back(p);
  }
  return std::make_shared<const core::Motion>(m);
}

AnimateOptions tyingOptions() {
  AnimateOptions o;
  o.motion = "fold-sliding";
  o.fps = 10;
  o.tying = twoPhases();
  return o;
}

TEST(Tying, NaturalLengthIsTheMotionPlusTheHoldPlusTheClosingShot) {
  AnimateOptions o = tyingOptions();
  o.params["closing"] = 0;
  auto plan = planAnimation(o, core::CameraPose{});
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  // 4 s of motion and 1 s of hold at 10 fps.
  EXPECT_EQ(plan->timeline.frameCount, 50);
  EXPECT_FALSE(plan->timeline.loop);
  ASSERT_TRUE(plan->motion.has_value());
  EXPECT_DOUBLE_EQ(plan->motionShare, 4.0 / 5.0);
  EXPECT_DOUBLE_EQ(plan->closingShare, 0);
  // Frame 0 is the start, and the motion ends at 4/5 of the last frame's time.
  EXPECT_DOUBLE_EQ(motionTimeAt(*plan, 0), 0);
  const double last = 49 / 10.0;
  EXPECT_NEAR(motionTimeAt(*plan, last * 0.8), 4.0, 1e-12);
  EXPECT_NEAR(motionTimeAt(*plan, last * 0.4), 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(motionTimeAt(*plan, last), 4.0);
  EXPECT_FALSE(inClosingShot(*plan, last));
  // By default the closing shot adds kClosingSeconds after the hold: 4 + 1 + 2.5 s.
  auto closing = planAnimation(tyingOptions(), core::CameraPose{});
  ASSERT_TRUE(closing.ok());
  EXPECT_EQ(closing->timeline.frameCount, 75);
  EXPECT_DOUBLE_EQ(closing->motionShare, 4.0 / 7.5);
  EXPECT_DOUBLE_EQ(closing->closingShare, 2.5 / 7.5);
  const double end = 74 / 10.0;
  EXPECT_NEAR(motionTimeAt(*closing, end * 4.0 / 7.5), 4.0, 1e-12);
  EXPECT_FALSE(inClosingShot(*closing, end * 5.0 / 7.5 - 0.01));
  EXPECT_TRUE(inClosingShot(*closing, end * 5.0 / 7.5 + 0.01));
  EXPECT_TRUE(inClosingShot(*closing, end));
  o.params["closing"] = -1;
  auto bad = planAnimation(o, core::CameraPose{});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "closing must be between 0 and 3600 seconds");
}

TEST(Tying, HoldAndFrameCountAreTheUsers) {
  AnimateOptions o = tyingOptions();
  o.params["hold"] = 0;
  o.params["closing"] = 0;
  o.frames = 11;
  auto plan = planAnimation(o, core::CameraPose{});
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_EQ(plan->timeline.frameCount, 11);
  // No hold: the motion spans frames 0..10 exactly.
  EXPECT_DOUBLE_EQ(motionTimeAt(*plan, 1.0), 4.0);
  EXPECT_NEAR(motionTimeAt(*plan, 0.5), 2.0, 1e-12);
  o.params["hold"] = -1;
  auto bad = planAnimation(o, core::CameraPose{});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "hold must be between 0 and 3600 seconds");
}

TEST(Tying, PhaseCaptionsLandWhereTheirPhasesStart) {
  for (core::Easing e : {core::Easing::Linear, core::Easing::EaseInOut}) {
    AnimateOptions o = tyingOptions();
    o.easing = e;
    auto plan = planAnimation(o, core::CameraPose{});
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    const core::Keyframe* second = plan->timeline.keyframe("second");
    ASSERT_NE(second, nullptr);
    // At the keyframe's time the motion is at the start of its second phase (3 s).
    EXPECT_NEAR(motionTimeAt(*plan, second->time), 3.0, 1e-9) << core::easingName(e);
    EXPECT_EQ(plan->timeline.captionAt(second->time + 1e-6), "second");
    EXPECT_EQ(plan->timeline.captionAt(second->time - 0.05), "first");
    EXPECT_NEAR(timelineTimeOf(*plan, motionTimeAt(*plan, 1.234)), 1.234, 1e-9);
    // The hold keeps its technical name (here with the empty code of the test motion)
    // and says in words what it shows.
    const core::Keyframe* tied = plan->timeline.keyframe("tied: ");
    ASSERT_NE(tied, nullptr);
    EXPECT_NEAR(motionTimeAt(*plan, tied->time), 4.0, 1e-9);
    EXPECT_EQ(plan->timeline.captionAt(tied->time + 0.1), "The knot is tied");
    // Then the closing shot, at the start of its share of the timeline.
    const core::Keyframe* closing = plan->timeline.keyframe("closing shot");
    ASSERT_NE(closing, nullptr);
    EXPECT_TRUE(inClosingShot(*plan, closing->time + 1e-6));
    EXPECT_FALSE(inClosingShot(*plan, closing->time - 0.05));
    EXPECT_EQ(plan->timeline.captionAt(7.3), "The knot beside its diagram");
  }
}

TEST(Tying, PlainCaptionsAndTheKnotsName) {
  EXPECT_EQ(knotSubject("overhand"), "the overhand knot");
  EXPECT_EQ(knotSubject("figure-eight"), "the figure-eight knot");
  EXPECT_EQ(knotSubject("double-coin"), "the double coin knot");
  EXPECT_EQ(knotSubject("6_3"), "the knot 6_3");
  EXPECT_EQ(knotSubject("overhand-paper"), "the overhand knot");
  EXPECT_EQ(knotSubject(""), "the knot");
  EXPECT_EQ(core::ordinal(3), "third");
  EXPECT_EQ(core::ordinal(12), "twelfth");
  EXPECT_EQ(core::ordinal(13), "13th");
  EXPECT_EQ(core::ordinal(22), "22nd");
  EXPECT_EQ(core::ordinal(101), "101st");
  // A user's keyframes are a track of their own: a tying motion's steps do not end them.
  AnimateOptions o = tyingOptions();
  o.subject = "the overhand knot";
  o.keyframes.push_back({"title", 0, "Tying the overhand knot", 0});
  auto plan = planAnimation(o, core::CameraPose{});
  ASSERT_TRUE(plan.ok());
  const core::Keyframe* second = plan->timeline.keyframe("second");
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(plan->timeline.captionAt(second->time + 0.01, core::kUserTrack), "Tying the overhand knot");
  EXPECT_EQ(plan->timeline.captionAt(second->time + 0.01, core::kMotionTrack), "second");
  const core::Keyframe* tied = plan->timeline.keyframe("tied: ");
  ASSERT_NE(tied, nullptr);
  EXPECT_EQ(tied->caption, "The overhand knot is tied");
}

TEST(Tying, CameraTurnsOnlyWhenAsked) {
  auto still = planAnimation(tyingOptions(), core::CameraPose{});
  ASSERT_TRUE(still.ok());
  EXPECT_TRUE(still->camera.paths.empty());
  AnimateOptions o = tyingOptions();
  o.params["angle"] = 90;
  auto turning = planAnimation(o, core::CameraPose{});
  ASSERT_TRUE(turning.ok());
  EXPECT_EQ(turning->camera.paths.size(), 1u);
}

TEST(Tying, EarlyCheckNeedsNoMotion) {
  AnimateOptions o;
  o.motion = "weave";
  o.range = core::FrameRange{400, 500};
  // Without the motion the frame count is unknown, so the range waits for the real plan.
  auto early = planAnimation(optionsForEarlyCheck(o), core::CameraPose{});
  EXPECT_TRUE(early.ok()) << early.error().message;
  o.params["zoom"] = 2;
  auto wrong = planAnimation(optionsForEarlyCheck(o), core::CameraPose{});
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.error().message, "motion 'weave' has no parameter 'zoom' (it takes angle, hold, closing, framing)");
  // Planning a tying motion without its motion is a bug, not a user error.
  AnimateOptions none;
  none.motion = "untangle";
  auto missing = planAnimation(none, core::CameraPose{});
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, core::ErrorKind::Internal);
  EXPECT_TRUE(isTyingMotion("fold-fixed"));
  EXPECT_FALSE(isTyingMotion("orbit"));
}

TEST(Tying, TheCameraFramesTheWorkUnlessToldOrKeyed) {
  auto plan = planAnimation(tyingOptions(), core::CameraPose{});
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_EQ(plan->framing, Framing::Work);
  for (Framing f : {Framing::Follow, Framing::Stage}) {
    AnimateOptions told = tyingOptions();
    told.framing = f;
    EXPECT_EQ(planAnimation(told, core::CameraPose{})->framing, f);
  }
  AnimateOptions keyed = tyingOptions();
  core::CameraKey key;
  key.pose.distance = 5;
  keyed.cameraKeys = {key};
  EXPECT_EQ(planAnimation(keyed, core::CameraPose{})->framing, Framing::Stage);
}

// A motion whose only state is a straight string from the origin to `end`.
core::Motion straightString(const Eigen::Vector3d& end, bool untangles = false) {
  core::Motion m;
  core::MotionPhase p;
  p.duration = 1;
  p.state = [end](double) {
    core::MotionState st;
    st.chain = {Eigen::Vector3d::Zero(), end};
    return st;
  };
  m.phases.push_back(p);
  m.finalIsUnknot = untangles;
  return m;
}

TEST(Tying, TheCameraLooksAcrossTheStraightString) {
  // A string along +x: the camera looks from +y or −y (azimuth 90 or −90); −90 is nearer
  // to the default −60.
  EXPECT_NEAR(tyingAzimuth(straightString({5, 0, 0}), -60), -90, 1e-9);
  // Along +y: from +x or −x (0 or 180); 0 is nearer to −60, 180 nearer to 150.
  EXPECT_NEAR(tyingAzimuth(straightString({0, 5, 0}), -60), 0, 1e-9);
  EXPECT_NEAR(tyingAzimuth(straightString({0, -5, 0}), 150), 180, 1e-9);
  // The result stays within 90° of the preferred direction, with its winding.
  EXPECT_NEAR(tyingAzimuth(straightString({1, 1, 0}), 300), 315, 1e-9);
  // A mostly vertical string leaves the preferred direction alone.
  EXPECT_DOUBLE_EQ(tyingAzimuth(straightString({0.2, 0, 5}), -60), -60);
  EXPECT_DOUBLE_EQ(tyingAzimuth(core::Motion{}, -60), -60);
}

}  // namespace
}  // namespace knot::app
