// knotbench test through the built binary, without a GL context (the recording back end
// draws the background only, so a changed background is a changed frame): passes,
// failures, script errors, parallel runs, JUnit, shards and their merge, the update policy,
// golden hygiene and the suite's config file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "app/exec/golden.hpp"
#include "app/testing/junit.hpp"
#include "app/testing/junit_check.hpp"
#include "test_support.hpp"

using knot::test::runKnotbench;

namespace {

namespace fs = std::filesystem;

const char* kRecording = "KNOT_GL_BACKEND=recording";

void write(const std::string& path, const std::string& text) {
  if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << text;
}

// A suite in a fresh folder, which is the current folder while the test runs:
//   scripts/pass.kb   two checks that pass;
//   scripts/fail.kb   two goldens that no longer match (the background changed);
//   scripts/error.kb  a passing golden, a script error, then a golden never reached.
class TestCli : public ::testing::Test {
 protected:
  void SetUp() override {
    old_ = fs::current_path();
    dir_ = knot::test::tempDir("testcli");
    fs::current_path(dir_);
    write("scripts/pass.kb", "size 40x30\nknot overhand\nexpect golden \"a.png\"\nexpect crossings=3\n");
    write("scripts/fail.kb",
          "size 40x30\nknot overhand\nstyle background=$bg\nexpect golden \"b.png\"\nexpect golden "
          "\"c.png\"\n");
    write("scripts/error.kb",
          "size 40x30\nknot overhand\nexpect golden \"a.png\"\nrendr \"x.png\"\nexpect golden \"d.png\"\n");
    // The goldens, drawn on white: fail.kb draws on red unless told otherwise.
    write("make.kb", "size 40x30\nknot overhand\nfor g in a b c d {\n  expect golden \"$g.png\"\n}\n");
    auto made = run("run make.kb --golden-dir golden --out made --update-goldens=missing");
    ASSERT_EQ(made.exitCode, 0) << made.err;
    fs::remove("make.kb");
    write("scripts/fail.kb", "set bg = red\n" + knot::test::readFile("scripts/fail.kb"));
  }
  void TearDown() override { fs::current_path(old_); }
  knot::test::RunResult run(const std::string& args) { return runKnotbench(args, {}, kRecording); }
  knot::test::RunResult test(const std::string& args) {
    return run("test " + args + " --golden-dir golden --out out");
  }
  // The last line of some output.
  static std::string last(const std::string& out) {
    const std::size_t end = out.find_last_not_of('\n');
    if (end == std::string::npos) return {};
    const std::size_t start = out.rfind('\n', end);
    return out.substr(start == std::string::npos ? 0 : start + 1,
                      end - (start == std::string::npos ? 0 : start + 1) + 1);
  }
  // A report without its times, to compare runs.
  static std::string timeless(const std::string& xml) {
    return std::regex_replace(xml, std::regex("time=\"[0-9.]+\""), "time=\"\"");
  }
  fs::path old_;
  std::string dir_;
};

TEST_F(TestCli, PassFailAndScriptErrorsAreTestCases) {
  auto r = test("scripts --junit out/junit.xml");
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;  // a script error outranks the mismatches
  const std::string mismatch =
      " does not match: 1200 pixels differ (100 %), max channel delta 216; allowed: channel delta > 3 on at "
      "most 400 "
      "pixels and 0.1 % (tolerance default)\n";
  EXPECT_EQ(r.out,
            "ERROR scripts/error.kb:4:1: unknown command 'rendr' (did you mean 'render'?)\n"
            "FAILED scripts/fail.kb:5:15: golden 'golden/b.png'" +
                mismatch + "FAILED scripts/fail.kb:6:15: golden 'golden/c.png'" + mismatch +
                "3 passed, 2 failed, 1 skipped, 1 error\n");
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(knot::test::junitProblems("out/junit.xml"), "");
  // Each script writes in a folder of its own.
  EXPECT_TRUE(fs::exists("out/fail/b.actual.png"));
  EXPECT_TRUE(fs::exists("out/fail/b.expected.png"));
  EXPECT_TRUE(fs::exists("out/fail/c.diff.png"));
  auto report = knot::app::readJUnit("out/junit.xml");
  ASSERT_TRUE(report.ok()) << report.error().message;
  ASSERT_EQ(report->size(), 3u);
  const knot::app::ScriptResult& error = (*report)[0].result;
  EXPECT_EQ(error.script, "scripts/error.kb");
  EXPECT_EQ(error.exitCode, 2);
  ASSERT_EQ(error.checks.size(), 3u);
  EXPECT_EQ(error.checks[0].status, knot::app::CheckStatus::Passed);
  EXPECT_EQ(error.checks[1].status, knot::app::CheckStatus::Error);
  EXPECT_EQ(error.checks[1].name, "error.kb");
  EXPECT_EQ(error.checks[2].status, knot::app::CheckStatus::Skipped);
  EXPECT_EQ(error.checks[2].name, "d.png");
  EXPECT_EQ(error.checks[2].message, "not run: the script stopped at scripts/error.kb:4:1");
  EXPECT_NE(error.errors.find("scripts/error.kb:4:1: error: unknown command 'rendr'"), std::string::npos);
  const knot::app::CheckResult& b = (*report)[1].result.checks[0];
  EXPECT_EQ(b.name, "b.png");
  EXPECT_EQ(b.actual, "out/fail/b.actual.png");
  EXPECT_EQ(b.update, "knotbench test scripts/fail.kb --golden-dir golden --out out --update-goldens");
}

TEST_F(TestCli, ExitCodesFollowTheWorstScript) {
  auto pass = test("scripts/pass.kb");
  EXPECT_EQ(pass.exitCode, 0) << pass.out << pass.err;
  EXPECT_EQ(pass.out, "2 passed, 0 failed\n");
  auto fail = test("scripts/pass.kb scripts/fail.kb");
  EXPECT_EQ(fail.exitCode, 1);
  EXPECT_EQ(last(fail.out), "2 passed, 2 failed");
  // --set reaches every script: on white, fail.kb passes.
  auto fixed = run("test scripts/fail.kb --golden-dir golden --out out --set bg=white");
  EXPECT_EQ(fixed.exitCode, 0) << fixed.out;
}

TEST_F(TestCli, ParallelRunsGiveTheSameResults) {
  for (int i = 0; i < 3; ++i)
    write("scripts/more" + std::to_string(i) + ".kb", knot::test::readFile("scripts/pass.kb"));
  auto one = test("scripts -j 1 --junit out/one.xml");
  auto two = test("scripts -j2 --junit out/two.xml");
  auto many = test("scripts --jobs 4 --junit out/many.xml");
  EXPECT_EQ(one.exitCode, 2);
  EXPECT_EQ(two.exitCode, 2);
  EXPECT_EQ(one.out, two.out);
  EXPECT_EQ(one.out, many.out);
  EXPECT_EQ(last(one.out), "9 passed, 2 failed, 1 skipped, 1 error");
  EXPECT_EQ(timeless(knot::test::readFile("out/one.xml")), timeless(knot::test::readFile("out/two.xml")));
  EXPECT_EQ(timeless(knot::test::readFile("out/one.xml")), timeless(knot::test::readFile("out/many.xml")));
}

TEST_F(TestCli, ShardsPartitionTheSuiteAndTheirMergeMatchesTheWholeRun) {
  for (int i = 0; i < 5; ++i)
    write("scripts/more" + std::to_string(i) + ".kb", knot::test::readFile("scripts/pass.kb"));
  auto whole = test("scripts --junit out/whole.xml");
  ASSERT_EQ(knot::test::junitProblems("out/whole.xml"), "");
  auto names = [](const std::string& path) {
    std::set<std::string> s;
    auto r = knot::app::readJUnit(path);
    EXPECT_TRUE(r.ok()) << path;
    if (r.ok())
      for (const auto& x : *r) s.insert(x.result.script);
    return s;
  };
  const std::set<std::string> all = names("out/whole.xml");
  ASSERT_EQ(all.size(), 8u);
  // By count, and by the durations of the whole run's report.
  for (const std::string& by : {std::string(), std::string(" --durations out/whole.xml")}) {
    fs::remove_all("shards");
    std::set<std::string> seen;
    std::size_t total = 0;
    for (int i = 1; i <= 3; ++i) {
      const std::string junit = "shards/" + std::to_string(i) + ".xml";
      auto s = test("scripts --shard " + std::to_string(i) + "/3 --junit " + junit + by);
      EXPECT_LE(s.exitCode, 2) << s.err;
      EXPECT_EQ(knot::test::junitProblems(junit), "");
      const std::set<std::string> mine = names(junit);
      EXPECT_FALSE(mine.empty()) << "shard " << i << by;
      total += mine.size();
      seen.insert(mine.begin(), mine.end());
    }
    EXPECT_EQ(total, all.size()) << "a script ran in two shards" << by;
    EXPECT_EQ(seen, all) << by;
    auto merged = run("test --merge-reports shards/1.xml shards/2.xml shards/3.xml --junit out/merged.xml");
    EXPECT_EQ(merged.exitCode, whole.exitCode) << merged.err;
    EXPECT_EQ(merged.out, whole.out);  // the same failure lines and the same counts
    EXPECT_EQ(knot::test::junitProblems("out/merged.xml"), "");
    EXPECT_EQ(timeless(knot::test::readFile("out/merged.xml")),
              timeless(knot::test::readFile("out/whole.xml")));
    // A folder of reports merges the same.
    auto folder = run("test --merge-reports shards");
    EXPECT_EQ(folder.out, whole.out);
  }
}

TEST_F(TestCli, MergeRefusesAReportTwiceAndAMissingShard) {
  ASSERT_LE(test("scripts --shard 1/2 --junit s/1.xml").exitCode, 2);
  ASSERT_LE(test("scripts --shard 2/2 --junit s/2.xml").exitCode, 2);
  auto twice = run("test --merge-reports s/1.xml s/1.xml");
  EXPECT_EQ(twice.exitCode, 2);
  EXPECT_NE(twice.err.find("is in both 's/1.xml' and 's/1.xml'"), std::string::npos) << twice.err;
  auto missing = run("test --merge-reports s/1.xml");
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("the reports hold 1 of the suite's 3 scripts; missing: shard 2/2"),
            std::string::npos)
      << missing.err;
  auto unreadable = run("test --merge-reports s/3.xml");
  EXPECT_EQ(unreadable.exitCode, 2);
  EXPECT_NE(unreadable.err.find("cannot read the JUnit report 's/3.xml'"), std::string::npos)
      << unreadable.err;
}

