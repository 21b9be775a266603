// Speed of the Jones polynomial (Kauffman bracket by planar-diagram contraction).
// Run: build/tests/bench/jones_bench  (figures in docs/performance.md)

#include <benchmark/benchmark.h>

#include "bench/bench_main.hpp"

#include "core/codes/jones.hpp"
#include "core/codes/pd_code.hpp"

namespace {

using knot::core::PlanarDiagram;

// (σ1 … σ(p−1))^q: the torus knot T(p, q), (p − 1)·q crossings.
PlanarDiagram torus(int p, int q) {
  std::vector<int> w;
  for (int r = 0; r < q; ++r)
    for (int i = 1; i < p; ++i) w.push_back(i);
  return knot::core::braidClosureDiagram(p, w).value();
}

// The alternating 3-braid (σ1 σ2⁻¹)^n: the figure-eight for n = 2, a knot for n ≢ 0
// (mod 3), 2n crossings. At n = 64 (128 crossings) the coefficients overflow 64 bits,
// which the benchmark reports as an error.
PlanarDiagram alternating3(int n) {
  std::vector<int> w;
  for (int r = 0; r < n; ++r) {
    w.push_back(1);
    w.push_back(-2);
  }
  return knot::core::braidClosureDiagram(3, w).value();
}

// The alternating 4-braid (σ1 σ2⁻¹ σ3)^n, a knot for odd n; 3n crossings.
PlanarDiagram alternating4(int n) {
  std::vector<int> w;
  for (int r = 0; r < n; ++r) {
    w.push_back(1);
    w.push_back(-2);
    w.push_back(3);
  }
  return knot::core::braidClosureDiagram(4, w).value();
}

void run(benchmark::State& state, const PlanarDiagram& pd) {
  for (auto _ : state) {
    auto v = knot::core::jonesPolynomial(pd);
    if (!v) state.SkipWithError(v.error().message.c_str());
    benchmark::DoNotOptimize(v);
  }
  state.counters["crossings"] = static_cast<double>(pd.crossings.size());
}

void BM_JonesTorus(benchmark::State& state) {
  run(state, torus(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))));
}
BENCHMARK(BM_JonesTorus)->Args({2, 3})->Args({2, 17})->Args({3, 8})->Args({4, 5})->Args({5, 6})->Args({6, 7})
    ->Args({7, 8})->Args({8, 9})->Unit(benchmark::kMicrosecond);

void BM_JonesAlternating3Braid(benchmark::State& state) { run(state, alternating3(static_cast<int>(state.range(0)))); }
BENCHMARK(BM_JonesAlternating3Braid)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);

void BM_JonesAlternating4Braid(benchmark::State& state) { run(state, alternating4(static_cast<int>(state.range(0)))); }
BENCHMARK(BM_JonesAlternating4Braid)->Arg(5)->Arg(9)->Arg(17)->Unit(benchmark::kMicrosecond);

}  // namespace

KNOT_BENCHMARK_MAIN()
