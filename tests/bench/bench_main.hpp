#pragma once
// The benchmark programs' main: the process set up as knotbench's CLI sets itself up (the
// allocator: app/exec/process_memory.hpp; KNOT_LARGE_PAGES=0 leaves glibc's defaults, for a
// comparison in alternating runs), then Google Benchmark's usual start.
#include <benchmark/benchmark.h>

#include "app/exec/process_memory.hpp"

namespace knot::bench {

inline int runBenchmarks(int argc, char** argv) {
  knot::app::configureProcessMemory();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace knot::bench

#define KNOT_BENCHMARK_MAIN() \
  int main(int argc, char** argv) { return knot::bench::runBenchmarks(argc, argv); }
