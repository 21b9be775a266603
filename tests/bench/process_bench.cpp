// Whole knotbench processes, as a user runs them: the built binary started, its work done,
// its outputs written, the process ended. Each iteration runs the same command twice, as
// knotbench sets its allocator up (app/exec/process_memory.hpp) and with
// KNOT_LARGE_PAGES=0 (glibc's defaults), in alternating order, so the ratio of the two comes
// from one run. animate_session_bench, which times frames inside one process, shows no
// change: what the set-up saves lies outside the frames it times (docs/performance.md).
// Counters: s_* are wall seconds of one process, cpu_* its CPU seconds (every thread, user
// and system), sys_* the system part; ratio = s_default / s_glibc; for animations,
// fps_default is the whole process's frames a second, start-up and planning included.
// Run: build/tests/bench/process_bench (figures and commands in docs/performance.md).
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/bench_main.hpp"

extern char** environ;

namespace {

struct Job {
  const char* label;
  std::vector<std::string> args;  // after the binary; OUT is replaced by the output path
  const char* output;             // file name in the temporary folder
};

// A single picture (a teacher's export), the orbit the issue compares with POV-Ray, and
// the two README tying motions furthest from 100 times POV-Ray.
const Job kJobs[] = {
    {"render 8_18 --view lift (1280x720, a single picture)", {"render", "8_18", "--view", "lift", "-o", "OUT"}, "lift.png"},
    {"animate 8_18 --motion orbit --shadows --frames 120 --size 1280x720",
     {"animate", "8_18", "--motion", "orbit", "--shadows", "--frames", "120", "--size", "1280x720", "-o", "OUT", "--progress", "none"},
     "orbit.mp4"},
    {"animate figure-eight --motion fold-sliding --shadows --size 1280x720",
     {"animate", "figure-eight", "--motion", "fold-sliding", "--shadows", "--size", "1280x720", "-o", "OUT", "--progress", "none"},
     "fig8.mp4"},
    {"animate overhand --motion fold-sliding --shadows --size 1280x720",
     {"animate", "overhand", "--motion", "fold-sliding", "--shadows", "--size", "1280x720", "-o", "OUT", "--progress", "none"},
     "tie.mp4"},
};

const std::string& dir() {
  static const std::string d = [] {
    std::string t = (std::filesystem::temp_directory_path() / "knotbench-process-bench-XXXXXX").string();
    if (!mkdtemp(t.data())) throw std::runtime_error("cannot make a temporary folder");
    std::atexit([] { std::filesystem::remove_all(dir()); });
    return t;
  }();
  return d;
}

struct Run {
  double seconds = 0, cpu = 0, sys = 0;
  int frames = 0;  // from its note "wrote FILE (N frames, ...)"; 0 for a picture
};

double secondsOf(const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); }

// Runs the job's knotbench command in this process's environment, with KNOT_LARGE_PAGES=0
// added if `glibcDefaults`; throws if it does not exit with 0.
Run runKnotbench(const Job& job, bool glibcDefaults) {
  std::vector<std::string> argv{KNOT_BINARY};
  for (const std::string& a : job.args) argv.push_back(a == "OUT" ? dir() + "/" + job.output : a);
  std::vector<char*> cargv;
  for (std::string& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e)
    if (std::string(*e).rfind("KNOT_LARGE_PAGES=", 0) != 0) env.emplace_back(*e);
  if (glibcDefaults) env.emplace_back("KNOT_LARGE_PAGES=0");
  std::vector<char*> cenv;
  for (std::string& e : env) cenv.push_back(e.data());
  cenv.push_back(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string notes = dir() + "/notes.txt";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, notes.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int started = posix_spawn(&pid, cargv[0], &fa, nullptr, cargv.data(), cenv.data());
  posix_spawn_file_actions_destroy(&fa);
  if (started != 0) throw std::runtime_error(std::string("cannot start ") + cargv[0]);
  int status = 0;
  rusage u{};
  if (wait4(pid, &status, 0, &u) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(job.label + std::string(": knotbench did not exit with 0"));
  Run r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.sys = secondsOf(u.ru_stime);
  r.cpu = secondsOf(u.ru_utime) + r.sys;
  std::ifstream in(notes);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto wrote = text.rfind("wrote ");
  const auto at = wrote == std::string::npos ? wrote : text.find(" (", wrote);
  if (at != std::string::npos && text.compare(at + 2 + std::strspn(text.c_str() + at + 2, "0123456789"), 8, " frames,") == 0)
    r.frames = std::atoi(text.c_str() + at + 2);
  std::filesystem::remove(dir() + "/" + job.output);
  return r;
}

// Arg: the job (above).
void BM_Process(benchmark::State& state) {
  const Job& job = kJobs[state.range(0)];
  Run tuned, glibc;
  std::int64_t n = 0;
  int frames = 0;
  for (auto _ : state) {
    try {
      const bool tunedFirst = n % 2 == 0;
      for (int k = 0; k < 2; ++k) {
        const bool defaults = (k == 0) != tunedFirst;
        const Run r = runKnotbench(job, defaults);
        frames = r.frames;
        Run& sum = defaults ? glibc : tuned;
        sum.seconds += r.seconds, sum.cpu += r.cpu, sum.sys += r.sys;
      }
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
    ++n;
  }
  const double iters = double(std::max<std::int64_t>(n, 1));
  state.counters["s_default"] = tuned.seconds / iters;
  state.counters["s_glibc"] = glibc.seconds / iters;
  state.counters["cpu_default"] = tuned.cpu / iters;
  state.counters["cpu_glibc"] = glibc.cpu / iters;
  state.counters["sys_default"] = tuned.sys / iters;
  state.counters["sys_glibc"] = glibc.sys / iters;
  state.counters["ratio"] = tuned.seconds / std::max(glibc.seconds, 1e-9);
  if (frames > 0) {
    state.counters["frames"] = frames;
    state.counters["fps_default"] = frames * iters / std::max(tuned.seconds, 1e-9);
    state.counters["fps_glibc"] = frames * iters / std::max(glibc.seconds, 1e-9);
  }
  state.SetLabel(job.label);
}
BENCHMARK(BM_Process)->Arg(0)->Iterations(8)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_Process)->DenseRange(1, 3)->Iterations(3)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

KNOT_BENCHMARK_MAIN()
