#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "test_support.hpp"

using knot::test::runKnotbench;

TEST(MotionCli, UnknownMotionIsAUsageError) {
  auto r = runKnotbench("motion overhand --motion spin");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("knotbench: error: unknown motion 'spin'"), std::string::npos) << r.err;
}

TEST(MotionCli, ExportsACertifiedSlidingFold) {
  const std::string dir = knot::test::tempDir("motion");
  auto r = runKnotbench("motion overhand --motion fold-sliding --fps 12 -o " + dir + "/m.json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("certified"), std::string::npos);
  std::ifstream in(dir + "/m.json");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string j = ss.str();
  for (const char* key : {"\"fps\"", "\"target_code\"", "\"links\"", "\"fingers_used\"", "\"regrasps\"", "\"frames\"",
                          "\"chain\"", "\"holding\""})
    EXPECT_NE(j.find(key), std::string::npos) << key;
  EXPECT_NE(j.find("\"target_code\": \"1+ 2- 3+ 1- 2+ 3-\""), std::string::npos);
}

// Why the layout kept is not the default one is said in the motion's own terms: a
// fixed-finger fold keeps the fewest links (the overhand: 7, on the minimal layout).
TEST(MotionCli, AFixedFoldSaysWhyItKeptAnotherLayout) {
  auto r = runKnotbench("motion overhand --motion fold-fixed");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("layout:          minimal (a fixed-finger fold keeps the layout with the fewest links)"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("untangle"), std::string::npos) << r.out;
}

// A fixed-finger fold whose fewest links come with a thin rope says that the default
// layout may give a thicker one (4_1: 15 links at 0.07 % on the paper layout; 17 at
// 2.62 % on the balanced one).
TEST(MotionCli, AThinFixedFoldNamesTheLayoutThatMayGiveAThickerRope) {
  auto r = runKnotbench("motion 4_1 --motion fold-fixed");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("thin: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--layout balanced may give a thicker one with more links"), std::string::npos) << r.out;
  auto b = runKnotbench("motion 4_1 --motion fold-fixed --layout balanced");
  ASSERT_EQ(b.exitCode, 0) << b.err;
  EXPECT_EQ(b.out.find("thin: "), std::string::npos) << b.out;
}

TEST(MotionCli, WeaveShowsOneRegrasp) {
  auto r = runKnotbench("motion 8_18 --motion weave --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"regrasps\": 1"), std::string::npos) << r.out;
}

// The report gives the rope as a share of the knot's size, and calls it thin under 1.5 %.
TEST(MotionCli, TheReportSaysHowThickTheRopeIs) {
  auto thick = runKnotbench("motion overhand --motion fold-sliding");
  ASSERT_EQ(thick.exitCode, 0) << thick.err;
  EXPECT_NE(thick.out.find("rope:            7.72 % of the knot's size (diameter)\n"), std::string::npos) << thick.out;
  // 8_5's weave on the paper layout: ALIGN squeezes strands near the drag line.
  auto thin = runKnotbench("motion 8_5 --motion weave --layout paper");
  ASSERT_EQ(thin.exitCode, 0) << thin.err;
  EXPECT_NE(thin.out.find("rope:            0.71 % of the knot's size (diameter); thin: the target's strands come "
                          "this close (the rope is 0.3 of the least clearance)\n"),
            std::string::npos)
      << thin.out;
  auto json = runKnotbench("motion 8_5 --motion weave --json");
  ASSERT_EQ(json.exitCode, 0) << json.err;
  EXPECT_NE(json.out.find("\"rope_share\": 0.0177"), std::string::npos) << json.out;
  EXPECT_NE(json.out.find("\"rope_radius\": "), std::string::npos) << json.out;
}

// The granny has two weaving sequences, and no paper layout: without --layout the motion
// is planned on the default (balanced) layout; with --layout paper the construction
// declines the code (exit 2). --json lists the tries.
TEST(MotionCli, WeaveShowsARegraspPerSequenceOnTheBalancedLayoutWhereThePapersFails) {
  auto r = runKnotbench("motion granny --motion weave --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"layout\": \"balanced\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"regrasps\": 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"weave_regrasps\": 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"attempts\": [\n    {\n      \"layout\": \"balanced\",\n      \"align\": \"plain\","),
            std::string::npos)
      << r.out;
  auto text = runKnotbench("motion granny --motion weave");
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("layout:          balanced\n"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("re-grasps shown: 2"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("tries:           1 (0 did not certify)"), std::string::npos) << text.out;
  auto paper = runKnotbench("motion granny --motion weave --layout paper");
  EXPECT_EQ(paper.exitCode, 2);
  EXPECT_NE(paper.err.find("paper layout: construction fails"), std::string::npos) << paper.err;
  // A code the paper lays out keeps the layout it is given.
  auto overhand = runKnotbench("motion overhand --motion weave --layout paper --json");
  ASSERT_EQ(overhand.exitCode, 0) << overhand.err;
  EXPECT_NE(overhand.out.find("\"layout\": \"paper\""), std::string::npos) << overhand.out;
}

