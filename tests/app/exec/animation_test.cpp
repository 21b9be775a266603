#include "app/exec/animation.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <sstream>
#include <thread>

#include "app/exec/interrupt.hpp"
#include "render/video_probe.hpp"
#include "test_support.hpp"

using namespace knot::app;
using namespace knot;
namespace fs = std::filesystem;

namespace {

// A frame source that paints each frame a grey level equal to its frame number.
FrameSource greyFrames(int w, int h, std::vector<int>* seen = nullptr) {
  return [=](const core::FrameTime& ft) -> core::Result<std::vector<std::uint8_t>> {
    if (seen) seen->push_back(ft.frame);
    std::vector<std::uint8_t> px(std::size_t(w) * h * 4, 255);
    for (std::size_t i = 0; i < px.size(); i += 4) px[i] = px[i + 1] = px[i + 2] = static_cast<std::uint8_t>(ft.frame * 5);
    return px;
  };
}

// Frames with detail that moves (a diagonal ramp sliding with the frame number), so that
// the encoders' rate control and motion search have work to do; each frame takes
// `delayMs` (so that every rendering thread gets some), and `count` counts them.
FrameSource movingRamp(int w, int h, int delayMs = 0, std::atomic<int>* count = nullptr) {
  return [=](const core::FrameTime& ft) -> core::Result<std::vector<std::uint8_t>> {
    if (delayMs > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
    if (count) ++*count;
    std::vector<std::uint8_t> px(std::size_t(w) * h * 4, 255);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        std::uint8_t* p = &px[(std::size_t(y) * w + x) * 4];
        p[0] = static_cast<std::uint8_t>((x + y + 3 * ft.frame) * 4);
        p[1] = static_cast<std::uint8_t>((x * y + ft.frame * 7) & 0xff);
        p[2] = static_cast<std::uint8_t>(((x - ft.frame) / 8 + y / 8) % 2 ? 30 : 220);
      }
    return px;
  };
}

AnimationJob job(const std::vector<std::string>& outputs, int frames) {
  AnimationJob j;
  j.timeline.fps = 10;
  j.timeline.frameCount = frames;
  j.outputs = outputs;
  j.video.width = 32;
  j.video.height = 24;
  j.progress = ProgressMode::None;
  return j;
}


}  // namespace

TEST(Animation, RendersTheRangeIntoEveryOutput) {
  const std::string dir = knot::test::tempDir("anim");
  fs::create_directory(dir + "/frames");
  AnimationJob j = job({dir + "/a.mp4", dir + "/frames/%03d.png", dir + "/a.gif"}, 40);
  j.range = core::FrameRange{10, 19};
  std::vector<int> seen;
  std::ostringstream progress;
  auto r = runAnimation(j, greyFrames(32, 24, &seen), progress);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(seen, (std::vector<int>{10, 11, 12, 13, 14, 15, 16, 17, 18, 19}));
  EXPECT_EQ(r->files.size(), 12u);
  EXPECT_EQ(r->files[1], dir + "/frames/010.png");
  ASSERT_EQ(r->summary.size(), 3u);
  // Each line ends with the bytes written, in kB here (the ten PNGs together).
  auto says = [](const std::string& line, const std::string& start) {
    return line.rfind(start, 0) == 0 && line.size() > start.size() + 4 && line.substr(line.size() - 4) == " kB)";
  };
  EXPECT_TRUE(says(r->summary[0], "wrote " + dir + "/a.mp4 (10 frames, 32x24, 10 fps, ")) << r->summary[0];
  EXPECT_TRUE(says(r->summary[1], "wrote " + dir + "/frames/010.png .. " + dir + "/frames/019.png (10 frames, 32x24, 10 fps, "))
      << r->summary[1];
  auto mp4 = render::probeVideo(dir + "/a.mp4");
  ASSERT_TRUE(mp4.ok());
  EXPECT_EQ(mp4->frames, 10);
  auto gif = render::probeVideo(dir + "/a.gif");
  ASSERT_TRUE(gif.ok());
  EXPECT_EQ(gif->frames, 10);
  EXPECT_EQ(progress.str(), "");
}

TEST(Animation, RangeOutsideTheAnimationIsAnInputError) {
  const std::string dir = knot::test::tempDir("animrange");
  AnimationJob j = job({dir + "/a.mp4"}, 40);
  j.range = core::FrameRange{30, 49};
  std::ostringstream progress;
  auto r = runAnimation(j, greyFrames(32, 24), progress);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, core::ErrorKind::Input);
  EXPECT_TRUE(knot::test::listDir(dir).empty());
}

