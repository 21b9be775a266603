// Speed of the invariants and the identification: the Alexander polynomial and the
// signature (exact, modular), the Reidemeister simplification, and identify on the whole
// built-in table and on random codes. Run: build/tests/bench/identify_bench (figures in
// docs/performance.md).

#include <benchmark/benchmark.h>

#include "bench/bench_main.hpp"

#include "core/codes/alexander.hpp"
#include "core/codes/builtin_knots.hpp"
#include "core/codes/identify.hpp"
#include "core/codes/signature.hpp"
#include "support/random_knots.hpp"

namespace {

using knot::core::SignedCode;

// The alternating 3-braid (σ1 σ2⁻¹)^n, 2n crossings (a knot for n ≢ 0 mod 3).
SignedCode alternating3(int n) {
  std::vector<int> w;
  for (int r = 0; r < n; ++r) {
    w.push_back(1);
    w.push_back(-2);
  }
  return knot::core::signedCodeOfPD(knot::core::braidClosureDiagram(3, w).value()).value();
}

// A random walk knot of `crossings` crossings, simplified (what identify computes on).
SignedCode randomSimplified(int crossings) {
  auto code = knot::core::signedCodeOfOpen(knot::test::randomKnot(crossings, 7).code).value();
  return knot::core::simplify(code).code;
}

void BM_AlexanderAlternating3Braid(benchmark::State& state) {
  const SignedCode c = alternating3(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(knot::core::alexanderPolynomial(c));
  state.counters["crossings"] = c.crossingCount();
  state.counters["estimate"] = knot::core::alexanderCost(c);
}
BENCHMARK(BM_AlexanderAlternating3Braid)->Arg(10)->Arg(25)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_SignatureAlternating3Braid(benchmark::State& state) {
  const SignedCode c = alternating3(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(knot::core::knotSignature(c));
  state.counters["crossings"] = c.crossingCount();
  state.counters["estimate"] = knot::core::signatureCost(c);
}
BENCHMARK(BM_SignatureAlternating3Braid)->Arg(10)->Arg(25)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);

// Random walk knots of 300 and 1000 crossings, simplified first (to 97 and 542).
void BM_AlexanderRandom(benchmark::State& state) {
  const SignedCode c = randomSimplified(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(knot::core::alexanderPolynomial(c));
  state.counters["crossings"] = c.crossingCount();
  state.counters["estimate"] = knot::core::alexanderCost(c);
}
BENCHMARK(BM_AlexanderRandom)->Arg(300)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_SimplifyRandom(benchmark::State& state) {
  auto code =
      knot::core::signedCodeOfOpen(knot::test::randomKnot(static_cast<int>(state.range(0)), 7).code).value();
  int left = 0;
  for (auto _ : state) {
    auto s = knot::core::simplify(code);
    left = s.code.crossingCount();
    benchmark::DoNotOptimize(s);
  }
  state.counters["crossings_left"] = left;
}
BENCHMARK(BM_SimplifyRandom)->Arg(100)->Arg(300)->Arg(1000)->Unit(benchmark::kMillisecond);

// identify on every knot of the built-in table, from its PD code.
void BM_IdentifyTable(benchmark::State& state) {
  const auto& knots = knot::core::builtinKnots().value();
  for (auto _ : state)
    for (const auto& k : knots) benchmark::DoNotOptimize(knot::core::identifyCode(k.code, true));
  state.counters["knots"] = static_cast<double>(knots.size());
}
BENCHMARK(BM_IdentifyTable)->Unit(benchmark::kMillisecond);

}  // namespace

KNOT_BENCHMARK_MAIN()
