// Animation throughput at 1280x720 with 4x MSAA: an orbit of the double-coin lift, rendered
// only, rendered and encoded to MP4 (H.264), rendered and encoded to GIF (two passes), and
// the encoders alone on pre-rendered frames. Each iteration is a whole 30-frame animation
// (encoder flush and the GIF's second pass included); the fps counter is frames per second of
// wall-clock time (llvmpipe renders in its own threads, so CPU time of this thread says little).
// Run: build/tests/bench/animate_bench (figures in docs/performance.md).
#include <benchmark/benchmark.h>

#include "bench/bench_main.hpp"

#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "app/exec/animate_render.hpp"
#include "app/exec/animation.hpp"
#include "core/pipeline/pipeline.hpp"
#include "render/scene_spec.hpp"
#include "render/renderer.hpp"

namespace {

using namespace knot;

constexpr int kFrames = 30;

// A fresh folder for the outputs.
std::string benchDir() {
  std::string t = (std::filesystem::temp_directory_path() / "knotbench-animate-bench-XXXXXX").string();
  if (!mkdtemp(t.data())) throw std::runtime_error("cannot make a temporary folder");
  return t;
}

// The scene, plan and renderer, made once outside the timings.
struct Setup {
  render::Scene scene;
  app::AnimationPlan plan;
  app::AnimationLook look;
  std::unique_ptr<render::Renderer> renderer;
  std::vector<std::vector<std::uint8_t>> frames;  // pre-rendered, for the encoder-only runs
  std::string dir = benchDir();
  std::shared_ptr<const render::Scene> sceneShared() const { return std::make_shared<const render::Scene>(scene); }
};

Setup& setup() {
  static Setup s = [] {
    Setup s;
    core::BuildSpec spec;
    spec.knot.text = "double-coin";
    spec.layout.method = core::LayoutMethod::Paper;
    auto built = core::build(spec);
    if (!built) throw std::runtime_error(built.error().message);
    const render::SceneSpec sceneSpec;  // 1280x720, 4 samples
    const render::ViewOptions view = sceneSpec.viewOptions(false);
    s.scene = render::buildScene({*built, std::nullopt}, sceneSpec, render::View::Lift);
    app::AnimateOptions opt;
    opt.frames = kFrames;
    core::CameraPose start;
    start.azimuth = view.azimuthDeg;
    start.elevation = view.elevationDeg;
    auto plan = app::planForScene(opt, s.scene, start, double(view.width) / view.height);
    if (!plan) throw std::runtime_error(plan.error().message);
    s.plan = *plan;
    s.look.settings.width = view.width;
    s.look.settings.height = view.height;
    s.look.settings.samples = 4;
    auto r = render::Renderer::create(render::GlBackend::OSMesa);
    if (!r) throw std::runtime_error(r.error().message);
    s.renderer = std::move(r).value();
    auto source = app::renderedFrames(*s.renderer, s.sceneShared(), s.plan, s.look);
    for (int n = 0; n < kFrames; ++n) s.frames.push_back(*source(s.plan.timeline.at(n)));  // also warms up
    return s;
  }();
  return s;
}

app::AnimationJob job(const std::string& output) {
  Setup& s = setup();
  app::AnimationJob j;
  j.timeline = s.plan.timeline;
  j.outputs = {output};
  j.video.width = s.look.settings.width;
  j.video.height = s.look.settings.height;
  j.progress = app::ProgressMode::None;
  return j;
}

void report(benchmark::State& state) {
  state.SetItemsProcessed(state.iterations() * kFrames);
  state.counters["fps"] = benchmark::Counter(double(state.iterations() * kFrames), benchmark::Counter::kIsRate);
}

void BM_RenderOnly(benchmark::State& state) {
  Setup& s = setup();
  auto source = app::renderedFrames(*s.renderer, s.sceneShared(), s.plan, s.look);
  for (auto _ : state)
    for (int n = 0; n < kFrames; ++n) benchmark::DoNotOptimize(source(s.plan.timeline.at(n)));
  report(state);
}

// Renders and encodes into `ext` ("mp4" or "gif").
void renderAndEncode(benchmark::State& state, const std::string& ext) {
  Setup& s = setup();
  std::ostringstream progress;
  for (auto _ : state) {
    auto r = app::runAnimation(job(s.dir + "/bench." + ext), app::renderedFrames(*s.renderer, s.sceneShared(), s.plan, s.look),
                               progress);
    if (!r) state.SkipWithError(r.error().message.c_str());
  }
  report(state);
}

// Encodes the pre-rendered frames into `ext`.
void encodeOnly(benchmark::State& state, const std::string& ext) {
  Setup& s = setup();
  std::ostringstream progress;
  auto source = [&s](const core::FrameTime& ft) -> core::Result<std::vector<std::uint8_t>> {
    return s.frames[std::size_t(ft.frame)];
  };
  for (auto _ : state) {
    auto r = app::runAnimation(job(s.dir + "/enc." + ext), source, progress);
    if (!r) state.SkipWithError(r.error().message.c_str());
  }
  report(state);
}

void BM_RenderMp4(benchmark::State& state) { renderAndEncode(state, "mp4"); }
void BM_RenderGif(benchmark::State& state) { renderAndEncode(state, "gif"); }
void BM_EncodeMp4Only(benchmark::State& state) { encodeOnly(state, "mp4"); }
void BM_EncodeGifOnly(benchmark::State& state) { encodeOnly(state, "gif"); }

BENCHMARK(BM_RenderOnly)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_RenderMp4)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_RenderGif)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_EncodeMp4Only)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_EncodeGifOnly)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

}  // namespace

KNOT_BENCHMARK_MAIN()