TEST_F(TestCli, ABareUpdateGoldensRewritesThemAndAFailedScriptWritesNone) {
  auto upd = test("scripts/fail.kb --update-goldens");
  EXPECT_EQ(upd.exitCode, 0) << upd.out << upd.err;
  EXPECT_EQ(upd.out,
            "WROTE golden/b.png (scripts/fail.kb:5:15)\nWROTE golden/c.png (scripts/fail.kb:6:15)\n2 passed, "
            "0 failed\n");
  EXPECT_EQ(knot::app::readSidecar("golden/b.json")->backend, "recording");  // the platform's sidecar
  EXPECT_EQ(test("scripts/fail.kb").out, "2 passed, 0 failed\n");
  // A script that fails after a missing golden: nothing is written, the candidate is left.
  write("scripts/late.kb", "size 40x30\nknot overhand\nexpect golden \"new.png\"\nknot nonsense\n");
  auto late = test("scripts/late.kb --update-goldens");
  EXPECT_EQ(late.exitCode, 2);
  EXPECT_FALSE(fs::exists("golden/new.png"));
  EXPECT_TRUE(fs::exists("out/late/new.candidate.png"));
  EXPECT_NE(
      late.out.find(
          "FAILED scripts/late.kb:3:15: golden 'golden/new.png' does not exist; a candidate was written "
          "to 'out/late/new.candidate.png'"),
      std::string::npos)
      << late.out;
  EXPECT_NE(late.out.find("(not updated: the script failed)"), std::string::npos) << late.out;
  // A failed value expectation counts as a failed script too.
  write("scripts/wrong.kb", "size 40x30\nknot overhand\nexpect golden \"new.png\"\nexpect crossings=4\n");
  EXPECT_EQ(test("scripts/wrong.kb --update-goldens=missing").exitCode, 1);
  EXPECT_FALSE(fs::exists("golden/new.png"));
  // `run` takes the bare form too, before the script's path.
  write("scripts/fresh.kb", "size 40x30\nknot overhand\nexpect golden \"fresh.png\"\n");
  auto bare = run("run --update-goldens scripts/fresh.kb --golden-dir golden --out out");
  EXPECT_EQ(bare.exitCode, 0) << bare.err;
  EXPECT_TRUE(fs::exists("golden/fresh.png"));
  EXPECT_TRUE(fs::exists("golden/fresh.json"));
  auto badPolicy = run("run scripts/fresh.kb --update-goldens=some");
  EXPECT_EQ(badPolicy.exitCode, 2);
  EXPECT_NE(
      badPolicy.err.find("--update-goldens takes none, missing or all (got 'some'); alone it means all"),
      std::string::npos);
}

