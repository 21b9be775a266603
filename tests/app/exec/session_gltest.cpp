// A session's animations drawn with GL: the second rendering thread (the renderer's twin,
// render::Renderer::parallelTwin) writes the same video as one thread alone.
#include "app/exec/session.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "app/exec/animation.hpp"
#include "support/random_knots.hpp"
#include "test_support.hpp"

namespace knot::app {
namespace {

struct Rendered {
  std::string bytes;
  int threads = 0;
};

// `knotbench animate KNOT --motion M --size 192x108` into one MP4, frames `last - count + 1`
// to `last` of the animation (count 0: all), with `threads` rendering threads.
Rendered animate(const std::string& knot, const std::string& motion, int count, int threads, const std::string& dir) {
  SessionOptions options;
  options.renderer = [] { return render::Renderer::create(render::GlBackend::OSMesa); };
  Session s(options);
  s.scene().width = 192;
  s.scene().height = 108;
  s.scene().sizeGiven = true;
  KnotArgs k;
  k.spec.text = knot;
  EXPECT_TRUE(s.setKnot(k).ok());
  AnimateArgs a;
  a.options.motion = motion;
  a.outputs = {dir + "/" + std::to_string(threads) + ".mp4"};
  a.progress = ProgressMode::None;
  a.renderThreads = threads;
  auto prepared = s.prepareAnimation(a);
  if (!prepared) {
    ADD_FAILURE() << prepared.error().message;
    return {};
  }
  const int frames = prepared->job.timeline.frameCount;
  if (count > 0) prepared->job.range = core::FrameRange{frames - count, frames - 1};
  std::ostringstream progress;
  auto report = runAnimation(prepared->job, prepared->frames, progress, prepared->moreFrames);
  if (!report) {
    ADD_FAILURE() << report.error().message;
    return {};
  }
  return {test::readFile(report->files.front()), report->renderingThreads};
}

// The end of a tying motion (its last states, the hold, the closing shot beside the
// labelled diagram: every kind of frame a tying video has) and a whole orbit.
TEST(SessionAnimateGLTest, TwoRenderingThreadsWriteTheSameVideoAsOne) {
  auto probe = render::Renderer::create(render::GlBackend::OSMesa);
  ASSERT_TRUE(probe.ok()) << probe.error().message;
  if (auto twin = (*probe)->parallelTwin(); !twin) GTEST_SKIP() << "no twin here: " << twin.error().message;
  probe->reset();
  struct Case {
    const char* knot;
    const char* motion;
    int count;
  };
  for (const Case& c : {Case{"overhand", "fold-sliding", 150}, Case{"double-coin", "orbit", 0}}) {
    SCOPED_TRACE(std::string(c.knot) + " " + c.motion);
    const std::string dir = test::tempDir("sessionthreads");
    const Rendered one = animate(c.knot, c.motion, c.count, 1, dir);
    const Rendered two = animate(c.knot, c.motion, c.count, 2, dir);
    EXPECT_EQ(one.threads, 1);
    EXPECT_EQ(two.threads, 2);
    EXPECT_GT(one.bytes.size(), 1000u);
    EXPECT_TRUE(one.bytes == two.bytes) << "the two threads' video differs from one thread's";
  }
}

// Random realizable codes (tests/support/random_knots.hpp), a random walk and a chain of
// long segments, each woven and folded with fixed fingers: whole videos, every frame,
// from layouts and motions no catalog test was written for.
TEST(SessionAnimateGLTest, TwoRenderingThreadsWriteTheSameVideoAsOneForRandomCodes) {
  auto probe = render::Renderer::create(render::GlBackend::OSMesa);
  ASSERT_TRUE(probe.ok()) << probe.error().message;
  if (auto twin = (*probe)->parallelTwin(); !twin) GTEST_SKIP() << "no twin here: " << twin.error().message;
  probe->reset();
  for (test::RandomFamily family : {test::RandomFamily::Walk, test::RandomFamily::LongSegments}) {
    const test::SweepCase c{family, 8, 1};
    const std::string code = test::randomKnot(c).code.toString();
    for (const char* motion : {"weave", "fold-fixed"}) {
      SCOPED_TRACE(c.label() + " (" + code + ") " + motion);
      const std::string dir = test::tempDir("sessionthreadsrandom");
      const Rendered one = animate(code, motion, 0, 1, dir);
      const Rendered two = animate(code, motion, 0, 2, dir);
      EXPECT_EQ(one.threads, 1);
      EXPECT_EQ(two.threads, 2);
      EXPECT_GT(one.bytes.size(), 1000u);
      EXPECT_TRUE(one.bytes == two.bytes) << "the two threads' video differs from one thread's";
    }
  }
}

}  // namespace
}  // namespace knot::app
