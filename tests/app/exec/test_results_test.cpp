// The results of golden-frame tests: counts, the summary line, one line per failure, the
// exit code of a run, the checks a stopped script skipped and the commands to accept.

#include "app/exec/test_results.hpp"

#include <gtest/gtest.h>

namespace knot::app {
namespace {

CheckResult check(const std::string& name, CheckStatus status, CheckKind kind = CheckKind::Golden) {
  CheckResult c;
  c.name = name;
  c.status = status;
  c.kind = kind;
  c.location = "s.kb:1:1";
  c.message = name + " " + checkStatusName(status);
  return c;
}

TEST(TestResults, TheSummaryLineCountsTestCases) {
  ScriptResult a;
  a.script = "a.kb";
  a.checks = {check("x.png", CheckStatus::Passed), check("y.png", CheckStatus::Failed),
              check("z.png", CheckStatus::Passed)};
  a.checks[2].written = "golden/z.png";
  ScriptResult b;
  b.script = "b.kb";
  b.checks = {check("b.kb", CheckStatus::Error, CheckKind::Script), check("w.png", CheckStatus::Skipped),
              check("v.png", CheckStatus::Skipped)};
  const TestTotals t = totals({a, b});
  EXPECT_EQ(t.passed, 2u);
  EXPECT_EQ(t.failed, 1u);
  EXPECT_EQ(t.errors, 1u);
  EXPECT_EQ(t.skipped, 2u);
  EXPECT_EQ(t.written, 1u);
  EXPECT_EQ(t.tests(), 6u);
  EXPECT_EQ(summaryLine(t), "2 passed, 1 failed, 2 skipped, 1 error");
  EXPECT_EQ(summaryLine(totals({a})), "2 passed, 1 failed");
  EXPECT_EQ(summaryLine(TestTotals{}), "0 passed, 0 failed");
  TestTotals two;
  two.errors = 2;
  EXPECT_EQ(summaryLine(two), "0 passed, 0 failed, 2 errors");
  EXPECT_EQ(failureLines({a, b}),
            (std::vector<std::string>{"FAILED s.kb:1:1: y.png failed", "ERROR s.kb:1:1: b.kb error"}));
}

TEST(TestResults, TheExitCodeIsTheWorstScripts) {
  ScriptResult ok, mismatch, error, runtime;
  mismatch.exitCode = 1;
  error.exitCode = 2;
  runtime.exitCode = 3;
  EXPECT_EQ(runExitCode({}), 0);
  EXPECT_EQ(runExitCode({ok, ok}), 0);
  EXPECT_EQ(runExitCode({ok, mismatch}), 1);
  EXPECT_EQ(runExitCode({error, mismatch}), 2);
  EXPECT_EQ(runExitCode({runtime, error}), 3);
}

TEST(TestResults, AStoppedScriptSkipsTheChecksItNeverReached) {
  const std::vector<CheckResult> planned = {check("a.png", CheckStatus::Passed),
                                            check("b.png", CheckStatus::Passed),
                                            check("c.png", CheckStatus::Passed)};
  ScriptResult s;
  s.script = "s.kb";
  s.checks = {check("a.png", CheckStatus::Passed), check("s.kb", CheckStatus::Error, CheckKind::Script)};
  s.checks[1].location = "s.kb:4:1";
  appendSkipped(s, planned);
  ASSERT_EQ(s.checks.size(), 4u);
  EXPECT_EQ(s.checks[2].name, "b.png");
  EXPECT_EQ(s.checks[2].status, CheckStatus::Skipped);
  EXPECT_EQ(s.checks[2].message, "not run: the script stopped at s.kb:4:1");
  EXPECT_EQ(s.checks[3].name, "c.png");
  // An error inside a check counts it as run.
  ScriptResult in;
  in.checks = {check("a.png", CheckStatus::Error)};
  appendSkipped(in, planned);
  ASSERT_EQ(in.checks.size(), 3u);
  EXPECT_EQ(in.checks[1].name, "b.png");
  // A script that ran to its end skips nothing.
  ScriptResult done;
  done.checks = {check("a.png", CheckStatus::Failed)};
  appendSkipped(done, planned);
  EXPECT_EQ(done.checks.size(), 1u);
}

TEST(TestResults, UpdateCommandsAcceptMissingOrChangedGoldens) {
  ScriptResult s;
  s.checks = {check("changed.png", CheckStatus::Failed), check("missing.png", CheckStatus::Failed),
              check("crossings=3", CheckStatus::Failed, CheckKind::Value),
              check("ok.png", CheckStatus::Passed)};
  s.checks[1].candidate = "out/missing.candidate.png";
  setUpdateCommands(s, "knotbench test s.kb");
  EXPECT_EQ(s.checks[0].update, "knotbench test s.kb --update-goldens");
  EXPECT_EQ(s.checks[1].update, "knotbench test s.kb --update-goldens=missing");
  EXPECT_EQ(s.checks[2].update, "");  // a value is fixed in the script, not accepted
  EXPECT_EQ(s.checks[3].update, "");
}

TEST(TestResults, ShellWordsAreQuotedOnlyWhenNeeded) {
  EXPECT_EQ(shellWord("tests/scripts/x.kb"), "tests/scripts/x.kb");
  EXPECT_EQ(shellWord("frames=out/%04d.png"), "frames=out/%04d.png");
  EXPECT_EQ(shellWord("my scripts/x.kb"), "'my scripts/x.kb'");
  EXPECT_EQ(shellWord("it's"), "'it'\\''s'");
  EXPECT_EQ(shellWord(""), "''");
}

}  // namespace
}  // namespace knot::app
