// Planning and certifying the four tying motions for random realizable codes of the
// sweep's kind (tests/support: one code of each family, seed 1) at about 40 and 100
// crossings, through the pipeline as `knotbench motion` plans them. Each iteration plans
// the motion (planMotionFor: layout, targets, tries, certificate). The baseline, measured
// in the same run on the motion the plan certified, is the motion certificate without
// reuse (MotionCheckOptions::reuse = false: a broad phase per state, every candidate
// pair tested), against the certificate as the planner runs it.
// Run: build/tests/bench/motion_plan_bench  (figures in docs/performance.md)
#include <benchmark/benchmark.h>

#include <map>
#include <optional>
#include <string>
#include <tuple>

#include "core/pipeline/pipeline.hpp"
#include "bench/bench_cpu.hpp"
#include "bench/bench_main.hpp"
#include "support/random_knots.hpp"

namespace {

using namespace knot::core;

constexpr double kFps = 30;

const MotionKind kKinds[] = {MotionKind::FoldSliding, MotionKind::FoldFixed, MotionKind::Weave, MotionKind::Untangle};

// The code of one family at `crossings` (seed 1), built once.
const knot::test::RandomKnot& codeOf(int crossings, int family) {
  static std::map<std::pair<int, int>, knot::test::RandomKnot> cache;
  auto it = cache.find({crossings, family});
  if (it == cache.end())
    it = cache
             .emplace(std::make_pair(crossings, family),
                      knot::test::randomKnot({knot::test::randomFamilies()[family], crossings, 1}))
             .first;
  return it->second;
}

// Arguments: motion (index into kKinds), crossings, family (index into randomFamilies()).
void BM_PlanMotion(benchmark::State& state) {
  const MotionKind kind = kKinds[state.range(0)];
  const int crossings = static_cast<int>(state.range(1));
  const int family = static_cast<int>(state.range(2));
  const knot::test::RandomKnot& knot = codeOf(crossings, family);
  BuildSpec spec;
  spec.knot.code = knot.code;
  spec.knot.text = knot.code.toString();
  double planCpu = 0;
  std::optional<MotionBuild> last;
  std::string refusal;
  for (auto _ : state) {
    const double t0 = knot::bench::threadCpuSeconds();
    auto m = planMotionFor(spec, MotionSpec{kind, kFps});
    const double t1 = knot::bench::threadCpuSeconds();
    planCpu += t1 - t0;
    state.SetIterationTime(t1 - t0);
    if (!m) {
      if (m.error().kind == ErrorKind::Internal || m.error().kind == ErrorKind::Runtime) {
        state.SkipWithError(m.error().message.c_str());
        return;
      }
      refusal = m.error().message;
      continue;
    }
    last = std::move(m).value();
  }
  const double iterations = double(state.iterations());
  state.counters["plan_s"] = planCpu / iterations;
  state.counters["certified"] = last ? 1 : 0;
  if (last) {
    // The certified motion's certificate as the planner runs it, and the baseline.
    MotionCheckOptions reuse, fresh;
    fresh.reuse = false;
    const double t0 = knot::bench::threadCpuSeconds();
    auto a = certifyMotion(last->planned.motion, kFps, reuse);
    const double t1 = knot::bench::threadCpuSeconds();
    auto b = certifyMotion(last->planned.motion, kFps, fresh);
    const double t2 = knot::bench::threadCpuSeconds();
    if (!a || !b || a->statesChecked != b->statesChecked || a->minClearance != b->minClearance) {
      state.SkipWithError("the certificate with and without reuse disagree");
      return;
    }
    state.counters["states"] = double(a->statesChecked);
    state.counters["tries"] = double(last->attempts.size());
    state.counters["links"] = double(last->planned.motion.links);
    state.counters["certify_s"] = t1 - t0;
    state.counters["baseline_s"] = t2 - t1;
    state.counters["ratio"] = (t2 - t1) / (t1 - t0);
  }
  state.SetLabel(std::string(motionKindName(kind)) + " " + knot::test::randomFamilyName(knot::test::randomFamilies()[family]) +
                 " k=" + std::to_string(crossings) + (last ? "" : " refused: " + refusal.substr(0, 120)));
}

void motionArgs(benchmark::internal::Benchmark* b) {
  for (int kind = 0; kind < 4; ++kind)
    for (int k : {40, 100})
      for (int family = 0; family < 3; ++family) b->Args({kind, k, family});
}

BENCHMARK(BM_PlanMotion)->Apply(motionArgs)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

KNOT_BENCHMARK_MAIN()