TEST_F(TestCli, FilesOfAFailureAreRemovedOnceItPasses) {
  ASSERT_EQ(test("scripts/fail.kb").exitCode, 1);
  ASSERT_TRUE(fs::exists("out/fail/b.actual.png"));
  write("scripts/fail.kb", "size 40x30\nknot overhand\nexpect golden \"b.png\"\nexpect golden \"c.png\"\n");
  ASSERT_EQ(test("scripts/fail.kb").exitCode, 0);
  for (const char* f :
       {"b.actual.png", "b.expected.png", "b.diff.png", "c.actual.png", "c.expected.png", "c.diff.png"})
    EXPECT_FALSE(fs::exists(std::string("out/fail/") + f)) << f;
  // And a candidate, once its golden is accepted.
  write("scripts/new.kb", "size 40x30\nknot overhand\nexpect golden \"e.png\"\n");
  ASSERT_EQ(test("scripts/new.kb").exitCode, 1);
  ASSERT_TRUE(fs::exists("out/new/e.candidate.png"));
  ASSERT_EQ(test("scripts/new.kb --update-goldens=missing").exitCode, 0);
  EXPECT_FALSE(fs::exists("out/new/e.candidate.png"));
  EXPECT_FALSE(fs::exists("out/new/e.candidate.json"));
}

