// knotbench animate end to end (ctest label "gl"): an orbit of the double-coin lift to PNG
// frames, MP4 and GIF; frame 0 against a still render of the same camera; golden
// keyframes; determinism; a range rendered in two halves against the whole; Ctrl-C.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "app/exec/animate_render.hpp"
#include "core/base/json.hpp"
#include "core/pipeline/pipeline.hpp"
#include "render/golden.hpp"
#include "render/video_join.hpp"
#include "render/video_probe.hpp"
#include "render/scene_spec.hpp"
#include "golden_check.hpp"
#include "test_support.hpp"

namespace knot::app {
namespace {

namespace fs = std::filesystem;
using knot::test::frameName;
using knot::test::listDir;
using knot::test::quoted;
using knot::test::readFile;
using knot::test::runKnotbench;

// The animation every test here renders: 12 frames (0.4 s at 30 fps) of a full orbit,
// 160x120, with a caption from 0.1 s (frame 3) on.
constexpr int kW = 160, kH = 120, kFrames = 12;
const char* kAnim =
    "animate double-coin --layout paper --motion orbit --duration 0.4 --fps 30 --size 160x120 "
    "--caption '0.1:The double coin' --progress=none";

// `out` with the file size at the end of each "wrote" line ("…, 24 kB)") replaced by "_".
std::string withoutSizes(const std::string& out) {
  std::string r;
  std::size_t at = 0;
  while (at < out.size()) {
    std::size_t end = out.find('\n', at);
    if (end == std::string::npos) end = out.size();
    std::string line = out.substr(at, end - at);
    const std::size_t comma = line.rfind(", ");
    if (line.rfind("wrote ", 0) == 0 && comma != std::string::npos && line.size() > 2 &&
        line.compare(line.size() - 2, 2, "B)") == 0)
      line = line.substr(0, comma) + ", _)";
    r += line + (end < out.size() ? "\n" : "");
    at = end + 1;
  }
  return r;
}

// Runs the animation into `dir` with extra arguments; returns the run's result.
knot::test::RunResult animate(const std::string& dir, const std::string& extra) {
  fs::create_directories(dir + "/frames");
  return runKnotbench(std::string(kAnim) + " " + extra + " -o " + quoted(dir + "/frames/%04d.png"));
}

// The whole animation to PNG frames, MP4 and GIF, rendered once for the suite.
class AnimateCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    whole_ = knot::test::tempDir("animate-whole");
    result_ = animate(whole_, "-o " + quoted(whole_ + "/orbit.mp4") + " -o " + quoted(whole_ + "/orbit.gif"));
  }
  static std::string whole_;
  static knot::test::RunResult result_;
};
std::string AnimateCli::whole_;
knot::test::RunResult AnimateCli::result_;

TEST_F(AnimateCli, OrbitToPngMp4AndGif) {
  ASSERT_EQ(result_.exitCode, 0) << result_.err;
  // Each line ends with the size of what it wrote (the frames together).
  EXPECT_EQ(withoutSizes(result_.out), "wrote " + whole_ + "/orbit.mp4 (12 frames, 160x120, 30 fps, _)\n"
                                       "wrote " + whole_ + "/orbit.gif (12 frames, 160x120, 30 fps, _)\n"
                                       "wrote " + whole_ + "/frames/0000.png .. " + whole_ +
                                           "/frames/0011.png (12 frames, 160x120, 30 fps, _)\n");
  EXPECT_NE(result_.out.find("/orbit.gif (12 frames, 160x120, 30 fps, "), std::string::npos);
  EXPECT_EQ(result_.err, "");  // stderr is not a terminal: no progress bar
  std::vector<std::string> names;
  for (int n = 0; n < kFrames; ++n) names.push_back(frameName(n));
  EXPECT_EQ(listDir(whole_ + "/frames"), names);
  auto png = render::readPng(whole_ + "/frames/0005.png");
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png->width, kW);
  EXPECT_EQ(png->height, kH);
  for (const char* name : {"orbit.mp4", "orbit.gif"}) {
    auto probe = render::probeVideo(whole_ + "/" + name);
    ASSERT_TRUE(probe.ok()) << probe.error().message;
    EXPECT_EQ(probe->frames, kFrames) << name;
    EXPECT_EQ(probe->width, kW) << name;
    EXPECT_EQ(probe->height, kH) << name;
  }
  auto mp4 = render::probeVideo(whole_ + "/orbit.mp4");
  EXPECT_EQ(mp4->codec, "h264");
  EXPECT_NEAR(mp4->fps, 30, 1e-9);
  // The orbit turns: consecutive frames differ, and the video frames follow the PNGs.
  EXPECT_NE(readFile(whole_ + "/frames/0000.png"), readFile(whole_ + "/frames/0001.png"));
  auto decoded = render::decodeVideoFrames(whole_ + "/orbit.gif");
  ASSERT_TRUE(decoded.ok());
  for (int n : {0, 7}) {
    auto ref = render::readPng(whole_ + "/frames/" + frameName(n));
    ASSERT_TRUE(ref.ok());
    double err = 0;
    for (std::size_t i = 0; i < ref->rgba.size(); i += 4)
      for (int c = 0; c < 3; ++c) err += std::abs(int(ref->rgba[i + c]) - int((*decoded)[std::size_t(n)][i + c]));
    EXPECT_LT(err / (kW * kH * 3), 4.0) << "GIF frame " << n << " is far from PNG frame " << n;
  }
  // No temporary files are left beside the outputs.
  EXPECT_EQ(listDir(whole_), (std::vector<std::string>{"frames", "orbit.gif", "orbit.mp4"}));
}

