// The weaving analysis at scale: what `knotbench analyze --json` and `knotbench weave`
// compute beyond the layout (WEAVE from both ends, the best cut of a closed code, ALIGN of
// the first weaving sequence with its certificates), on random codes of 10 … 10 000
// crossings of two kinds (a random walk, and long segments), T(2,n) and chains of kinks.
// The floor, measured in the same run on the same code, is `core::build`: the layout, its
// certificate and the lift, which every analysis pays first (BM_Floor, and the
// ratio_to_floor counter of each report row).
//
// Run: build/tests/bench/weave_bench (figures in docs/performance.md).
// `weave_bench --print-code=K,SEED,walk|long` prints the benchmark's random code of K
// crossings in the paper's notation and exits (to time the command line on the same codes).
#include <benchmark/benchmark.h>

#include "bench/bench_main.hpp"

#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <string>
#include <tuple>

#include "app/exec/analyze_report.hpp"
#include "app/exec/weave_report.hpp"
#include "core/pipeline/pipeline.hpp"
#include "support/random_knots.hpp"

namespace {

using knot::core::GaussCode;
using knot::test::RandomFamily;

GaussCode randomCode(int k, std::uint64_t seed, RandomFamily family) {
  knot::test::RandomKnotOptions o;
  o.family = family;
  return knot::test::randomKnot(k, seed, o).code;
}

// The inputs: 0 random walk, 1 long segments (seed 1, exactly k crossings), 2 the torus
// knot T(2, k + 1) as a DT code (closed: the best cut is searched), 3 a chain of k kinks
// (1+ 1- 2+ 2- …, open).
const std::string& input(int kind, int k) {
  static std::map<std::pair<int, int>, std::string> cache;
  auto it = cache.find({kind, k});
  if (it != cache.end()) return it->second;
  std::string text;
  if (kind <= 1) {
    text = randomCode(k, 1, kind == 0 ? RandomFamily::Walk : RandomFamily::LongSegments)
               .toString(knot::core::Notation::Paper);
  } else if (kind == 2) {
    const int n = k + 1;  // odd: a knot
    for (int i = n + 1; i <= 2 * n; i += 2) text += std::to_string(i) + " ";
    for (int i = 2; i < n; i += 2) text += std::to_string(i) + " ";
  } else {
    for (int i = 1; i <= k; ++i) text += std::to_string(i) + "+ " + std::to_string(i) + "- ";
  }
  return cache.emplace(std::make_pair(kind, k), text).first->second;
}

knot::core::BuildSpec specFor(const benchmark::State& state) {
  knot::core::BuildSpec spec;
  spec.knot.text = input(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  spec.layout.method = knot::core::LayoutMethod::Balanced;
  return spec;
}

double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

void setCounters(benchmark::State& state, const knot::core::BuildResult& b, double floorSeconds, double runSeconds) {
  state.counters["crossings"] = b.knot.code.open.crossingCount();
  state.counters["vertices"] = static_cast<double>(b.diagram.vertices.size());
  if (floorSeconds > 0) state.counters["ratio_to_floor"] = runSeconds / floorSeconds;
}

// The floor: layout, certificate and lift (what `knot` + `print` of a script compute).
void BM_Floor(benchmark::State& state) {
  const auto spec = specFor(state);
  for (auto _ : state) {
    auto b = knot::core::build(spec);
    if (!b) {
      state.SkipWithError(b.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(b);
  }
}

// `knotbench analyze CODE --json` and `knotbench weave CODE --json` without the process:
// the build, WEAVE from both ends (and the best cut), ALIGN of the first sequence with its
// readable relaxation and simplification, and the JSON. One build is timed before the loop
// (process CPU) as the floor of the ratio.
template <bool Analyze>
void BM_Report(benchmark::State& state) {
  const auto spec = specFor(state);
  const double f0 = cpuSeconds();
  auto floorBuild = knot::core::build(spec);
  const double floorSeconds = cpuSeconds() - f0;
  if (!floorBuild) {
    state.SkipWithError(floorBuild.error().message.c_str());
    return;
  }
  double total = 0;
  std::size_t runs = 0;
  for (auto _ : state) {
    const double t0 = cpuSeconds();
    auto b = knot::core::build(spec);
    if (!b) {
      state.SkipWithError(b.error().message.c_str());
      return;
    }
    knot::core::Json j = knot::core::Json::object();
    if (Analyze) j.set("analysis", knot::app::analyzeJson(knot::app::analyzeReport(*b)));
    const auto report = knot::app::makeWeaveReport(b->knot.code);
    knot::core::Json w = knot::app::weavingJson(report);
    w.set("aligned", knot::app::alignedJson(knot::core::alignBuilt(*b, knot::core::AlignSpec{0, true})));
    j.set("weaving", w);
    const std::string text = j.dump();
    benchmark::DoNotOptimize(text);
    total += cpuSeconds() - t0;
    ++runs;
  }
  setCounters(state, *floorBuild, floorSeconds, runs ? total / static_cast<double>(runs) : 0);
}

// k = 10 … 10 000 for the random codes; T(2, k + 1) and the kinks to k = 1 000 (their
// 10 000 are timed on the command line, docs/performance.md).
void sizes(benchmark::internal::Benchmark* b) {
  for (int kind = 0; kind < 4; ++kind)
    for (int k : {10, 100, 1000, 10000})
      if (kind < 2 || k <= 1000) b->Args({kind, k});
  b->ArgNames({"input", "k"})->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
}

BENCHMARK(BM_Floor)->Apply(sizes);
BENCHMARK_TEMPLATE(BM_Report, true)->Name("BM_Analyze")->Apply(sizes);
BENCHMARK_TEMPLATE(BM_Report, false)->Name("BM_Weave")->Apply(sizes);

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const char* flag = "--print-code=";
    if (std::strncmp(argv[i], flag, std::strlen(flag)) != 0) continue;
    int k = 0;
    unsigned long long seed = 0;
    char family[16] = {0};
    if (std::sscanf(argv[i] + std::strlen(flag), "%d,%llu,%15s", &k, &seed, family) != 3 || k < 0) {
      std::cerr << "weave_bench: --print-code=K,SEED,walk|long\n";
      return 2;
    }
    const RandomFamily f = std::string(family) == "long" ? RandomFamily::LongSegments : RandomFamily::Walk;
    std::cout << randomCode(k, seed, f).toString(knot::core::Notation::Paper) << '\n';
    return 0;
  }
  return knot::bench::runBenchmarks(argc, argv);
}
