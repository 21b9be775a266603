#include "app/lang/animate_command.hpp"

#include <gtest/gtest.h>

#include "app/lang/check_target.hpp"
#include "app/lang/evaluator.hpp"
#include "recording_target.hpp"
#include "test_support.hpp"

namespace knot::app {
namespace {

using knot::test::RecordingTarget;
using knot::test::runText;
using Lines = std::vector<std::string>;

// Runs a script through the CheckTarget; returns the first line of each diagnostic.
Lines check(const std::string& text) {
  CheckTarget target;
  Evaluator ev(target);
  return runText(ev, text);
}

TEST(AnimateCommand, FrameTemplatesReachTheCommandUnformatted) {
  RecordingTarget target;
  Evaluator ev(target);
  Lines errs = runText(ev, "animate orbit \"frames/%04d.png\" \"a.mp4\"\n"
                           "for i in 1..2 { animate orbit \"part$i/%03d.png\" }\n");
  EXPECT_TRUE(errs.empty()) << errs[0];
  EXPECT_EQ(target.calls, (Lines{"animate orbit \"frames/%04d.png\" \"a.mp4\"", "animate orbit \"part1/%03d.png\"",
                                 "animate orbit \"part2/%03d.png\""}));
  // Other commands still fill templates from loops.
  RecordingTarget t2;
  Evaluator ev2(t2);
  EXPECT_TRUE(runText(ev2, "for i in 3..3 { render \"f%02d.png\" }\n").empty());
  EXPECT_EQ(t2.calls, (Lines{"render \"f03.png\""}));
}

TEST(AnimateCommand, ChecksAcceptAGoodScript) {
  Lines errs = check(
      "knot double-coin\n"
      "camkey 0 orbit=-60 elevation=20\n"
      "camkey 2 orbit=30 elevation=70 distance=6\n"
      "keyframe 0 \"start\" caption=\"The double coin\"\n"
      "keyframe 1.5 \"top\" hold=0.5\n"
      "animate keys \"keys.mp4\" fps=24 interpolation=linear\n"
      "animate orbit \"orbit.gif\" \"frames/%04d.png\" duration=8 frames=100-199 easing=ease-in-out angle=180\n"
      "animate elevation \"e.webm\" from=0 to=90 frames=48 captions=off progress=json\n"
      "animate zoom \"z.mp4\" factor=0.5 loop=off\n");
  EXPECT_TRUE(errs.empty()) << errs[0];
}

TEST(AnimateCommand, ErrorsPointAtTheMistake) {
  EXPECT_EQ(check("knot overhand\nanimate orbt \"a.mp4\"\n"),
            (Lines{"t.kb:2:9: error: unknown motion 'orbt' (did you mean 'orbit'?)"}));
  EXPECT_EQ(check("knot overhand\nanimate orbit\n")[0].substr(0, 38), "t.kb:2:1: error: 'animate' needs at le");
  EXPECT_EQ(check("knot overhand\nanimate orbit \"a.avi\"\n"),
            (Lines{"t.kb:2:15: error: output 'a.avi': unknown animation format (use .mp4, .gif, .webm or a "
                   "frames/%04d.png template)"}));
  // A parameter of another motion is an unknown option here: never silently ignored.
  Lines e = check("knot overhand\nanimate orbit \"a.mp4\" factor=2\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("t.kb:2:23: error:"), std::string::npos) << e[0];
  // The default 4 s animation has frames 0-119.
  e = check("knot overhand\nanimate orbit \"a.mp4\" frames=100-199\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("outside the animation's frames 0-119"), std::string::npos) << e[0];
  e = check("knot overhand\nanimate orbit \"a.mp4\" frames=0\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("t.kb:2:30: error: frames must be"), std::string::npos) << e[0];
  // Tying motions take angle and hold; their frame count is known only once planned.
  EXPECT_TRUE(check("knot overhand\nanimate weave \"a.mp4\" hold=2 angle=45 frames=400-410\n").empty());
  e = check("knot overhand\nanimate fold-sliding \"a.mp4\" zoom=2\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("t.kb:2:30: error:"), std::string::npos) << e[0];
  e = check("knot overhand\nanimate fold-sliding \"a.mp4\" hold=-1\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("hold must be between 0 and 3600 seconds"), std::string::npos) << e[0];
  e = check("knot overhand\nanimate keys \"a.mp4\"\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("needs camera keys"), std::string::npos) << e[0];
  e = check("animate orbit \"a.mp4\"\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("needs a knot first"), std::string::npos) << e[0];
  e = check("knot overhand\nanimate orbit \"a.mp4\" frames=10 duration=2\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("either frames=N or duration=S"), std::string::npos) << e[0];
}

TEST(AnimateCommand, FramesValues) {
  auto src = makeSource("t.kb", "100-199 120 \"5-9\"");
  Value range = Value::makeNumber(-99);
  range.loc.file = src;
  range.loc.offset = 0;
  range.loc.length = 7;
  auto r = framesOptionOf(range);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(*r->range, (core::FrameRange{100, 199}));
  Value count = Value::makeNumber(120);
  count.loc.file = src;
  count.loc.offset = 8;
  count.loc.length = 3;
  EXPECT_EQ(framesOptionOf(count)->count, 120);
  auto s = framesOptionOf(Value::makeString("5-9"));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(*s->range, (core::FrameRange{5, 9}));
  EXPECT_FALSE(framesOptionOf(Value::makeNumber(2.5)).ok());
}

}  // namespace
}  // namespace knot::app
