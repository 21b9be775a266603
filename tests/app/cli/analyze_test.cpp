// knotbench analyze: the report's JSON, and the command run as a user would.
#include "app/exec/analyze_report.hpp"

#include <gtest/gtest.h>

#include "core/diagram/certificate.hpp"
#include "core/codes/gauss_parser.hpp"
#include "core/diagram/lift.hpp"
#include "test_support.hpp"

namespace knot::app {
namespace {

using knot::test::runKnotbench;

bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

// A report for a kink drawn by hand: 4 segments, one crossing at vertex 3.
AnalyzeReport kinkReport() {
  std::vector<Eigen::Vector2d> p = {{0, 0}, {4, 0}, {4, 2}, {2, 0}, {1, -2}};
  const core::GaussCode code = core::parseGaussCode("1+ 1-").value();
  AnalyzeReport r;
  r.code = code;
  r.diagram = core::certifyDiagram(code, p, "hand").value();
  r.lift = core::liftPolygonal(r.diagram).value();
  r.bounds = core::graspBounds(1);
  r.used = core::graspUse(r.diagram);
  return r;
}

TEST(AnalyzeJson, HasEveryDocumentedKey) {
  const std::string s = analyzeJson(kinkReport()).dump(-1);
  for (const char* key :
       {"\"input\":{\"code\":\"1+ 1-\",\"crossings\":1}", "\"layout\":{\"method\":\"hand\",\"segments\":4,",
        "\"vertices\":[[0, 0], [4, 0], [4, 2], [2, 0], [1, -2]]", "\"passes\":[{\"segment\":0,\"t\":0.5}, {\"segment\":3,\"t\":0}]",
        "\"certified\":true,\"min_crossing_angle_deg\":", "\"min_clearance\":", "\"max_strand_turn_deg\":",
        "\"lift\":{\"method\":\"polygonal\",\"vertices\":[[0, 0, 0], [4, 0, 0], [4, 2, 0], [2, 0, -1], [1, -2, 0]],\"certified\":true}",
        "\"bounds\":{\"segments_lower\":3,\"segments_upper\":1,\"fingers_lower\":4,\"fingers_upper\":2,"
        "\"fold_links\":3,\"fold_fingers\":4,\"sliding_fingers\":2}",
        "\"used\":{\"segments\":4,\"fingers\":5,\"segments_within_bounds\":false,\"fingers_within_bounds\":false}"}) {
    EXPECT_TRUE(has(s, key)) << key << "\n" << s;
  }
}

TEST(AnalyzeCli, NonRealizableCodeIsAnInputError) {
  auto r = runKnotbench("analyze '1+ 2- 1- 2+'");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_TRUE(has(r.err, "knotbench: error: no planar diagram: ")) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(AnalyzeCli, UsageErrors) {
  auto bad = runKnotbench("analyze overhand --layout tutte");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_TRUE(has(bad.err, "unknown layout 'tutte' (balanced, paper, compact or minimal)")) << bad.err;
  EXPECT_EQ(runKnotbench("analyze").exitCode, 2);
  EXPECT_EQ(runKnotbench("analyze overhand --cut x").exitCode, 2);
  EXPECT_EQ(runKnotbench("analyze overhand --frobnicate").exitCode, 2);
  EXPECT_EQ(runKnotbench("analyze 'not a knot'").exitCode, 2);
}

// The compact layout draws the double coin in fewer segments than 2k − 1; the minimal one
// takes codes of at most 10 crossings and declines larger ones with exit 2.
TEST(AnalyzeCli, CompactAndMinimalLayouts) {
  auto compact = runKnotbench("analyze double-coin-paper --layout compact");
  ASSERT_EQ(compact.exitCode, 0) << compact.err;
  EXPECT_TRUE(has(compact.out, "layout:       compact, 12 segments, certified\n")) << compact.out;
  const std::string twelve = "'1+ 2- 3+ 1- 2+ 3- 4+ 5- 6+ 4- 5+ 6- 7+ 8- 9+ 7- 8+ 9- 10+ 11- 12+ 10- 11+ 12-'";
  auto big = runKnotbench("analyze " + twelve + " --layout minimal");
  EXPECT_EQ(big.exitCode, 2);
  EXPECT_TRUE(has(big.err, "minimal layout: the search is for codes of at most 10 crossings; this one has 12 "
                           "(use layout compact)"))
      << big.err;
  EXPECT_EQ(runKnotbench("analyze " + twelve + " --layout compact").exitCode, 0);
}

TEST(AnalyzeCli, BalancedIsTheDefaultLayout) {
  auto r = runKnotbench("analyze overhand --json");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "\"method\": \"balanced\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"certified\": true")) << r.out;
}

TEST(AnalyzeCli, PaperLayoutOfTheDoubleCoinUsesFifteenSegments) {
  // Fig. 6: the paper layout of the double-coin code uses 15 segments, 2k − 1 for k = 8.
  auto t = runKnotbench("analyze double-coin-paper --layout paper");
  ASSERT_EQ(t.exitCode, 0) << t.err;
  EXPECT_TRUE(has(t.out, "code:         1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-\n")) << t.out;
  EXPECT_TRUE(has(t.out, "layout:       paper, 15 segments, certified\n")) << t.out;
  EXPECT_TRUE(has(t.out, "lift:         polygonal (Theorem 11), 16 vertices, certified\n")) << t.out;
  EXPECT_TRUE(has(t.out, "segments:     15 used; bounds 6 .. 15 (Theorem 10), within\n")) << t.out;
  EXPECT_TRUE(has(t.out, "fingers:      16 to immobilise; bounds 7 .. 16 (Corollary 1), within\n")) << t.out;
  EXPECT_TRUE(has(t.out, "folding:      45 links and 46 fixed fingers (Theorem 12), 16 sliding fingers (Theorem 15)\n"))
      << t.out;
}

TEST(AnalyzeCli, PaperLayoutJson) {
  auto r = runKnotbench("analyze figure-eight --layout paper --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* key : {"\"name\": \"4_1\"", "\"code\": \"1+ 2- 3+ 1- 4+ 3- 2+ 4-\"", "\"crossings\": 4",
                          "\"cut\": 0", "\"method\": \"paper\"", "\"segments\": 7,", "\"certified\": true",
                          "\"min_crossing_angle_deg\": ", "\"min_clearance\": ", "\"method\": \"polygonal\"",
                          "\"segments_lower\": 5,", "\"segments_upper\": 7,", "\"fingers_lower\": 6,",
                          "\"fingers_upper\": 8,", "\"fold_links\": 21,", "\"fold_fingers\": 22,",
                          "\"sliding_fingers\": 8", "\"fingers\": 8,", "\"segments_within_bounds\": true",
                          "\"fingers_within_bounds\": true", "\"weaving\": {"}) {
    EXPECT_TRUE(has(r.out, key)) << key << "\n" << r.out;
  }
  EXPECT_FALSE(has(r.out, "\"certified\": false")) << r.out;
  // Keys in the documented order.
  EXPECT_LT(r.out.find("\"input\""), r.out.find("\"layout\""));
  EXPECT_LT(r.out.find("\"layout\""), r.out.find("\"lift\""));
  EXPECT_LT(r.out.find("\"lift\""), r.out.find("\"bounds\""));
  EXPECT_LT(r.out.find("\"bounds\""), r.out.find("\"used\""));
  EXPECT_LT(r.out.find("\"used\""), r.out.find("\"weaving\""));
}

TEST(AnalyzeCli, HelpNamesTheOptions) {
  auto r = runKnotbench("analyze --help");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "--layout M")) << r.out;
}

}  // namespace
}  // namespace knot::app
