// knotbench analyze: the report's JSON, and the command run as a user would.
#include "app/analyze_report.hpp"

#include <gtest/gtest.h>

#include "core/certificate.hpp"
#include "core/gauss_parser.hpp"
#include "core/lift.hpp"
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
        "\"certified\":true,\"min_crossing_angle_deg\":", "\"min_clearance\":",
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
  EXPECT_TRUE(has(bad.err, "unknown layout 'tutte' (balanced or paper)")) << bad.err;
  EXPECT_EQ(runKnotbench("analyze").exitCode, 2);
  EXPECT_EQ(runKnotbench("analyze overhand --cut x").exitCode, 2);
  EXPECT_EQ(runKnotbench("analyze overhand --frobnicate").exitCode, 2);
  EXPECT_EQ(runKnotbench("analyze 'not a knot'").exitCode, 2);
}

TEST(AnalyzeCli, AMissingLayoutIsARuntimeError) {
  // Until the layouts are part of the build, analyze says so (no silent fallback).
  auto r = runKnotbench("analyze overhand");
  EXPECT_EQ(r.exitCode, 3) << r.err;
  EXPECT_TRUE(has(r.err, "knotbench: error: the balanced layout is not part of this build yet")) << r.err;
}

TEST(AnalyzeCli, HelpNamesTheOptions) {
  auto r = runKnotbench("analyze --help");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "--layout M")) << r.out;
}

}  // namespace
}  // namespace knot::app