TEST(Animation, AFailingFrameLeavesNoVideo) {
  const std::string dir = knot::test::tempDir("animfail");
  AnimationJob j = job({dir + "/a.mp4", dir + "/a.gif"}, 10);
  auto source = [](const core::FrameTime& ft) -> core::Result<std::vector<std::uint8_t>> {
    if (ft.frame == 6) return core::Error::runtime("render failed at frame 6");
    return std::vector<std::uint8_t>(32 * 24 * 4, 128);
  };
  std::ostringstream progress;
  auto r = runAnimation(j, source, progress);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "render failed at frame 6");
  EXPECT_TRUE(knot::test::listDir(dir).empty());
}

TEST(Animation, InterruptBetweenFramesStopsCleanly) {
  const std::string dir = knot::test::tempDir("animint");
  InterruptGuard guard;
  AnimationJob j = job({dir + "/a.mp4"}, 10);
  j.progress = ProgressMode::Json;
  auto source = [](const core::FrameTime& ft) -> core::Result<std::vector<std::uint8_t>> {
    if (ft.frame == 3) requestInterrupt();  // as if Ctrl-C arrived while frame 3 renders
    return std::vector<std::uint8_t>(32 * 24 * 4, 128);
  };
  std::ostringstream progress;
  auto r = runAnimation(j, source, progress);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "animate: interrupted at frame 4; no partial video was left under its final name");
  EXPECT_NE(progress.str().find("\"event\":\"stopped\""), std::string::npos);
  EXPECT_TRUE(knot::test::listDir(dir).empty());
}

TEST(Animation, BadOutputFailsBeforeRendering) {
  std::vector<int> seen;
  std::ostringstream progress;
  auto r = runAnimation(job({"/nonexistent-knotbench/x.mp4"}, 5), greyFrames(32, 24, &seen), progress);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(seen.empty());
  auto none = runAnimation(job({}, 5), greyFrames(32, 24, &seen), progress);
  ASSERT_FALSE(none.ok());
}

TEST(Animation, OverlappedEncodingWritesTheSameBytesAsSequential) {
  const int w = 96, h = 64;
  const FrameSource source = movingRamp(w, h);
  std::vector<std::string> bytes[2];
  for (int overlap = 0; overlap < 2; ++overlap) {
    const std::string dir = knot::test::tempDir(overlap ? "animoverlap" : "animseq");
    fs::create_directory(dir + "/f");
    AnimationJob j = job({dir + "/a.mp4", dir + "/a.gif", dir + "/a.webm", dir + "/f/%02d.png"}, 24);
    j.video.width = w;
    j.video.height = h;
    j.overlapEncoding = overlap == 1;
    j.queueFrames = 2;
    std::ostringstream progress;
    auto r = runAnimation(j, source, progress);
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->files.size(), 3u + 24u);
    for (const std::string& f : r->files) bytes[overlap].push_back(knot::test::readFile(f));
  }
  ASSERT_EQ(bytes[0].size(), bytes[1].size());
  for (std::size_t i = 0; i < bytes[0].size(); ++i) {
    EXPECT_GT(bytes[0][i].size(), 100u) << "file " << i;
    EXPECT_TRUE(bytes[0][i] == bytes[1][i]) << "file " << i << " differs between the sequential and overlapped paths";
  }
}

TEST(Animation, SeveralRenderingThreadsWriteTheSameBytesAsOne) {
  const int w = 64, h = 48, frames = 30;
  std::vector<std::string> bytes[2];
  std::atomic<int> byMain{0}, byOthers{0}, made{0};
  for (int many = 0; many < 2; ++many) {
    const std::string dir = knot::test::tempDir(many ? "animthreads" : "animonethread");
    fs::create_directory(dir + "/f");
    AnimationJob j = job({dir + "/a.mp4", dir + "/a.gif", dir + "/f/%02d.png"}, frames);
    j.video.width = w;
    j.video.height = h;
    j.renderThreads = many ? 3 : 1;
    j.framesForMoreThreads = 1;
    j.queueFrames = 2;
    FrameSourceMaker more;
    if (many) more = [&]() -> core::Result<FrameSource> {
      ++made;
      return movingRamp(w, h, 3, &byOthers);
    };
    std::ostringstream progress;
    auto r = runAnimation(j, movingRamp(w, h, 3, many ? &byMain : nullptr), progress, more);
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->files.size(), 2u + frames);
    for (const std::string& f : r->files) bytes[many].push_back(knot::test::readFile(f));
  }
  EXPECT_EQ(made.load(), 2);  // two more threads, a source each
  EXPECT_EQ(byMain + byOthers, frames);
  EXPECT_GT(byOthers.load(), 0);
  ASSERT_EQ(bytes[0].size(), bytes[1].size());
  for (std::size_t i = 0; i < bytes[0].size(); ++i)
    EXPECT_TRUE(bytes[0][i] == bytes[1][i]) << "file " << i << " differs between one rendering thread and three";
}

