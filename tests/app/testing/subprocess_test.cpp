// Child processes run in parallel: their output captured whole, how each ended, at most
// `jobs` at a time, results in the order given.

#include "app/testing/subprocess.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>

#include "test_support.hpp"

namespace knot::app {
namespace {

ProcessSpec sh(const std::string& script) { return {{"/bin/sh", "-c", script}}; }

TEST(Subprocess, OutputExitCodesAndSignals) {
  const auto r = runProcesses(
      {sh("echo out; echo err >&2; exit 3"), sh("kill -TERM $$"), sh("cat"), {{"/nonexistent/program"}}}, 2);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].out, "out\n");
  EXPECT_EQ(r[0].err, "err\n");
  EXPECT_EQ(r[0].exitCode, 3);
  EXPECT_EQ(r[0].signal, 0);
  EXPECT_EQ(r[1].signal, SIGTERM);
  EXPECT_EQ(r[1].exitCode, -1);
  EXPECT_EQ(r[2].exitCode, 0);  // stdin is empty: cat ends at once
  EXPECT_EQ(r[2].out, "");
  EXPECT_NE(r[3].startError.find("cannot run '/nonexistent/program'"), std::string::npos) << r[3].startError;
}

TEST(Subprocess, LargeOutputOnBothStreamsDoesNotBlock) {
  // Far more than a pipe holds, on both streams at once.
  const auto r = runProcesses(
      {sh("head -c 3000000 /dev/zero | tr '\\0' a; head -c 2000000 /dev/zero | tr '\\0' b >&2")}, 1);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].exitCode, 0);
  EXPECT_EQ(r[0].out.size(), 3000000u);
  EXPECT_EQ(r[0].err.size(), 2000000u);
}

TEST(Subprocess, AtMostJobsRunAtOnce) {
  // Each child records how many are running when it starts, through files in a folder.
  const std::string dir = test::tempDir("jobs");
  const std::string body =
      "d=" + dir + "; touch $d/run.$$; ls $d | grep -c '^run' > $d/seen.$$; sleep 0.3; rm $d/run.$$";
  std::vector<ProcessSpec> specs(6, sh(body));
  std::size_t done = 0;
  const auto r = runProcesses(specs, 2, [&](std::size_t, const ProcessResult&) { ++done; });
  EXPECT_EQ(done, 6u);
  int most = 0;
  for (const std::string& name : test::listDir(dir)) {
    if (name.rfind("seen.", 0) != 0) continue;
    most = std::max(most, std::stoi(test::readFile(dir + "/" + name)));
  }
  EXPECT_GE(most, 1);
  EXPECT_LE(most, 2);
  for (const ProcessResult& p : r) {
    EXPECT_EQ(p.exitCode, 0) << p.err;
    EXPECT_GT(p.seconds, 0.25);
  }
}

TEST(Subprocess, StoppingEndsTheRunningAndStartsNoMore) {
  std::size_t polls = 0;
  const auto start = std::chrono::steady_clock::now();
  const auto r = runProcesses({sh("exec sleep 30"), sh("exec sleep 30"), sh("exec sleep 30")}, 1, {},
                              [&] { return ++polls > 1; });
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 20.0);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].signal, SIGTERM);
  EXPECT_EQ(r[1].startError, "not started: interrupted");
  EXPECT_EQ(r[2].startError, "not started: interrupted");
}

}  // namespace
}  // namespace knot::app
