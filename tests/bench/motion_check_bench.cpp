// The motion certificate (certifyMotion) culled by sweep and prune against the brute
// force that tests every pair, interleaved in the same run on the same motions: catalog
// knots (paper layout) and fold-sliding motions of random knots (balanced layout, corners
// sharper than 40° rounded). Each iteration certifies the motion both ways; the counters
// give the CPU time of each and their ratio.
// Run: build/tests/bench/motion_check_bench  (figures in docs/performance.md)
#include <benchmark/benchmark.h>

#include <functional>
#include <map>
#include <string>

#include "core/weave/align.hpp"
#include "core/codes/catalog.hpp"
#include "core/diagram/layout_balanced.hpp"
#include "core/diagram/layout_paper.hpp"
#include "core/diagram/lift.hpp"
#include "core/motion/motion_fold.hpp"
#include "core/motion/motion_weave.hpp"
#include "bench/bench_cpu.hpp"
#include "bench/bench_main.hpp"
#include "support/random_knots.hpp"
#include "core/weave/weaving.hpp"

namespace {

using namespace knot::core;

constexpr double kFps = 30;

// A named motion, planned once outside the timings.
struct Case {
  std::string label;
  std::function<Result<Motion>()> make;
};

Result<Lift> paperLift(const char* name) {
  auto knot = resolveKnot(name);
  if (!knot) return knot.error();
  auto d = layoutPaper(knot->code.open);
  if (!d) return d.error();
  return liftPolygonal(d.value());
}

Result<Motion> weaveOf(const char* name) {
  auto knot = resolveKnot(name);
  if (!knot) return knot.error();
  auto d = layoutPaper(knot->code.open);
  if (!d) return d.error();
  const WeaveResult w = weaveBest(knot->code.open);
  auto a = alignDiagram(d.value(), w);
  if (!a) return a.error();
  return weaveMotion(a.value(), w);
}

Result<Motion> randomFold(int crossings) {
  const auto k = knot::test::randomKnot(crossings, 1);
  auto d = layoutBalanced(k.code);
  if (!d) return d.error();
  auto l = liftPolygonal(d.value());
  if (!l) return l.error();
  auto rounded = cutAcuteCorners(l.value(), 40);
  if (!rounded) return rounded.error();
  return foldSliding(rounded.value());
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"8_18 fold-sliding",
       [] {
         auto l = paperLift("8_18");
         return l ? foldSliding(l.value()) : Result<Motion>(l.error());
       }},
      {"8_18 weave", [] { return weaveOf("8_18"); }},
      {"9_1 fold-sliding",
       [] {
         auto l = paperLift("9_1");
         return l ? foldSliding(l.value()) : Result<Motion>(l.error());
       }},
      {"overhand fold-fixed",
       [] {
         auto l = paperLift("overhand");
         return l ? foldFixedCertified(l.value(), kFps) : Result<Motion>(l.error());
       }},
      {"random k=10 fold-sliding", [] { return randomFold(10); }},
      {"random k=30 fold-sliding", [] { return randomFold(30); }},
  };
  return all;
}

const Motion* motionFor(std::size_t i, std::string& error) {
  static std::map<std::size_t, Result<Motion>> cache;
  auto it = cache.find(i);
  if (it == cache.end()) it = cache.emplace(i, cases()[i].make()).first;
  if (!it->second) {
    error = it->second.error().message;
    return nullptr;
  }
  return &it->second.value();
}

void BM_CertifyMotion(benchmark::State& state) {
  const std::size_t i = static_cast<std::size_t>(state.range(0));
  std::string error;
  const Motion* m = motionFor(i, error);
  if (!m) {
    state.SkipWithError(error.c_str());
    return;
  }
  double culledCpu = 0, bruteCpu = 0;
  std::size_t states = 0, culledTests = 0, bruteTests = 0, segments = 0;
  for (const auto& p : m->phases) segments = std::max(segments, p.state(1).chain.size() - 1);
  for (auto _ : state) {
    MotionCheckOptions opt;
    const double t0 = knot::bench::threadCpuSeconds();
    auto culled = certifyMotion(*m, kFps, opt);
    const double t1 = knot::bench::threadCpuSeconds();
    opt.cull = false;
    auto brute = certifyMotion(*m, kFps, opt);
    const double t2 = knot::bench::threadCpuSeconds();
    if (!culled || !brute || culled->statesChecked != brute->statesChecked ||
        culled->minClearance != brute->minClearance) {
      state.SkipWithError(culled ? "culled and brute force disagree" : culled.error().message.c_str());
      return;
    }
    culledCpu += t1 - t0;
    bruteCpu += t2 - t1;
    state.SetIterationTime(t1 - t0);
    states = culled->statesChecked;
    culledTests = culled->distanceTests;
    bruteTests = brute->distanceTests;
  }
  state.counters["segments"] = double(segments);
  state.counters["states"] = double(states);
  state.counters["culled_ms"] = 1e3 * culledCpu / double(state.iterations());
  state.counters["brute_ms"] = 1e3 * bruteCpu / double(state.iterations());
  state.counters["ratio"] = bruteCpu / culledCpu;
  state.counters["tests_ratio"] = double(bruteTests) / double(culledTests);
  state.SetLabel(cases()[i].label);
}

BENCHMARK(BM_CertifyMotion)->DenseRange(0, 5)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

KNOT_BENCHMARK_MAIN()
