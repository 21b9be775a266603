// JUnit reports: valid against the schema, read back field for field, other tools' reports
// read by their outcomes, and clear errors for files that are not reports.

#include "app/testing/junit.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "app/testing/junit_check.hpp"
#include "test_support.hpp"

namespace knot::app {
namespace {

// Two scripts with every kind of check and outcome, and text XML must escape or cannot hold.
std::vector<ScriptResult> sample() {
  ScriptResult a;
  a.script = "tests/scripts/views.kb";
  a.exitCode = 1;
  a.seconds = 1.25;
  a.output = "golden 'overhand_top.png': identical pixels\n";
  a.errors = "views.kb:9:17: error: <mismatch> & \"quotes\"\n\x1b[2Kprogress \xff bad byte\n";
  CheckResult failed;
  failed.kind = CheckKind::Golden;
  failed.name = "overhand_lift.png";
  failed.status = CheckStatus::Failed;
  failed.location = "tests/scripts/views.kb:9:17";
  failed.line = 9;
  failed.message = "golden 'tests/golden/overhand_lift.png' does not match: 2242 pixels differ (5.19 %)";
  failed.detail = "tests/scripts/views.kb:9:17: error: golden ...\n    expect golden \"overhand_%s.png\"\n";
  failed.notes = {"the golden was made with msaa 4, this run uses msaa 1",
                  "tests/scripts/views.kb:7:1: in the loop with v = lift"};
  failed.golden = "tests/golden/overhand_lift.png";
  failed.measured = "2242 pixels differ (5.19 %), max channel delta 164";
  failed.allowed = "channel delta > 3 on at most 400 pixels and 0.1 % (tolerance default)";
  failed.actual = "out/views/overhand_lift.actual.png";
  failed.expected = "out/views/overhand_lift.expected.png";
  failed.diff = "out/views/overhand_lift.diff.png";
  failed.update = "knotbench test tests/scripts/views.kb --update-goldens";
  failed.seconds = 0.5;
  CheckResult passed;
  passed.kind = CheckKind::Golden;
  passed.name = "overhand_top.png";
  passed.location = "tests/scripts/views.kb:9:17";
  passed.line = 9;
  passed.message = "golden 'overhand_top.png': identical pixels";
  passed.golden = "tests/golden/overhand_top.png";
  passed.measured = "identical pixels";
  passed.allowed = failed.allowed;
  passed.written = "tests/golden/overhand_top.png";
  CheckResult value;
  value.kind = CheckKind::Value;
  value.name = "crossings=4 code=\"1+ 2- 3+\"";
  value.status = CheckStatus::Failed;
  value.location = "tests/scripts/views.kb:4:1";
  value.line = 4;
  value.message = "expectation failed: crossings is '3', not '4'";
  CheckResult missing = failed;
  missing.name = "new.png";
  missing.actual = missing.expected = missing.diff = "";
  missing.candidate = "out/views/new.candidate.png";
  missing.measured = "";
  missing.notes.clear();
  missing.update = "knotbench test tests/scripts/views.kb --update-goldens=missing";
  a.checks = {failed, passed, value, missing};
  ScriptResult b;
  b.script = "tests/scripts/broken.kb";
  b.exitCode = 2;
  b.seconds = 0.2;
  CheckResult error;
  error.kind = CheckKind::Script;
  error.name = "broken.kb";
  error.status = CheckStatus::Error;
  error.location = "tests/scripts/broken.kb:3:1";
  error.line = 3;
  error.message = "unknown command 'rendr' (did you mean 'render'?)";
  error.detail =
      "tests/scripts/broken.kb:3:1: error: unknown command 'rendr' (did you mean 'render'?)\n  rendr "
      "\"x.png\"\n  ^~~~~\n";
  CheckResult skipped;
  skipped.kind = CheckKind::Golden;
  skipped.name = "later.png";
  skipped.status = CheckStatus::Skipped;
  skipped.location = "tests/scripts/broken.kb:4:15";
  skipped.line = 4;
  skipped.message = "not run: the script stopped at tests/scripts/broken.kb:3:1";
  b.checks = {error, skipped};
  return {b, a};
}

void expectSame(const CheckResult& want, const CheckResult& got) {
  EXPECT_EQ(got.kind, want.kind) << want.name;
  EXPECT_EQ(got.name, want.name);
  EXPECT_EQ(got.status, want.status) << want.name;
  EXPECT_EQ(got.location, want.location);
  EXPECT_EQ(got.line, want.line);
  EXPECT_EQ(got.message, want.message);
  EXPECT_EQ(got.detail, want.detail);
  EXPECT_EQ(got.notes, want.notes);
  EXPECT_EQ(got.golden, want.golden);
  EXPECT_EQ(got.measured, want.measured);
  EXPECT_EQ(got.allowed, want.allowed);
  EXPECT_EQ(got.actual, want.actual);
  EXPECT_EQ(got.expected, want.expected);
  EXPECT_EQ(got.diff, want.diff);
  EXPECT_EQ(got.candidate, want.candidate);
  EXPECT_EQ(got.written, want.written);
  EXPECT_EQ(got.update, want.update);
  EXPECT_NEAR(got.seconds, want.seconds, 0.0005);
}

TEST(JUnit, AReportIsValidAgainstTheSchemaAndReadsBackFieldForField) {
  const std::string dir = test::tempDir("junit");
  const std::string path = dir + "/reports/junit.xml";
  const std::vector<ScriptResult> scripts = sample();
  ASSERT_TRUE(writeJUnit(path, scripts, ShardInfo{2, 3, 7}).ok());
  EXPECT_EQ(test::junitProblems(path), "");
  auto back = readJUnit(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(back->size(), 2u);
  for (std::size_t i = 0; i < scripts.size(); ++i) {
    const ScriptResult& got = (*back)[i].result;
    EXPECT_EQ(got.script, scripts[i].script);
    EXPECT_EQ(got.exitCode, scripts[i].exitCode);
    EXPECT_NEAR(got.seconds, scripts[i].seconds, 0.0005);
    EXPECT_EQ(got.output, scripts[i].output);
    ASSERT_EQ(got.checks.size(), scripts[i].checks.size());
    for (std::size_t k = 0; k < got.checks.size(); ++k) expectSame(scripts[i].checks[k], got.checks[k]);
    EXPECT_EQ((*back)[i].shard.index, 2);
    EXPECT_EQ((*back)[i].shard.count, 3);
    EXPECT_EQ((*back)[i].shard.suiteScripts, 7u);
  }
  // What XML cannot hold (an escape character, a byte that is not UTF-8) became U+FFFD;
  // the rest of the text is intact.
  EXPECT_EQ((*back)[1].result.errors,
            "views.kb:9:17: error: <mismatch> & \"quotes\"\n\xEF\xBF\xBD[2Kprogress \xEF\xBF\xBD bad byte\n");
  const TestTotals t = totals(scripts);
  EXPECT_EQ(t.passed, 1u);
  EXPECT_EQ(t.failed, 3u);
  EXPECT_EQ(t.errors, 1u);
  EXPECT_EQ(t.skipped, 1u);
}

TEST(JUnit, TheSameResultsGiveTheSameBytes) {
  EXPECT_EQ(junitXml(sample()), junitXml(sample()));
  // Test cases carry the conventions CI systems read: dotted class names, the file and
  // line, and image attachments.
  const std::string x = junitXml(sample());
  EXPECT_NE(x.find("classname=\"tests.scripts.views\" file=\"tests/scripts/views.kb\" line=\"9\""),
            std::string::npos);
  EXPECT_NE(x.find("[[ATTACHMENT|out/views/overhand_lift.diff.png]]"), std::string::npos);
  EXPECT_EQ(x.find("shard"), std::string::npos);  // an unsharded run says nothing of shards
}

TEST(JUnit, AnEmptyRunIsAValidReport) {
  const std::string path = test::tempDir("junit-empty") + "/j.xml";
  ASSERT_TRUE(writeJUnit(path, {}).ok());
  EXPECT_EQ(test::junitProblems(path), "");
  auto back = readJUnit(path);
  ASSERT_TRUE(back.ok());
  EXPECT_TRUE(back->empty());
}

TEST(JUnit, OtherToolsReportsAreReadByTheirOutcomes) {
  const std::string path = test::tempDir("junit-other") + "/pytest.xml";
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<testsuite name=\"pytest\" tests=\"3\">"
                         "<testcase classname=\"t\" name=\"ok\" time=\"0.1\"/>"
                         "<testcase classname=\"t\" name=\"bad\" file=\"t.py\" line=\"12\"><failure>assert 1 "
                         "== 2</failure></testcase>"
                         "<testcase classname=\"t\" name=\"later\"><skipped message=\"not yet\"/></testcase>"
                         "</testsuite>\n";
  auto back = readJUnit(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(back->size(), 1u);
  const ScriptResult& r = (*back)[0].result;
  EXPECT_EQ(r.script, "pytest");
  EXPECT_EQ(r.exitCode, 1);
  ASSERT_EQ(r.checks.size(), 3u);
  EXPECT_EQ(r.checks[0].status, CheckStatus::Passed);
  EXPECT_EQ(r.checks[1].status, CheckStatus::Failed);
  EXPECT_EQ(r.checks[1].message, "assert 1 == 2");
  EXPECT_EQ(r.checks[1].location, "t.py:12");
  EXPECT_EQ(r.checks[2].status, CheckStatus::Skipped);
  EXPECT_EQ(r.checks[2].message, "not yet");
}

TEST(JUnit, ReadingSomethingElseFailsNamingTheFile) {
  const std::string dir = test::tempDir("junit-bad");
  std::ofstream(dir + "/broken.xml") << "<testsuites>\n  <testsuite name=\"x\">\n</testsuites>\n";
  auto broken = readJUnit(dir + "/broken.xml");
  ASSERT_FALSE(broken.ok());
  EXPECT_EQ(broken.error().kind, core::ErrorKind::Input);
  EXPECT_EQ(broken.error().message.rfind(dir + "/broken.xml:3: not well-formed XML: ", 0), 0u)
      << broken.error().message;
  std::ofstream(dir + "/html.xml") << "<html><body/></html>\n";
  auto other = readJUnit(dir + "/html.xml");
  ASSERT_FALSE(other.ok());
  EXPECT_NE(other.error().message.find("not a JUnit report (the root element is <html>"), std::string::npos)
      << other.error().message;
  auto none = readJUnit(dir + "/nope.xml");
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().message, "cannot read the JUnit report '" + dir + "/nope.xml'");
}

}  // namespace
}  // namespace knot::app
