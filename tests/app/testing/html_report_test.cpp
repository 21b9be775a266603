// The HTML report on its own: self-contained, failures shown with their images, slider,
// tolerance and update command, passing checks folded, text escaped, and the same
// results give the same page.

#include "app/testing/html_report.hpp"

#include <gtest/gtest.h>

#include "render/image.hpp"
#include "test_support.hpp"

namespace knot::app {
namespace {

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

class HtmlReport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::tempDir("html");
    ASSERT_TRUE(render::writePng(render::Image(40, 30, 0xffffffff), dir_ + "/x.expected.png").ok());
    ASSERT_TRUE(render::writePng(render::Image(40, 30, 0xff0000ff), dir_ + "/x.actual.png").ok());
    ASSERT_TRUE(render::writePng(render::Image(40, 30, 0xff0000ff), dir_ + "/x.diff.png").ok());
    ScriptResult s;
    s.script = "tests/scripts/<views>.kb";
    s.exitCode = 1;
    CheckResult failed;
    failed.name = "x.png";
    failed.status = CheckStatus::Failed;
    failed.location = "tests/scripts/<views>.kb:3:15";
    failed.message = "golden 'x.png' does not match: 1200 pixels differ (100 %)";
    failed.measured = "1200 pixels differ (100 %), max channel delta 255";
    failed.allowed = "channel delta > 3 on at most 400 pixels and 0.1 % (tolerance default)";
    failed.golden = "tests/golden/x.png";
    failed.expected = dir_ + "/x.expected.png";
    failed.actual = dir_ + "/x.actual.png";
    failed.diff = dir_ + "/x.diff.png";
    failed.update = "knotbench test 'tests/scripts/<views>.kb' --update-goldens";
    CheckResult gone = failed;
    gone.name = "y.png";
    gone.expected = dir_ + "/y.expected.png";  // never written
    CheckResult passed;
    passed.name = "z.png";
    passed.location = "tests/scripts/<views>.kb:4:15";
    passed.message = "golden 'z.png': identical pixels";
    s.checks = {failed, gone, passed};
    scripts_ = {s};
  }
  std::string dir_;
  std::vector<ScriptResult> scripts_;
};

TEST_F(HtmlReport, ShowsEachFailureWithItsImagesFiguresAndCommand) {
  const std::string h = htmlReport(scripts_, {"knotbench test tests/scripts", ""});
  EXPECT_EQ(h.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(h.find("<title>knotbench test: 1 passed, 2 failed</title>"), std::string::npos);
  EXPECT_EQ(count(h, "<article class=\"check failed\""), 2u);
  // Expected, actual and diff embedded once each, and the slider draws from them.
  EXPECT_EQ(count(h, "src=\"data:image/png;base64,"), 5u);  // x: 3; y: actual and diff
  EXPECT_EQ(count(h, "<div class=\"compare\""), 1u);        // y's expected is missing: no slider
  EXPECT_NE(h.find("type=\"range\""), std::string::npos);
  EXPECT_NE(h.find("class=\"blink\""), std::string::npos);
  EXPECT_NE(h.find("image not found: " + dir_ + "/y.expected.png"), std::string::npos);
  EXPECT_NE(h.find("<th>measured</th><td>1200 pixels differ (100 %), max channel delta 255</td>"),
            std::string::npos);
  EXPECT_NE(h.find("<th>allowed</th><td>channel delta &gt; 3 on at most 400 pixels"), std::string::npos);
  EXPECT_NE(h.find("<code>knotbench test &#39;tests/scripts/&lt;views&gt;.kb&#39; --update-goldens</code>"),
            std::string::npos);
  // Passing checks are listed, folded.
  EXPECT_NE(h.find("<details class=\"folded\" id=\"passed\"><summary>Passed (1)</summary>"),
            std::string::npos);
  EXPECT_NE(h.find("golden &#39;z.png&#39;: identical pixels"), std::string::npos);
  // Text is escaped: no raw markup from the results.
  EXPECT_EQ(h.find("<views>"), std::string::npos);
  // Self-contained: nothing is fetched from anywhere.
  EXPECT_EQ(h.find("http:"), std::string::npos);
  EXPECT_EQ(h.find("https:"), std::string::npos);
  EXPECT_EQ(h.find("<link"), std::string::npos);
  EXPECT_EQ(count(h, "src=\""), count(h, "src=\"data:"));
}

TEST_F(HtmlReport, TheSameResultsGiveTheSamePage) {
  EXPECT_EQ(htmlReport(scripts_, {}), htmlReport(scripts_, {}));
  const std::string path = dir_ + "/reports/report.html";
  ASSERT_TRUE(writeHtmlReport(path, scripts_, {}).ok());
  EXPECT_EQ(test::readFile(path), htmlReport(scripts_, {}));
}

TEST_F(HtmlReport, APassingRunSaysSo) {
  scripts_[0].checks = {scripts_[0].checks[2]};
  const std::string h = htmlReport(scripts_, {"", "shard 1/2"});
  EXPECT_NE(h.find("No check failed."), std::string::npos);
  EXPECT_EQ(count(h, "<article"), 0u);
  EXPECT_NE(h.find("shard 1/2"), std::string::npos);
}

}  // namespace
}  // namespace knot::app