TEST_F(AnimateCli, FrameZeroEqualsTheStillRenderOfTheSameCamera) {
  ASSERT_EQ(result_.exitCode, 0) << result_.err;
  // The same scene and camera, built from the library, rendered as a still.
  core::BuildSpec spec;
  spec.knot.text = "double-coin";
  spec.layout.method = core::LayoutMethod::Paper;
  auto built = core::build(spec);
  ASSERT_TRUE(built.ok()) << built.error().message;
  render::SceneSpec sceneSpec;
  sceneSpec.width = kW;
  sceneSpec.height = kH;
  const render::ViewOptions view = sceneSpec.viewOptions(false);
  const render::Scene scene = render::buildScene({*built, std::nullopt}, sceneSpec, render::View::Lift);
  AnimateOptions opt;
  opt.duration = 0.4;
  opt.keyframes.push_back({"The double coin", 0.1, "", 0, core::kUserTrack});
  core::CameraPose start;
  start.azimuth = view.azimuthDeg;
  start.elevation = view.elevationDeg;
  AnimationLook look;
  look.settings.width = kW;
  look.settings.height = kH;
  // The caption band takes the bottom of every frame; the picture above it is drawn for
  // the rest, and the camera fitted to that shape.
  auto early = planAnimation(opt, start);
  ASSERT_TRUE(early.ok());
  auto bands = frameBands(early->timeline, look);
  ASSERT_TRUE(bands.ok()) << bands.error().message;
  EXPECT_EQ(bands->title.height, 0);
  EXPECT_GT(bands->captionHeight, 0);
  EXPECT_EQ(bands->pictureHeight + bands->captionHeight, kH);
  auto plan = planForScene(opt, scene, start, double(kW) / bands->pictureHeight);
  ASSERT_TRUE(plan.ok());
  const render::Camera camera = frameCamera(*plan, plan->timeline.at(0), look);
  EXPECT_DOUBLE_EQ(camera.azimuthDeg, -60);
  EXPECT_DOUBLE_EQ(camera.elevationDeg, 35);
  auto renderer = render::Renderer::create(render::GlBackend::OSMesa);
  ASSERT_TRUE(renderer.ok()) << renderer.error().message;
  const render::RenderSettings picture = pictureSettings(look, *bands);
  // The top of a frame (its picture) as an image of its own.
  auto top = [&](const render::Image& frame) {
    render::Image img(kW, bands->pictureHeight);
    std::copy(frame.rgba.begin(), frame.rgba.begin() + std::ptrdiff_t(img.rgba.size()), img.rgba.begin());
    return img;
  };
  auto still = (*renderer)->render(scene, camera, picture);
  ASSERT_TRUE(still.ok()) << still.error().message;
  auto frame0 = render::readPng(whole_ + "/frames/0000.png");
  ASSERT_TRUE(frame0.ok());
  const render::GoldenComparison c = render::compareImages(top(*frame0), *still, render::GoldenTolerance{0, 0, 0});
  EXPECT_TRUE(c.exact) << c.summary;
  // Before the caption's time its band is empty: one colour, a shade darker than the
  // background.
  const render::Color band = render::bandColor(look.settings.background);
  for (int y = bands->pictureHeight; y < kH; ++y)
    for (int x = 0; x < kW; ++x) ASSERT_EQ(frame0->at(x, y)[0], std::uint8_t(std::lround(band.r * 255))) << x << "," << y;
  // Frame 3 shows the caption in the band, and its picture is the still of its camera.
  const render::Camera cam3 = frameCamera(*plan, plan->timeline.at(3), look);
  auto still3 = (*renderer)->render(scene, cam3, picture);
  auto frame3 = render::readPng(whole_ + "/frames/0003.png");
  ASSERT_TRUE(still3.ok() && frame3.ok());
  EXPECT_TRUE(render::compareImages(top(*frame3), *still3, render::GoldenTolerance{0, 0, 0}).exact);
  EXPECT_FALSE(render::compareImages(*frame3, *frame0).withinTolerance);
  int dark = 0;
  for (int y = bands->pictureHeight; y < kH; ++y)
    for (int x = 0; x < kW; ++x) dark += frame3->at(x, y)[0] < 128;
  EXPECT_GT(dark, 20);
}

