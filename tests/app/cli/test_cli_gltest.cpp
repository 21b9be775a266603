// The determinism contract of golden frames (docs/cli.md, "Determinism"), on the project's
// own suite: every frame of tests/scripts, rendered by llvmpipe, is byte-identical from run
// to run and across LP_NUM_THREADS values (0: no rendering threads; 1; 2).

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;

// Every file under `dir`, by path below it, with its bytes.
std::map<std::string, std::string> files(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      out[fs::relative(e.path(), dir).string()] = knot::test::readFile(e.path().string());
  return out;
}

TEST(TestCliGL, TheSuitesFramesAreIdenticalAcrossRunsAndThreadCounts) {
  const std::string dir = knot::test::tempDir("determinism-suite");
  const std::string config = std::string(KNOT_SOURCE_DIR) + "/knotbench.conf";
  fs::create_directories(dir + "/no-goldens");
  std::map<std::string, std::string> first;
  int n = 0;
  for (const char* threads : {"2", "0", "1", "2"}) {
    // No goldens: every frame is written as a candidate, to compare byte for byte.
    const std::string out = dir + "/out" + std::to_string(n++);
    auto r = knot::test::runKnotbench(
        "test --config '" + config + "' --golden-dir '" + dir + "/no-goldens' --out '" + out + "' -j 2", {},
        std::string("LP_NUM_THREADS=") + threads);
    EXPECT_EQ(r.exitCode, 1) << r.out << r.err;  // every golden is missing
    const auto frames = files(out);
    std::size_t pngs = 0;
    for (const auto& [name, bytes] : frames)
      pngs += name.size() > 14 && name.substr(name.size() - 14) == ".candidate.png";
    EXPECT_GE(pngs, 10u) << "too few frames rendered with LP_NUM_THREADS=" << threads;
    if (first.empty()) {
      first = frames;
      continue;
    }
    ASSERT_EQ(frames.size(), first.size());
    for (const auto& [name, bytes] : frames)
      EXPECT_TRUE(bytes == first[name]) << name << " differs with LP_NUM_THREADS=" << threads;
  }
}

}  // namespace
