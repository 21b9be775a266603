#include "app/exec/progress.hpp"

#include <gtest/gtest.h>

#include <sstream>

using namespace knot::app;

namespace {
// A fake monotonic clock advanced by the test.
struct FakeClock {
  double now = 100;
  ProgressClock fn() {
    return [this] { return now; };
  }
};
}  // namespace

TEST(Progress, ParsesModes) {
  EXPECT_EQ(*parseProgressMode("json"), ProgressMode::Json);
  EXPECT_EQ(*parseProgressMode("bar"), ProgressMode::Bar);
  EXPECT_EQ(*parseProgressMode("none"), ProgressMode::None);
  EXPECT_EQ(*parseProgressMode("auto"), ProgressMode::Auto);
  EXPECT_EQ(parseProgressMode("xml").error().message, "unknown progress mode 'xml' (expected auto, bar, json or none)");
}

TEST(Progress, AutoIsQuietWhenNotATerminal) {
  std::ostringstream out;
  FakeClock clock;  // outlives the Progress objects, whose clock points into it
  Progress p(ProgressMode::Auto, out, 3, "a.mp4", clock.fn(), 0);
  EXPECT_EQ(p.mode(), ProgressMode::None);
  p.frameDone(0);
  p.frameDone(1);
  p.finished({"a.mp4"});
  EXPECT_EQ(out.str(), "");
  std::ostringstream tty;
  Progress q(ProgressMode::Auto, tty, 3, "a.mp4", clock.fn(), 1);
  EXPECT_EQ(q.mode(), ProgressMode::Bar);
}

TEST(Progress, BarShowsFramesFpsAndEta) {
  std::ostringstream out;
  FakeClock clock;
  Progress p(ProgressMode::Bar, out, 4, "orbit.mp4", clock.fn(), 1);
  clock.now += 0.5;
  p.frameDone(100);
  EXPECT_NE(out.str().find("\rorbit.mp4 [#######....................."), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("1/4 (frame 100) 2.0 fps ETA 0:02"), std::string::npos) << out.str();
  clock.now += 0.01;  // redraws are throttled to 10 a second ...
  p.frameDone(101);
  EXPECT_EQ(out.str().find("2/4"), std::string::npos);
  clock.now += 0.5;
  p.frameDone(102);
  clock.now += 0.5;
  p.frameDone(103);  // ... but the last frame is always drawn
  EXPECT_NE(out.str().find("4/4 (frame 103)"), std::string::npos) << out.str();
  p.finished({"orbit.mp4"});
  EXPECT_EQ(out.str().back(), '\n');
}

TEST(Progress, JsonLines) {
  std::ostringstream out;
  FakeClock clock;
  Progress p(ProgressMode::Json, out, 2, "frames/%04d.png", clock.fn());
  clock.now += 1;
  p.frameDone(10);
  clock.now += 1;
  p.frameDone(11);
  p.finished({"frames/0010.png", "frames/0011.png"});
  EXPECT_EQ(out.str(),
            "{\"event\":\"start\",\"output\":\"frames/%04d.png\",\"total\":2}\n"
            "{\"event\":\"frame\",\"output\":\"frames/%04d.png\",\"frame\":10,\"done\":1,\"total\":2,\"fps\":1,\"eta_s\":1}\n"
            "{\"event\":\"frame\",\"output\":\"frames/%04d.png\",\"frame\":11,\"done\":2,\"total\":2,\"fps\":1,\"eta_s\":0}\n"
            "{\"event\":\"written\",\"file\":\"frames/0010.png\"}\n"
            "{\"event\":\"written\",\"file\":\"frames/0011.png\"}\n"
            "{\"event\":\"done\",\"output\":\"frames/%04d.png\",\"frames\":2,\"seconds\":2}\n");
}

TEST(Progress, StoppedSaysWhy) {
  std::ostringstream out;
  FakeClock clock;  // a temporary's clock would dangle: frameDone reads it
  Progress p(ProgressMode::Json, out, 5, "x.gif", clock.fn());
  p.frameDone(0);
  p.stopped("interrupted");
  EXPECT_NE(out.str().find("{\"event\":\"stopped\",\"output\":\"x.gif\",\"done\":1,\"total\":5,\"reason\":\"interrupted\"}"),
            std::string::npos)
      << out.str();
}

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(formatDuration(0), "0:00");
  EXPECT_EQ(formatDuration(65), "1:05");
  EXPECT_EQ(formatDuration(3723), "1:02:03");
  EXPECT_EQ(formatDuration(-1), "--:--");
}