TEST(Animation, AThreadWhoseSourceCannotBeMadeLeavesItsFramesToTheOthers) {
  const std::string dir = knot::test::tempDir("animnomaker");
  AnimationJob j = job({dir + "/a.mp4"}, 12);
  j.renderThreads = 2;
  j.framesForMoreThreads = 1;
  std::atomic<int> drawn{0};
  auto more = []() -> core::Result<FrameSource> { return core::Error::runtime("no second context here"); };
  std::ostringstream progress;
  auto r = runAnimation(j, movingRamp(32, 24, 3, &drawn), progress, more);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(drawn.load(), 12);
  auto mp4 = render::probeVideo(dir + "/a.mp4");
  ASSERT_TRUE(mp4.ok());
  EXPECT_EQ(mp4->frames, 12);
}

TEST(Animation, AFrameFailingInAnotherThreadLeavesNoVideo) {
  const std::string dir = knot::test::tempDir("animotherfail");
  AnimationJob j = job({dir + "/a.mp4", dir + "/a.gif"}, 40);
  j.renderThreads = 2;
  j.framesForMoreThreads = 1;
  // Only the other thread fails, at the first frame it draws.
  auto more = []() -> core::Result<FrameSource> {
    return FrameSource([](const core::FrameTime& ft) -> core::Result<std::vector<std::uint8_t>> {
      return core::Error::runtime("the other renderer failed at frame " + std::to_string(ft.frame));
    });
  };
  std::ostringstream progress;
  auto r = runAnimation(j, movingRamp(32, 24, 3), progress, more);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message.rfind("the other renderer failed at frame ", 0), 0u) << r.error().message;
  EXPECT_TRUE(knot::test::listDir(dir).empty());
}

TEST(Animation, TheEarliestFrameThatFailsIsReportedAsWithOneThread) {
  // Every frame from 5 on fails. This thread takes frame 5 and is slow to fail it; the
  // other thread fails frame 6 first. One thread alone reports frame 5, and so must two.
  const std::string dir = knot::test::tempDir("animearliest");
  AnimationJob j = job({dir + "/a.mp4"}, 40);
  j.renderThreads = 2;
  j.framesForMoreThreads = 1;
  auto failsFrom5 = [](int delayMs) {
    return FrameSource([delayMs](const core::FrameTime& ft) -> core::Result<std::vector<std::uint8_t>> {
      if (ft.frame < 5) return std::vector<std::uint8_t>(32 * 24 * 4, 128);
      std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
      return core::Error::runtime("frame " + std::to_string(ft.frame) + " failed");
    });
  };
  // The other thread waits for frame 5 to be taken here, then takes 6.
  std::atomic<bool> fiveTaken{false};
  FrameSource mine = [&, slow = failsFrom5(200)](const core::FrameTime& ft) {
    if (ft.frame == 5) fiveTaken = true;
    return slow(ft);
  };
  auto more = [&]() -> core::Result<FrameSource> {
    while (!fiveTaken) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return failsFrom5(0);
  };
  std::ostringstream progress;
  auto r = runAnimation(j, mine, progress, more);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "frame 5 failed");
  EXPECT_TRUE(knot::test::listDir(dir).empty());
}

TEST(Animation, AJobOfFewFramesRendersInOneThread) {
  const std::string dir = knot::test::tempDir("animshort");
  for (int frames : {31, 32}) {
    AnimationJob j = job({dir + "/a" + std::to_string(frames) + ".mp4"}, frames);
    j.renderThreads = 2;
    int made = 0;
    auto more = [&]() -> core::Result<FrameSource> {
      ++made;
      return movingRamp(32, 24, 3);
    };
    std::ostringstream progress;
    auto r = runAnimation(j, movingRamp(32, 24, 3), progress, more);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(made, frames >= j.framesForMoreThreads ? 1 : 0) << frames << " frames";
    EXPECT_EQ(r->renderingThreads, made + 1) << frames << " frames";
  }
}

TEST(Animation, AFailingEncoderStopsTheOverlappedRender) {
  // A PNG sequence into a folder removed after the outputs were opened: the encoder thread's
  // first write fails, rendering stops soon after, and the error is the writer's.
  const std::string dir = knot::test::tempDir("animencfail");
  fs::create_directory(dir + "/f");
  AnimationJob j = job({dir + "/a.mp4", dir + "/f/%03d.png"}, 200);
  int rendered = 0;
  auto source = [&](const core::FrameTime&) -> core::Result<std::vector<std::uint8_t>> {
    if (rendered++ == 0) fs::remove_all(dir + "/f");
    return std::vector<std::uint8_t>(32 * 24 * 4, 128);
  };
  std::ostringstream progress;
  auto r = runAnimation(j, source, progress);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, core::ErrorKind::Runtime) << r.error().message;
  EXPECT_LT(rendered, 200);
  EXPECT_TRUE(knot::test::listDir(dir).empty());
}
