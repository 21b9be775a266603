// Whole animations as `knotbench animate` makes them (app::Session: the knot laid out and
// lifted, a tying motion planned and certified, the camera fitted, every frame rendered
// and encoded), for the README's tying motions and the double coin's orbit with
// fingertips, all with shadows and 4x MSAA. Seven ways, in the same run:
//   mode 0: end to end, encoding overlapped with rendering (the default);
//   mode 1: end to end, each frame encoded before the next is rendered (the sequential path);
//   mode 2: the same preparation and frames, rendered only (no encoder);
//   mode 3: the sequential path with x264's `medium` preset (the encoding of before);
//   mode 4: end to end, overlapped, with one rendering thread (mode 0 has two: the
//           renderer and its twin, render::Renderer::parallelTwin);
//   mode 5: end to end, overlapped, with x264's `veryfast` preset (the default before
//           `superfast`);
//   mode 6: mode 0 with the twin's rasterizer threads of its own, as many as cores
//           (LP_NUM_THREADS set for the run, so render::TwinRasterizerThreads leaves it;
//           the twin had them before).
// fps is frames per second of wall-clock time for the whole job, planning included;
// cpu_ms is the CPU time of the whole process (every thread: llvmpipe's, the encoder's,
// the caller's) per frame, and fps_2cores = 2000 / cpu_ms the rate two idle cores would
// reach if the work spread over both (on a shared machine the wall-clock fps is lower).
// And the work camera of a tying motion with the instants it keeps, and without.
// Run: build/tests/bench/animate_session_bench (figures and commands in docs/performance.md).
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "app/exec/session.hpp"
#include "bench/bench_cpu.hpp"
#include "bench/bench_main.hpp"
#include "support/scoped_env.hpp"
#include "render/motion_view.hpp"

