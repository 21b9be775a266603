#pragma once
// CPU clocks for the benchmark programs under tests/bench (the machine they run on is
// shared, so CPU time is what they report).
#include <time.h>

namespace knot::bench {

// CPU seconds of the calling thread.
inline double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// CPU seconds of the whole process.
inline double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

}  // namespace knot::bench
