// The long sweep of tying motions over random realizable codes (not part of ctest):
// every code of tests/support's sweep cases (three families, seeded) goes through the
// pipeline's planMotionFor for each motion, and the program prints one line per plan and
// a summary per size and motion (certified, refused, bugs, CPU time), the table
// docs/motions.md quotes.
//
// usage: build/tests/bench/motion_sweep [--sizes 5,10,20,40,60,80,100] [--per-family 2]
//                                       [--motions fold-sliding,fold-fixed,weave,untangle]
//                                       [--family walk|long|box] [--seed N] [--codes]
// --family and --seed keep only those cases; --codes prints each case's code. A refusal
// is printed whole: the reason of every layout tried.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/pipeline/pipeline.hpp"
#include "bench/bench_cpu.hpp"
#include "support/random_knots.hpp"

namespace {

using namespace knot;

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty()) out.push_back(part);
  return out;
}

struct Tally {
  int certified = 0, refused = 0, bugs = 0;
  double cpu = 0, worst = 0;
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes = {5, 10, 20, 40, 60, 80, 100};
  int perFamily = 2;
  std::vector<std::string> motions = {"fold-sliding", "fold-fixed", "weave", "untangle"};
  std::string family;
  long seed = -1;
  bool codes = false;
  for (int i = 1; i < argc; i += 2) {
    const std::string opt = argv[i], val = i + 1 < argc ? argv[i + 1] : "";
    if (opt == "--codes") {
      codes = true;
      --i;
    } else if (opt == "--family") {
      family = val;
    } else if (opt == "--seed") {
      seed = std::atol(val.c_str());
    } else if (opt == "--sizes") {
      sizes.clear();
      for (const std::string& s : split(val)) sizes.push_back(std::atoi(s.c_str()));
    } else if (opt == "--per-family") {
      perFamily = std::atoi(val.c_str());
    } else if (opt == "--motions") {
      motions = split(val);
    } else {
      std::cerr << "unknown option " << opt << "\n";
      return 2;
    }
  }
  if (seed > perFamily) perFamily = static_cast<int>(seed);
  std::map<std::pair<int, std::string>, Tally> tally;
  for (const test::SweepCase& c : test::sweepCases(sizes, perFamily)) {
    if (!family.empty() && family != test::randomFamilyName(c.family)) continue;
    if (seed >= 0 && static_cast<std::uint64_t>(seed) != c.seed) continue;
    const test::RandomKnot knot = test::randomKnot(c);
    if (codes) std::printf("%s: %s\n", c.label().c_str(), knot.code.toString().c_str());
    core::BuildSpec spec;
    spec.knot.code = knot.code;
    spec.knot.text = knot.code.toString();
    for (const std::string& name : motions) {
      auto kind = core::parseMotionKind(name);
      if (!kind) {
        std::cerr << kind.error().message << "\n";
        return 2;
      }
      const double t0 = knot::bench::processCpuSeconds();
      auto m = core::planMotionFor(spec, core::MotionSpec{*kind, 30});
      const double cpu = knot::bench::processCpuSeconds() - t0;
      Tally& t = tally[{c.crossings, name}];
      t.cpu += cpu;
      t.worst = std::max(t.worst, cpu);
      std::printf("%-22s %-12s %7.2f s  ", c.label().c_str(), name.c_str(), cpu);
      if (m) {
        ++t.certified;
        std::printf("certified: %zu states, %d links, %d re-grasps, %zu tries, layout %s\n",
                    m->planned.statesChecked, m->planned.motion.links, m->planned.motion.regrasps,
                    m->attempts.size(), core::layoutMethodName(m->build.layout));
      } else {
        const bool bug = m.error().kind == core::ErrorKind::Internal || m.error().kind == core::ErrorKind::Runtime;
        ++(bug ? t.bugs : t.refused);
        std::printf("%s: %s\n", bug ? "BUG" : "refused", m.error().message.c_str());
      }
      std::fflush(stdout);
    }
  }
  std::printf("\n| k | motion | certified | refused | bugs (exit 3) | mean CPU | worst CPU |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- |\n");
  for (int k : sizes)
    for (const std::string& name : motions) {
      const Tally& t = tally[{k, name}];
      const int n = t.certified + t.refused + t.bugs;
      if (n == 0) continue;
      std::printf("| %d | %s | %d of %d | %d | %d | %.2f s | %.2f s |\n", k, name.c_str(), t.certified, n, t.refused,
                  t.bugs, t.cpu / n, t.worst);
    }
  return 0;
}
