// Layout and certificate on random realizable codes of 10 … 10 000 crossings.
// Run: build/tests/bench/layout_bench (figures in docs/performance.md).
#include <benchmark/benchmark.h>

#include "bench/bench_main.hpp"

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/box_intersection_d.h>

#include <map>

#include "core/pipeline/pipeline.hpp"
#include "core/diagram/certificate.hpp"
#include "core/diagram/layout_balanced.hpp"
#include "core/diagram/lift.hpp"
#include "support/random_knots.hpp"

namespace {

using knot::test::RandomKnot;

// One generated knot per crossing count (seed 1), made once, outside the timings.
const RandomKnot& knotFor(int k) {
  static std::map<int, RandomKnot> cache;
  auto it = cache.find(k);
  if (it == cache.end()) it = cache.emplace(k, knot::test::randomKnot(k, 1)).first;
  return it->second;
}

void setCounters(benchmark::State& state, std::size_t vertices) {
  state.counters["k"] = static_cast<double>(state.range(0));
  state.counters["vertices"] = static_cast<double>(vertices);
  state.SetComplexityN(state.range(0));
}

// Baseline: the same candidate pairs (box intersection) with plain double orientation
// tests, counting crossings only: no exactness, no order, no checks.
int floatCrossingCount(const std::vector<Eigen::Vector2d>& v) {
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
  std::vector<Box> boxes;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    boxes.emplace_back(CGAL::Bbox_2(std::min(v[i].x(), v[i + 1].x()), std::min(v[i].y(), v[i + 1].y()),
                                    std::max(v[i].x(), v[i + 1].x()), std::max(v[i].y(), v[i + 1].y())),
                       i);
  }
  auto orient = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    const double d = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    return (d > 0) - (d < 0);
  };
  int count = 0;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
    std::size_t i = a.info(), j = b.info();
    if (i > j) std::swap(i, j);
    if (j < i + 2) return;
    if (orient(v[i], v[i + 1], v[j]) * orient(v[i], v[i + 1], v[j + 1]) < 0 &&
        orient(v[j], v[j + 1], v[i]) * orient(v[j], v[j + 1], v[i + 1]) < 0)
      ++count;
  });
  return count;
}

// The generator's projection: few long segments, many crossings inside each.
void BM_CertifyProjection(benchmark::State& state) {
  const RandomKnot& knot = knotFor(static_cast<int>(state.range(0)));
  const auto p = knot.projection();
  for (auto _ : state) {
    auto d = knot::core::certifyDiagram(knot.code, p, "random");
    if (!d) state.SkipWithError(d.error().message.c_str());
    benchmark::DoNotOptimize(d);
  }
  setCounters(state, p.size());
}

// Baseline for BM_CertifyProjection, on the same polyline.
void BM_FloatCountProjection(benchmark::State& state) {
  const RandomKnot& knot = knotFor(static_cast<int>(state.range(0)));
  const auto p = knot.projection();
  for (auto _ : state) {
    const int c = floatCrossingCount(p);
    if (c != knot.code.crossingCount()) state.SkipWithError("float count disagrees");
    benchmark::DoNotOptimize(c);
  }
  setCounters(state, p.size());
}

// Crossings moved to shared vertices, as the paper's construction (and a layout) places
// them: 2k more vertices, short segments, every crossing decided by interleaving.
void BM_CertifyCrossingsAtVertices(benchmark::State& state) {
  const RandomKnot& knot = knotFor(static_cast<int>(state.range(0)));
  const auto p = knot.crossingsAtVertices();
  for (auto _ : state) {
    auto d = knot::core::certifyDiagram(knot.code, p, "random");
    if (!d) state.SkipWithError(d.error().message.c_str());
    benchmark::DoNotOptimize(d);
  }
  setCounters(state, p.size());
}