// Golden keyframes, compared with the layered tolerance of render/golden.hpp. A missing
// golden fails and writes a candidate; KNOT_UPDATE_GOLDENS=missing|all writes into
// tests/golden/animate/ (never in CI), with a sidecar JSON naming the renderer.
void checkGolden(const std::string& name, const render::Image& actual) {
  knot::test::checkAnimationGolden(name, actual, std::string("knotbench ") + kAnim);
}

TEST_F(AnimateCli, GoldenKeyframes) {
  ASSERT_EQ(result_.exitCode, 0) << result_.err;
  // Frame 0 (start), 3 (the caption appears) and 6 (half way round).
  for (int n : {0, 3, 6}) {
    auto img = render::readPng(whole_ + "/frames/" + frameName(n));
    ASSERT_TRUE(img.ok());
    checkGolden("double-coin-orbit-" + frameName(n).substr(0, 4), *img);
  }
}

TEST_F(AnimateCli, TwoRendersGiveIdenticalFrames) {
  ASSERT_EQ(result_.exitCode, 0) << result_.err;
  const std::string again = knot::test::tempDir("animate-again");
  auto r = animate(again, "-o " + quoted(again + "/orbit.mp4") + " -o " + quoted(again + "/orbit.gif"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (int n = 0; n < kFrames; ++n)
    EXPECT_EQ(readFile(again + "/frames/" + frameName(n)), readFile(whole_ + "/frames/" + frameName(n))) << n;
  // The GIF and MP4 bytes are identical too (x264 runs without MB-tree, whose output
  // depended on uninitialised heap memory: docs/animation.md).
  EXPECT_TRUE(readFile(again + "/orbit.gif") == readFile(whole_ + "/orbit.gif")) << "two GIF encodes differ";
  EXPECT_TRUE(readFile(again + "/orbit.mp4") == readFile(whole_ + "/orbit.mp4")) << "two MP4 encodes differ";
}

// The encoders' output must not depend on what the heap held before: glibc fills fresh
// allocations with the MALLOC_PERTURB_ byte, so any read of uninitialised memory shows.
TEST_F(AnimateCli, EncodesDoNotDependOnHeapContents) {
  ASSERT_EQ(result_.exitCode, 0) << result_.err;
  const std::string dir = knot::test::tempDir("animate-perturb");
  const std::string frames = quoted(whole_ + "/frames/%04d.png");
  for (const char* ext : {"mp4", "webm", "gif"}) {
    std::string first;
    for (int byte : {0, 17, 170}) {
      const std::string out = dir + "/p" + std::to_string(byte) + "." + ext;
      auto r = runKnotbench("encode " + frames + " -o " + quoted(out) + " --fps 30", {},
                            "MALLOC_PERTURB_=" + std::to_string(byte));
      ASSERT_EQ(r.exitCode, 0) << r.err;
      const std::string bytes = readFile(out);
      ASSERT_FALSE(bytes.empty()) << out;
      if (first.empty()) first = bytes;
      EXPECT_TRUE(bytes == first) << ext << " encode with MALLOC_PERTURB_=" << byte << " differs";
    }
  }
  // And the MP4 of the PNG frames is the MP4 that animate wrote.
  EXPECT_TRUE(readFile(dir + "/p0.mp4") == readFile(whole_ + "/orbit.mp4"));
}

TEST_F(AnimateCli, TwoHalvesEqualTheWhole) {
  ASSERT_EQ(result_.exitCode, 0) << result_.err;
  const std::string parts = knot::test::tempDir("animate-parts");
  auto a = animate(parts, "--frames 0-5 -o " + quoted(parts + "/part-0000.mp4"));
  auto b = animate(parts, "--frames 6-11 -o " + quoted(parts + "/part-0006.mp4"));
  ASSERT_EQ(a.exitCode, 0) << a.err;
  ASSERT_EQ(b.exitCode, 0) << b.err;
  EXPECT_EQ(withoutSizes(a.out), "wrote " + parts + "/part-0000.mp4 (6 frames, 160x120, 30 fps, _)\nwrote " + parts +
                                    "/frames/0000.png .. " + parts + "/frames/0005.png (6 frames, 160x120, 30 fps, _)\n");
  // PNG parts: the same files as the whole, frame for frame.
  for (int n = 0; n < kFrames; ++n)
    EXPECT_EQ(readFile(parts + "/frames/" + frameName(n)), readFile(whole_ + "/frames/" + frameName(n))) << n;
  // PNG parts encoded once give exactly the whole MP4.
  auto enc = runKnotbench("encode " + quoted(parts + "/frames/%04d.png") + " -o " + quoted(parts + "/encoded.mp4") + " --fps 30");
  ASSERT_EQ(enc.exitCode, 0) << enc.err;
  EXPECT_EQ(enc.out, "wrote " + parts + "/encoded.mp4 (12 frames, 30 fps)\n");
  EXPECT_TRUE(readFile(parts + "/encoded.mp4") == readFile(whole_ + "/orbit.mp4")) << "encoded MP4 differs";
  // MP4 parts joined without re-encoding: every frame, in order.
  auto join = runKnotbench("join " + quoted(parts + "/part-0000.mp4") + " " + quoted(parts + "/part-0006.mp4") + " -o " +
                           quoted(parts + "/joined.mp4"));
  ASSERT_EQ(join.exitCode, 0) << join.err;
  EXPECT_EQ(join.out, "wrote " + parts + "/joined.mp4 (12 frames from 2 parts)\n");
  auto probe = render::probeVideo(parts + "/joined.mp4");
  ASSERT_TRUE(probe.ok());
  EXPECT_EQ(probe->frames, kFrames);
  auto joined = render::decodeVideoFrames(parts + "/joined.mp4");
  auto whole = render::decodeVideoFrames(whole_ + "/orbit.mp4");
  ASSERT_TRUE(joined.ok() && whole.ok());
  for (int n = 0; n < kFrames; ++n) {
    double err = 0;
    for (std::size_t i = 0; i < (*whole)[std::size_t(n)].size(); ++i)
      err += std::abs(int((*whole)[std::size_t(n)][i]) - int((*joined)[std::size_t(n)][i]));
    EXPECT_LT(err / (kW * kH * 4), 3.0) << "joined frame " << n << " is not the whole's frame " << n;
  }
}

TEST(AnimateCliKeys, KeysWithoutADistanceAreFitted) {
  // --key T:AZ:EL leaves the distance to the fit (animate --help, docs/animation.md).
  const std::string dir = knot::test::tempDir("animate-keys");
  fs::create_directories(dir + "/f");
  auto r = runKnotbench("animate overhand --layout paper --motion keys --key 0:-60:30 --key 0.2:30:60 --size 64x48 "
                        "--progress=none -o " + quoted(dir + "/f/%04d.png"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(withoutSizes(r.out), "wrote " + dir + "/f/0000.png .. " + dir + "/f/0005.png (6 frames, 64x48, 30 fps, _)\n");
  EXPECT_NE(readFile(dir + "/f/0000.png"), readFile(dir + "/f/0005.png"));
}

TEST(AnimateCliErrors, UsageAndInputErrorsExitTwo) {
  const std::string dir = knot::test::tempDir("animate-errors");
  auto odd = runKnotbench("animate double-coin --layout paper --size 161x120 --frames 2 -o " + quoted(dir + "/x.mp4"));
  EXPECT_EQ(odd.exitCode, 2);
  EXPECT_EQ(odd.err,
            "knotbench: error: MP4 (H.264 yuv420p) needs an even width and height, and 161x120 is not; use e.g. "
            "--size 160x120\n");
  auto range = runKnotbench("animate double-coin --layout paper --frames 100-199 -o " + quoted(dir + "/x.mp4"));
  EXPECT_EQ(range.exitCode, 2);
  EXPECT_NE(range.err.find("outside the animation's frames 0-119"), std::string::npos) << range.err;
  auto motion = runKnotbench("animate double-coin --layout paper --motion orbitt -o " + quoted(dir + "/x.mp4"));
  EXPECT_EQ(motion.exitCode, 2);
  EXPECT_NE(motion.err.find("unknown motion 'orbitt' (did you mean 'orbit'?)"), std::string::npos) << motion.err;
  auto format = runKnotbench("animate double-coin --layout paper -o " + quoted(dir + "/x.avi"));
  EXPECT_EQ(format.exitCode, 2);
  auto none = runKnotbench("animate double-coin");
  EXPECT_EQ(none.exitCode, 2);
  EXPECT_TRUE(listDir(dir).empty());
}

TEST(AnimateCliErrors, JsonProgressLines) {
  const std::string dir = knot::test::tempDir("animate-json");
  auto r = runKnotbench("animate double-coin --layout paper --size 64x48 --frames 3 --progress=json -o " +
                        quoted(dir + "/x.gif"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t nl; (nl = r.err.find('\n', start)) != std::string::npos; start = nl + 1)
    lines.push_back(r.err.substr(start, nl - start));
  ASSERT_EQ(lines.size(), 6u) << r.err;
  EXPECT_EQ(lines[0], "{\"event\":\"start\",\"output\":\"" + dir + "/x.gif\",\"total\":3}");
  for (int i = 1; i <= 3; ++i)
    EXPECT_EQ(lines[std::size_t(i)].rfind("{\"event\":\"frame\",\"output\":\"" + dir + "/x.gif\",\"frame\":" +
                                              std::to_string(i - 1) + ",\"done\":" + std::to_string(i) + ",",
                                          0),
              0u)
        << lines[std::size_t(i)];
  EXPECT_EQ(lines[4], "{\"event\":\"written\",\"file\":\"" + dir + "/x.gif\"}");
  EXPECT_EQ(lines[5].rfind("{\"event\":\"done\",", 0), 0u);
}

TEST(AnimateCliErrors, CtrlCStopsCleanlyAndLeavesNoVideo) {
  const std::string base = knot::test::tempDir("animate-sigint"), dir = base + "/out";
  fs::create_directory(dir);
  // A long render in the background, interrupted after it has started writing.
  const std::string cmd = "'" + std::string(KNOT_BINARY) +
                          "' animate double-coin --layout paper --size 160x120 --frames 3000 --progress=json -o " +
                          quoted(dir + "/long.mp4") + " >" + base + "/sigint.out 2>" + dir +
                          "/../sigint.err & pid=$!; "
                          "for i in $(seq 100); do grep -q '\"frame\"' " + dir +
                          "/../sigint.err 2>/dev/null && break; sleep 0.1; done; "
                          "kill -INT $pid; wait $pid; echo $? >" + base + "/sigint.rc";
  std::system(cmd.c_str());
  EXPECT_EQ(readFile(base + "/sigint.rc"), "130\n");  // 128 + SIGINT, as make and xargs expect
  const std::string err = readFile(base + "/sigint.err");
  EXPECT_NE(err.find("knotbench: error: animate: interrupted at frame"), std::string::npos) << err;
  EXPECT_NE(err.find("\"event\":\"stopped\""), std::string::npos) << err;
  EXPECT_TRUE(listDir(dir).empty()) << "left behind: " << (listDir(dir).empty() ? "" : listDir(dir)[0]);
}

}  // namespace
}  // namespace knot::app

namespace knot::app {
namespace {

TEST_F(AnimateCli, ScriptAnimateMatchesTheCli) {
  ASSERT_EQ(result_.exitCode, 0) << result_.err;
  // The same animation from a script, frames 3-5 only: the same PNG bytes as the CLI's.
  const std::string dir = knot::test::tempDir("animate-script");
  fs::create_directories(dir + "/f");
  std::ofstream(dir + "/orbit.kb") << "knot double-coin\n"
                                      "layout paper\n"
                                      "size 160x120\n"
                                      "keyframe 0.1 \"The double coin\"\n"
                                      "animate orbit \"f/%04d.png\" \"part.gif\" duration=0.4 frames=3-5\n";
  auto r = runKnotbench("run " + quoted(dir + "/orbit.kb") + " --out " + quoted(dir));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(listDir(dir + "/f"), (std::vector<std::string>{"0003.png", "0004.png", "0005.png"}));
  for (int n = 3; n <= 5; ++n)
    EXPECT_EQ(readFile(dir + "/f/" + frameName(n)), readFile(whole_ + "/frames/" + frameName(n))) << n;
  auto gif = render::probeVideo(dir + "/part.gif");
  ASSERT_TRUE(gif.ok());
  EXPECT_EQ(gif->frames, 3);
  // An error in the script leaves no output.
  std::ofstream(dir + "/bad.kb") << "knot double-coin\nlayout paper\nanimate orbit \"bad.mp4\" frames=100-199\n";
  auto bad = runKnotbench("run " + quoted(dir + "/bad.kb") + " --out " + quoted(dir));
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("bad.kb:3:1: error: frame range 100-199 is outside the animation's frames 0-119"),
            std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(dir + "/bad.mp4"));
}

}  // namespace
}  // namespace knot::app