// Theorem 12 beside its proof's count for the target actually folded: 3 links per link.
TEST(MotionCli, FoldFixedReportsTheProofsCountForItsTarget) {
  auto r = runKnotbench("motion overhand --motion fold-fixed --layout paper --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"fold_fixed_links\": 15"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"target_links\": 5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"fold_fixed_links_for_target\": 15"), std::string::npos) << r.out;
  auto text = runKnotbench("motion overhand --motion fold-fixed --layout paper");
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("(fixed fingers, Theorem 12: at most 15; its proof on this 5-link target: 15)"),
            std::string::npos)
      << text.out;
}

// A kink has an empty weft: its weave lays the warp alone (exit 0, no re-grasp), and its
// untangle takes it up.
TEST(MotionCli, AKinkWeavesWithoutReGrasp) {
  for (const char* motion : {"weave", "untangle"}) {
    auto r = runKnotbench(std::string("motion '1+ 1-' --motion ") + motion + " --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\"regrasps\": 0"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"weave_regrasps\": 0"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"fingers_used\": 1"), std::string::npos) << r.out;
  }
}

// Without a layout, fixed fingers fold on the layouts with the fewest segments (minimal,
// compact) and keep the fewer links: the overhand in at most 7 links and the paper's
// double coin in at most 18, the paper's figures (§4.1), each within 3S of its target.
TEST(MotionCli, FoldFixedWithoutALayoutMatchesThePapersFigures) {
  for (const auto& [knot, most] : {std::pair<std::string, int>{"overhand", 7}, {"double-coin-paper", 18}}) {
    auto r = runKnotbench("motion " + knot + " --motion fold-fixed --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto links = r.out.find("\"links\": ");
    ASSERT_NE(links, std::string::npos) << r.out;
    const int n = std::stoi(r.out.substr(links + 9));
    EXPECT_LE(n, most) << knot << ": " << r.out.substr(0, 400);
    const auto target = r.out.find("\"target_links\": ");
    ASSERT_NE(target, std::string::npos);
    EXPECT_LE(n, 3 * std::stoi(r.out.substr(target + 16))) << knot;
    EXPECT_TRUE(r.out.find("\"layout\": \"minimal\"") != std::string::npos ||
                r.out.find("\"layout\": \"compact\"") != std::string::npos)
        << r.out.substr(0, 400);
  }
}

// 10_121 of the shared table (cut 0): its weave certifies on the default (balanced)
// layout, and on the paper's after changes of the target where the certificate failed:
// --json lists each try with the change it made and the failure of the one before.
TEST(MotionCli, TenOneTwentyOneWeavesOnBothLayoutsAndListsItsTries) {
  const std::string code = knot::test::sharedOpenCode("10_121");
  if (code.empty()) GTEST_SKIP() << "no shared knot table";
  auto r = runKnotbench("motion '" + code + "' --motion weave");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("layout:          balanced\n"), std::string::npos) << r.out;
  auto paper = runKnotbench("motion '" + code + "' --motion weave --layout paper --json");
  ASSERT_EQ(paper.exitCode, 0) << paper.err;
  EXPECT_NE(paper.out.find("\"layout\": \"paper\""), std::string::npos) << paper.out;
  EXPECT_NE(paper.out.find("\"change\": \"as laid out\""), std::string::npos) << paper.out;
  EXPECT_NE(paper.out.find("\"change\": \"spread around target segment"), std::string::npos) << paper.out;
  EXPECT_NE(paper.out.find("\"certified\": false"), std::string::npos) << paper.out;
  EXPECT_NE(paper.out.find("\"failure\": \"motion certificate (weave): at t = "), std::string::npos) << paper.out;
  EXPECT_NE(paper.out.find("(during \\\""), std::string::npos) << paper.out;
  auto untangle = runKnotbench("motion '" + code + "' --motion untangle --layout paper");
  ASSERT_EQ(untangle.exitCode, 0) << untangle.err;
  EXPECT_NE(untangle.out.find("untangled by:    reverse-weave"), std::string::npos) << untangle.out;
}

TEST(MotionCli, DashWritesTheMotionToStandardOutput) {
  auto r = runKnotbench("motion overhand --fps 12 -o -");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // Standard output holds the motion's JSON alone; the report goes to standard error.
  EXPECT_EQ(r.out.rfind("{", 0), 0u) << r.out.substr(0, 200);
  EXPECT_NE(r.out.find("\"frames\""), std::string::npos);
  EXPECT_EQ(r.out.find("motion:          "), std::string::npos);
  EXPECT_NE(r.err.find("motion:          fold-sliding (certified"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("wrote standard output (the certified motion)"), std::string::npos) << r.err;
  // The same bytes as the file.
  const std::string dir = knot::test::tempDir("motion-stdout");
  ASSERT_EQ(runKnotbench("motion overhand --fps 12 -o " + dir + "/m.json").exitCode, 0);
  EXPECT_EQ(r.out, knot::test::readFile(dir + "/m.json"));
  // Both to standard output: an error.
  const auto both = runKnotbench("motion overhand -o - --json");
  EXPECT_EQ(both.exitCode, 2);
  EXPECT_NE(both.err.find("-o - and --json both write to standard output"), std::string::npos) << both.err;
  // --quiet keeps the data, drops the report and the note.
  const auto quiet = runKnotbench("motion overhand --fps 12 -o - --quiet");
  EXPECT_EQ(quiet.exitCode, 0);
  EXPECT_EQ(quiet.out, r.out);
  EXPECT_EQ(quiet.err, "");
}