// Baseline for BM_CertifyCrossingsAtVertices (counts 0: crossings at vertices are not
// proper crossings to a plain float test; the work is the same candidate scan).
void BM_FloatCountCrossingsAtVertices(benchmark::State& state) {
  const RandomKnot& knot = knotFor(static_cast<int>(state.range(0)));
  const auto p = knot.crossingsAtVertices();
  for (auto _ : state) benchmark::DoNotOptimize(floatCrossingCount(p));
  setCounters(state, p.size());
}

// Theorem 11 lift of the crossings-at-vertices diagram, with its lift certificate.
void BM_LiftPolygonalCrossingsAtVertices(benchmark::State& state) {
  const RandomKnot& knot = knotFor(static_cast<int>(state.range(0)));
  auto d = knot::core::certifyDiagram(knot.code, knot.crossingsAtVertices(), "random");
  if (!d) {
    state.SkipWithError(d.error().message.c_str());
    return;
  }
  for (auto _ : state) {
    auto l = knot::core::liftPolygonal(*d);
    if (!l) state.SkipWithError(l.error().message.c_str());
    benchmark::DoNotOptimize(l);
  }
  setCounters(state, d->vertices.size());
}

// The balanced layout from the code alone: embedding, Tutte placement, relaxation, bend
// removal and its certificate.
void BM_LayoutBalanced(benchmark::State& state) {
  const RandomKnot& knot = knotFor(static_cast<int>(state.range(0)));
  std::size_t vertices = 0;
  for (auto _ : state) {
    auto d = knot::core::layoutBalanced(knot.code);
    if (!d) {
      state.SkipWithError(d.error().message.c_str());
      break;
    }
    vertices = d->vertices.size();
    benchmark::DoNotOptimize(d);
  }
  setCounters(state, vertices);
}

// The certificate alone on the balanced layout's polyline (measured apart from the layout).
void BM_CertifyBalanced(benchmark::State& state) {
  const RandomKnot& knot = knotFor(static_cast<int>(state.range(0)));
  auto layout = knot::core::layoutBalanced(knot.code);
  if (!layout) {
    state.SkipWithError(layout.error().message.c_str());
    return;
  }
  for (auto _ : state) {
    auto d = knot::core::certifyDiagram(knot.code, layout->vertices, "balanced");
    if (!d) state.SkipWithError(d.error().message.c_str());
    benchmark::DoNotOptimize(d);
  }
  setCounters(state, layout->vertices.size());
}

// Everything `knotbench analyze` computes: realizability, balanced layout with its
// certificate, Theorem 11 lift with its certificate (core/pipeline: build).
void BM_AnalyzeBalanced(benchmark::State& state) {
  const RandomKnot& knot = knotFor(static_cast<int>(state.range(0)));
  std::size_t vertices = 0;
  knot::core::BuildSpec spec;
  spec.knot.code = knot.code;
  spec.layout.method = knot::core::LayoutMethod::Balanced;
  for (auto _ : state) {
    auto r = knot::core::build(spec);
    if (!r) {
      state.SkipWithError(r.error().message.c_str());
      break;
    }
    vertices = r->diagram.vertices.size();
    benchmark::DoNotOptimize(r);
  }
  setCounters(state, vertices);
}

#define KNOT_SIZES RangeMultiplier(10)->Range(10, 10000)->Unit(benchmark::kMillisecond)->Complexity()
BENCHMARK(BM_CertifyProjection)->KNOT_SIZES;
BENCHMARK(BM_FloatCountProjection)->KNOT_SIZES;
BENCHMARK(BM_CertifyCrossingsAtVertices)->KNOT_SIZES;
BENCHMARK(BM_FloatCountCrossingsAtVertices)->KNOT_SIZES;
BENCHMARK(BM_LiftPolygonalCrossingsAtVertices)->KNOT_SIZES;
BENCHMARK(BM_LayoutBalanced)->KNOT_SIZES;
BENCHMARK(BM_CertifyBalanced)->KNOT_SIZES;
BENCHMARK(BM_AnalyzeBalanced)->KNOT_SIZES;

}  // namespace

KNOT_BENCHMARK_MAIN()
