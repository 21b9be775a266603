// Tying motions through `knotbench animate` (ctest label "gl"): the overhand folded with
// sliding fingers (Theorem 15) to PNG frames and MP4, certified before any frame; golden
// keyframes; the held final state; two halves against the whole; errors leave no file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "golden_check.hpp"
#include "render/image.hpp"
#include "render/video_probe.hpp"
#include "test_support.hpp"

namespace knot::app {
namespace {

namespace fs = std::filesystem;
using knot::test::frameName;
using knot::test::listDir;
using knot::test::quoted;
using knot::test::readFile;
using knot::test::runKnotbench;

constexpr int kFrames = 24;  // 0.8 s at 30 fps
const char* kTie =
    "animate overhand --layout paper --motion fold-sliding --duration 0.8 --size 160x120 --progress=none";

knot::test::RunResult tie(const std::string& dir, const std::string& extra) {
  fs::create_directories(dir + "/frames");
  return runKnotbench(std::string(kTie) + " " + extra + " -o " + quoted(dir + "/frames/%04d.png"));
}

class TyingCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    whole_ = knot::test::tempDir("tying-whole");
    result_ = tie(whole_, "-o " + quoted(whole_ + "/tie.mp4"));
  }
  static std::string whole_;
  static knot::test::RunResult result_;
};
std::string TyingCli::whole_;
knot::test::RunResult TyingCli::result_;

TEST_F(TyingCli, CertifiesThenWritesEveryFrame) {
  ASSERT_EQ(result_.exitCode, 0) << result_.err;
  // The certificate's line comes with the figures of the motion (paper layout: the
  // overhand's 5 links and 6 sliding fingers, Theorem 15).
  EXPECT_NE(result_.err.find("fold-sliding: certified ("), std::string::npos) << result_.err;
  EXPECT_NE(result_.err.find("5 links, 6 fingers, 0 re-grasps)"), std::string::npos) << result_.err;
  EXPECT_NE(result_.err.find("wrote " + whole_ + "/tie.mp4 (24 frames, 160x120, 30 fps, "), std::string::npos)
      << result_.err;
  EXPECT_EQ(listDir(whole_ + "/frames").size(), std::size_t(kFrames));
  auto probe = render::probeVideo(whole_ + "/tie.mp4");
  ASSERT_TRUE(probe.ok()) << probe.error().message;
  EXPECT_EQ(probe->frames, kFrames);
  EXPECT_EQ(probe->width, 160);
  EXPECT_EQ(probe->height, 120);
}

TEST_F(TyingCli, TheStringMovesThenHoldsItsFinalStateThenTheClosingShot) {
  ASSERT_EQ(result_.exitCode, 0) << result_.err;
  // The motion takes 14.5 s, holds for 1 s and closes for 2.5 s: of 24 frames (timeline
  // 0 to 23/30 s) the motion ends at 14.5/18 of it (frame 18.5), the hold at 15.5/18
  // (frame 19.8). Every frame of the motion differs from the next (the string keeps
  // moving), frame 19 holds the final state, and frames 20 to 23 are the closing shot,
  // the knot beside its diagram, still.
  const std::string f = whole_ + "/frames/";
  for (int n = 0; n + 1 < 20; ++n) EXPECT_NE(readFile(f + frameName(n)), readFile(f + frameName(n + 1))) << n;
  EXPECT_NE(readFile(f + frameName(19)), readFile(f + frameName(20)));
  for (int n = 20; n + 1 < 24; ++n) EXPECT_EQ(readFile(f + frameName(n)), readFile(f + frameName(n + 1))) << n;
}

TEST_F(TyingCli, GoldenKeyframes) {
  ASSERT_EQ(result_.exitCode, 0) << result_.err;
  // The straight string fed towards the first finger, half way, and the tied overhand.
  for (int n : {0, 12, 23}) {
    auto img = render::readPng(whole_ + "/frames/" + frameName(n));
    ASSERT_TRUE(img.ok());
    knot::test::checkAnimationGolden("overhand-fold-sliding-" + frameName(n).substr(0, 4), *img,
                                     std::string("knotbench ") + kTie);
  }
}