namespace {

using namespace knot;

struct Case {
  const char* label;
  const char* knot;
  const char* motion;
};

// The README's tying motions (its gallery) and the orbit of the double coin (8_18) with a
// fingertip at every grasp vertex.
const Case kCases[] = {
    {"overhand fold-sliding", "overhand", "fold-sliding"},
    {"overhand fold-fixed", "overhand", "fold-fixed"},
    {"figure-eight fold-sliding", "figure-eight", "fold-sliding"},
    {"double-coin weave", "double-coin", "weave"},
    {"7_1 untangle", "7_1", "untangle"},
    {"8_18 orbit (fingertips)", "double-coin", "orbit"},
};

std::string benchDir() {
  std::string t = (std::filesystem::temp_directory_path() / "knotbench-session-bench-XXXXXX").string();
  if (!mkdtemp(t.data())) throw std::runtime_error("cannot make a temporary folder");
  return t;
}

const std::string& dir() {
  static const std::string d = benchDir();
  return d;
}

// A session set up as `knotbench animate KNOT --motion M --size WxH --shadows -o out.mp4` sets it up.
app::AnimateArgs sessionFor(app::Session& s, const Case& c, int height) {
  s.scene().width = height * 16 / 9;
  s.scene().height = height;
  s.scene().sizeGiven = true;
  s.scene().style.shadows = true;
  app::KnotArgs k;
  k.spec.text = c.knot;
  if (auto ok = s.setKnot(k); !ok) throw std::runtime_error(ok.error().message);
  app::AnimateArgs a;
  a.options.motion = c.motion;
  a.outputs = {dir() + "/out.mp4"};
  a.progress = app::ProgressMode::None;
  return a;
}

// Args: case, picture height (720 or 360), mode (above).
void BM_Animate(benchmark::State& state) {
  const Case& c = kCases[state.range(0)];
  const int height = int(state.range(1)), mode = int(state.range(2));
  double frames = 0, prepare = 0, cpu = 0;
  for (auto _ : state) {
    const double cpu0 = bench::processCpuSeconds();
    // Mode 6: the twin's own threads, one per core (a value the caller set comes back after).
    std::optional<test::ScopedEnv> ownThreads;
    if (mode == 6)
      ownThreads.emplace("LP_NUM_THREADS", std::to_string(std::max(1u, std::thread::hardware_concurrency())).c_str());
    app::SessionOptions options;
    options.renderer = [] { return render::Renderer::create(render::GlBackend::OSMesa); };
    app::Session s(options);
    app::AnimateArgs a = sessionFor(s, c, height);
    a.overlapEncoding = mode == 0 || mode == 4 || mode == 5 || mode == 6;
    a.renderThreads = mode == 4 ? 1 : 0;
    if (mode == 3) a.preset = "medium";
    if (mode == 5) a.preset = "veryfast";
    const auto t0 = std::chrono::steady_clock::now();
    auto prepared = s.prepareAnimation(a);
    if (!prepared) {
      state.SkipWithError(prepared.error().message.c_str());
      return;
    }
    prepare += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const core::Timeline& tl = prepared->job.timeline;
    if (mode == 2) {
      for (int n = 0; n < tl.frameCount; ++n) {
        auto px = prepared->frames(tl.at(n));
        if (!px) {
          state.SkipWithError(px.error().message.c_str());
          return;
        }
        benchmark::DoNotOptimize(px->data());
      }
    } else {
      std::ostringstream progress;
      auto r = app::runAnimation(prepared->job, prepared->frames, progress, prepared->moreFrames);
      if (!r) {
        state.SkipWithError(r.error().message.c_str());
        return;
      }
    }
    frames += tl.frameCount;
    cpu += bench::processCpuSeconds() - cpu0;
  }
  state.counters["frames"] = frames / double(state.iterations());
  state.counters["fps"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["prepare_s"] = prepare / double(state.iterations());
  state.counters["cpu_ms"] = 1e3 * cpu / std::max(frames, 1.0);
  state.counters["fps_2cores"] = 2 * std::max(frames, 1.0) / std::max(cpu, 1e-9);
  static const char* modes[] = {"overlapped", "sequential", "render only", "sequential, x264 medium",
                                "overlapped, one rendering thread", "overlapped, x264 veryfast",
                                "overlapped, the twin's own rasterizer threads"};
  state.SetLabel(std::string(c.label) + ", " + std::to_string(height * 16 / 9) + "x" + std::to_string(height) + ", " +
                 modes[mode]);
}

void animateArgs(benchmark::internal::Benchmark* b) {
  for (int c = 0; c < int(std::size(kCases)); ++c)
    for (int h : {720, 360})
      for (int mode : {0, 1, 2, 3, 4, 5, 6}) b->Args({c, h, mode});
}
BENCHMARK(BM_Animate)->Apply(animateArgs)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// The work camera (framing=work) of every frame of the overhand's fold-sliding, keeping
// the instants of its grid (arg 1, as frames do) or forgetting them before each frame
// (arg 0: what every frame computed before they were kept). The ratio is the gain.
void BM_WorkCamera(benchmark::State& state) {
  const bool keep = state.range(0) == 1;
  app::SessionOptions options;
  options.renderer = [] { return render::Renderer::create(render::GlBackend::OSMesa); };
  app::Session s(options);
  const app::AnimateArgs a = sessionFor(s, kCases[0], 720);
  auto planned = s.planMotion({core::MotionKind::FoldSliding, 30});
  if (!planned) {
    state.SkipWithError(planned.error().message.c_str());
    return;
  }
  const core::Motion& m = planned->built.planned.motion;
  const render::MotionStage stage = render::motionStage(m);
  render::Camera direction;
  const int frames = int(m.duration() * 30);
  for (auto _ : state) {
    stage.follow.forget();
    for (int n = 0; n < frames; ++n) {
      if (!keep) stage.follow.forget();
      benchmark::DoNotOptimize(stage.follow.workCamera(n / 30.0, stage, direction, 16.0 / 9));
    }
  }
  state.counters["frames"] = frames;
  state.counters["ms_per_frame"] =
      benchmark::Counter(double(frames) * 1e-3, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_WorkCamera)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

KNOT_BENCHMARK_MAIN()