TEST_F(TestCli, TheSuitesConfigGivesItsDefaults) {
  write("knotbench.conf",
        "scripts = scripts\nexclude = scripts/fail.kb\nexclude = scripts/error.kb\n"
        "golden-dir = golden\nout = build/results\n");
  auto r = run("test");
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_EQ(r.out, "2 passed, 0 failed\n");
  // From a folder below the root, with paths still relative to the config.
  write("scripts/fail.kb", "size 40x30\nknot overhand\nstyle background=red\nexpect golden \"b.png\"\n");
  fs::current_path("scripts");
  auto below = run("test fail.kb");  // a file named on its own runs, excluded or not
  EXPECT_EQ(below.exitCode, 1);
  EXPECT_NE(below.out.find("FAILED fail.kb:4:15: golden '../golden/b.png' does not match"), std::string::npos)
      << below.out;
  EXPECT_TRUE(fs::exists("../build/results/fail/b.diff.png"));
  fs::current_path("..");
  write("knotbench.conf", "scripts = scripts\ngolden = golden\n");
  auto bad = run("test");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_EQ(bad.err,
            "knotbench: error: knotbench.conf:2: unknown key 'golden' (did you mean 'golden-dir'?)\n");
}

TEST_F(TestCli, WithoutPathsOrConfigItRunsTestsScripts) {
  auto none = run("test");
  EXPECT_EQ(none.exitCode, 2);
  EXPECT_EQ(none.err, "knotbench: error: no such script or folder: 'tests/scripts'\n");
  fs::create_directories("tests");
  fs::rename("scripts", "tests/scripts");
  fs::remove("tests/scripts/error.kb");
  auto r = run("test --golden-dir golden");
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_EQ(last(r.out), "2 passed, 2 failed");
  EXPECT_TRUE(fs::exists("test-results/fail/b.diff.png"));  // the default --out
}

TEST_F(TestCli, UsageErrors) {
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           {"test scripts --shard 3/2", "--shard takes i/n with 1 <= i <= n (got '3/2')"},
           {"test scripts -j 0", "-j takes a number of scripts to run at a time, 1 to 1024 (got '0')"},
           {"test nowhere", "no such script or folder: 'nowhere'"},
           {"test scripts --frobnicate", "test: unknown option '--frobnicate' (see 'knotbench test --help')"},
           {"test --merge-reports", "--merge-reports takes the JUnit reports to merge (files or folders)"},
           {"test scripts --set 9=1", "--set takes NAME=VALUE"},
       }) {
    auto r = run(c.args);
    EXPECT_EQ(r.exitCode, 2) << c.args;
    EXPECT_NE(r.err.find("knotbench: error: " + c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(r.out, "") << c.args;
  }
  auto help = run("test --help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_EQ(help.out.rfind("usage: knotbench test [PATH...]", 0), 0u);
}

TEST_F(TestCli, RunWritesAJUnitReportOfOneScript) {
  auto r = run("run scripts/error.kb --golden-dir golden --out out --junit out/run.xml");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(knot::test::junitProblems("out/run.xml"), "");
  auto report = knot::app::readJUnit("out/run.xml");
  ASSERT_TRUE(report.ok());
  ASSERT_EQ(report->size(), 1u);
  EXPECT_EQ(knot::app::summaryLine(knot::app::totals({(*report)[0].result})),
            "1 passed, 0 failed, 1 skipped, 1 error");
  auto f = run("run scripts/fail.kb --golden-dir golden --out out --junit out/fail.xml");
  auto failed = knot::app::readJUnit("out/fail.xml");
  ASSERT_TRUE(failed.ok());
  EXPECT_EQ((*failed)[0].result.checks[0].update,
            "knotbench run scripts/fail.kb --golden-dir golden --out out --update-goldens");
}

}  // namespace