TEST_F(TyingCli, TwoHalvesEqualTheWhole) {
  ASSERT_EQ(result_.exitCode, 0) << result_.err;
  const std::string parts = knot::test::tempDir("tying-parts");
  fs::create_directories(parts + "/frames");
  for (const char* range : {"0-11", "12-23"}) {
    auto r = runKnotbench(std::string(kTie) + " --frames " + range + " -o " +
                          quoted(parts + "/frames/%04d.png"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  for (int n = 0; n < kFrames; ++n)
    EXPECT_EQ(readFile(parts + "/frames/" + frameName(n)), readFile(whole_ + "/frames/" + frameName(n))) << n;
}

TEST_F(TyingCli, ScriptAnimateMatchesTheCli) {
  ASSERT_EQ(result_.exitCode, 0) << result_.err;
  const std::string dir = knot::test::tempDir("tying-script");
  fs::create_directories(dir + "/f");
  std::ofstream(dir + "/tie.kb") << "knot overhand\n"
                                    "layout paper\n"
                                    "size 160x120\n"
                                    "animate fold-sliding \"f/%04d.png\" duration=0.8 frames=20-23\n";
  auto r = runKnotbench("run " + quoted(dir + "/tie.kb") + " --out " + quoted(dir));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("fold-sliding: certified ("), std::string::npos) << r.err;
  EXPECT_EQ(listDir(dir + "/f"), (std::vector<std::string>{"0020.png", "0021.png", "0022.png", "0023.png"}));
  for (int n = 20; n <= 23; ++n)
    EXPECT_EQ(readFile(dir + "/f/" + frameName(n)), readFile(whole_ + "/frames/" + frameName(n))) << n;
}

// Golden keyframes of the other motions: start, middle and end of a 12-frame animation
// (6_3: a weave with two weaving sequences, so two re-grasps).
struct MotionCase {
  const char* knot;
  const char* motion;
};

void PrintTo(const MotionCase& c, std::ostream* os) { *os << c.knot << " " << c.motion; }

class TyingMotionGoldens : public ::testing::TestWithParam<MotionCase> {};

TEST_P(TyingMotionGoldens, Keyframes) {
  const MotionCase c = GetParam();
  const std::string dir = knot::test::tempDir(std::string("tying-") + c.knot + "-" + c.motion);
  fs::create_directories(dir + "/f");
  const std::string cmd = std::string("animate ") + c.knot + " --layout paper --motion " + c.motion +
                          " --duration 0.4 --size 160x120 --progress=none";
  auto r = runKnotbench(cmd + " -o " + quoted(dir + "/f/%04d.png"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find(std::string(c.motion) + ": certified ("), std::string::npos) << r.err;
  EXPECT_EQ(listDir(dir + "/f").size(), 12u);
  for (int n : {0, 6, 11}) {
    auto img = render::readPng(dir + "/f/" + frameName(n));
    ASSERT_TRUE(img.ok());
    knot::test::checkAnimationGolden(std::string(c.knot) + "-" + c.motion + "-" + frameName(n).substr(0, 4), *img,
                                     "knotbench " + cmd);
  }
}

INSTANTIATE_TEST_SUITE_P(Motions, TyingMotionGoldens,
                         ::testing::Values(MotionCase{"overhand", "fold-fixed"}, MotionCase{"double-coin", "weave"},
                                           MotionCase{"6_3", "weave"}, MotionCase{"7_1", "untangle"}),
                         [](const ::testing::TestParamInfo<MotionCase>& info) {
                           std::string n = std::string(info.param.knot) + "_" + info.param.motion;
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

TEST(TyingCliJson, TheCertifiedMotionAsJson) {
  const std::string dir = knot::test::tempDir("tying-json");
  fs::create_directories(dir + "/f");
  auto r = runKnotbench("animate overhand --layout paper --motion fold-sliding --frames 2 --size 64x48 -o " +
                        quoted(dir + "/f/%04d.png") + " --motion-json " + quoted(dir + "/m.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("wrote " + dir + "/m.json (the certified motion)"), std::string::npos) << r.err;
  const std::string cli = readFile(dir + "/m.json");
  for (const char* key : {"\"fps\"", "\"target_code\": \"1+ 2- 3+ 1- 2+ 3-\"", "\"links\": 5", "\"fingers_used\": 6",
                          "\"regrasps\": 0", "\"frames\"", "\"chain\"", "\"holding\""})
    EXPECT_NE(cli.find(key), std::string::npos) << key;
  // The script's `export motion` and `knotbench motion` write the same motion.
  std::ofstream(dir + "/m.kb") << "knot overhand\nlayout paper\nexport motion fold-sliding \"s.json\"\n";
  auto s = runKnotbench("run " + quoted(dir + "/m.kb") + " --out " + quoted(dir));
  ASSERT_EQ(s.exitCode, 0) << s.err;
  EXPECT_EQ(readFile(dir + "/s.json"), cli);
  auto m = runKnotbench("motion overhand --layout paper --motion fold-sliding -o " + quoted(dir + "/c.json"));
  ASSERT_EQ(m.exitCode, 0) << m.err;
  EXPECT_EQ(readFile(dir + "/c.json"), cli);
  // Camera motions have no motion to write.
  auto orbit = runKnotbench("animate overhand --motion orbit -o " + quoted(dir + "/o.mp4") + " --motion-json " +
                            quoted(dir + "/o.json"));
  EXPECT_EQ(orbit.exitCode, 2);
  EXPECT_NE(orbit.err.find("the motion JSON needs a tying motion"), std::string::npos) << orbit.err;
  std::ofstream(dir + "/bad.kb") << "knot overhand\nexport motion fold-slidng \"s.json\"\n";
  auto bad = runKnotbench("check " + quoted(dir + "/bad.kb"));
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("bad.kb:2:"), std::string::npos) << bad.err;
}

TEST(TyingCliErrors, ErrorsComeBeforeAnyFile) {
  const std::string dir = knot::test::tempDir("tying-errors");
  // A code no diagram realizes (one end trapped in a loop): an input error, and no file.
  auto weave =
      runKnotbench("animate '1+ 2- 1- 2+' --motion weave --frames 4 --size 64x48 -o " + quoted(dir + "/w.mp4"));
  EXPECT_EQ(weave.exitCode, 2) << weave.err;
  EXPECT_NE(weave.err.find("no planar diagram"), std::string::npos) << weave.err;
  // A bad motion parameter is caught before the knot is laid out.
  auto hold = runKnotbench("animate overhand --motion fold-sliding --hold -1 --size 64x48 -o " + quoted(dir + "/h.mp4"));
  EXPECT_EQ(hold.exitCode, 2) << hold.err;
  EXPECT_NE(hold.err.find("hold must be between 0 and 3600 seconds"), std::string::npos) << hold.err;
  auto orbitParam = runKnotbench("animate overhand --motion fold-sliding --factor 2 -o " + quoted(dir + "/f.mp4"));
  EXPECT_EQ(orbitParam.exitCode, 2) << orbitParam.err;
  EXPECT_NE(orbitParam.err.find("motion 'fold-sliding' has no parameter 'factor' (it takes angle, hold, closing, framing)"),
            std::string::npos)
      << orbitParam.err;
  auto framing = runKnotbench("animate overhand --motion fold-sliding --framing wide -o " + quoted(dir + "/w.mp4"));
  EXPECT_EQ(framing.exitCode, 2) << framing.err;
  EXPECT_NE(framing.err.find("--framing takes work, follow or stage"), std::string::npos) << framing.err;
  // A tying motion draws the rope it certified, straight between fingers: --smooth changed
  // no pixel (the overhand's woven frames were the same bytes with it and without), and an
  // option that does not apply is an error (docs/cli.md). In a script too.
  auto smooth = runKnotbench("animate overhand --motion weave --smooth --size 64x48 -o " + quoted(dir + "/s.mp4"));
  EXPECT_EQ(smooth.exitCode, 2) << smooth.err;
  EXPECT_NE(smooth.err.find("the smooth lift"), std::string::npos) << smooth.err;
  const std::string scriptDir = knot::test::tempDir("tying-errors-script");
  std::ofstream(scriptDir + "/s.kb") << "knot overhand\nlift smooth\nsize 64 48\nanimate fold-fixed \"s.mp4\"\n";
  auto script = runKnotbench("run " + quoted(scriptDir + "/s.kb") + " --out " + quoted(dir));
  EXPECT_EQ(script.exitCode, 2) << script.err;
  EXPECT_NE(script.err.find("the smooth lift"), std::string::npos) << script.err;
  EXPECT_TRUE(listDir(dir).empty());
}

// Pixels on the image's top, left and right borders (the captions are at the bottom) that
// are rope-coloured: saturated, where the grid is grey and the background white.
int ropeOnBorder(const render::Image& img) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      if (x > 1 && y > 1 && x + 2 < img.width) continue;
      const std::uint8_t* p = img.at(x, y);
      n += std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 25;
    }
  return n;
}

TEST(TyingCliFraming, FollowKeepsTheWholeStringInViewStageKeepsTheKnot) {
  const std::string dir = knot::test::tempDir("tying-framing");
  for (const char* framing : {"follow", "stage"}) {
    fs::create_directories(dir + "/" + framing);
    auto r = runKnotbench(std::string(kTie) + " --framing " + framing + " -o " + quoted(dir + "/" + framing + "/%04d.png"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  for (int n : {0, 8}) {
    auto follow = render::readPng(dir + "/follow/" + frameName(n));
    auto stage = render::readPng(dir + "/stage/" + frameName(n));
    ASSERT_TRUE(follow.ok() && stage.ok());
    // The straight string of the start runs out of the stage's picture, not out of the
    // followed one.
    EXPECT_EQ(ropeOnBorder(*follow), 0) << n;
    EXPECT_GT(ropeOnBorder(*stage), 0) << n;
  }
  // Once tied and held, the followed camera has closed in on the knot: both show it whole.
  auto last = render::readPng(dir + "/follow/" + frameName(kFrames - 1));
  ASSERT_TRUE(last.ok());
  EXPECT_EQ(ropeOnBorder(*last), 0);
  // The script's framing=stage is the CLI's --framing stage.
  std::ofstream(dir + "/f.kb") << "knot overhand\nlayout paper\nsize 160x120\n"
                                  "animate fold-sliding duration=0.8 framing=stage progress=none \"s/%04d.png\"\n";
  auto s = runKnotbench("run " + quoted(dir + "/f.kb") + " --out " + quoted(dir));
  ASSERT_EQ(s.exitCode, 0) << s.err;
  EXPECT_EQ(readFile(dir + "/s/" + frameName(5)), readFile(dir + "/stage/" + frameName(5)));
  std::ofstream(dir + "/bad.kb") << "knot overhand\nanimate fold-sliding framing=wide \"b.mp4\"\n";
  auto bad = runKnotbench("check " + quoted(dir + "/bad.kb"));
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("bad.kb:2:"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace knot::app
