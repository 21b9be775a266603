#include <gtest/gtest.h>

#include "test_support.hpp"

using knot::test::runKnotbench;

TEST(WeaveCli, DoubleCoinTable) {
  const auto r = runKnotbench("weave double-coin-paper");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("right  1  (5 8 3 7 1)  5 8 3 7 1  6 4 2  passes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("best end:    right"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("warp left:   2- 4- 6- 2+ 4+ 6+   (laid from the start)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Theorem 19: 2k-1+2m = 17 segments, 18 fingers (< 6k-2 = 46)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("     8  2+    warp  -         last crossing, formed by a twist"), std::string::npos)
      << r.out;
  // The paper's code is an open string: no cut to search.
  EXPECT_EQ(r.out.find("best cut:"), std::string::npos) << r.out;
}

TEST(WeaveCli, ClosedCodeReportsTheBestCut) {
  const auto r = runKnotbench("weave '4 6 8 2' --cut 3");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("cut:         3 of 8"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("best cut:    0: "), std::string::npos) << r.out;
}

TEST(WeaveCli, JsonKeys) {
  const auto r = runKnotbench("weave '1+ 2- 3+ 4- 2+ 1- 4+ 3-' --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* key : {"\"weaving\": {", "\"end\": \"right\"", "\"regrasps\": 1", "\"lemma16\": \"holds\"",
                          "\"warp_check\"", "\"ends\"", "\"segments\": 9"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << "\n" << r.out;
  EXPECT_NE(r.out.find("\"sequences\": [\n      [3, 4, 1]\n    ]"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("best_cut"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"aligned\": {"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"certified\": "), std::string::npos) << r.out;
  const auto closed = runKnotbench("weave 8_18 --json");
  ASSERT_EQ(closed.exitCode, 0) << closed.err;
  EXPECT_NE(closed.out.find("\"best_cut\": {"), std::string::npos) << closed.out;
}

TEST(WeaveCli, UsageErrors) {
  EXPECT_EQ(runKnotbench("weave").exitCode, 2);
  EXPECT_EQ(runKnotbench("weave overhand --cut x").exitCode, 2);
  EXPECT_EQ(runKnotbench("weave overhand --cut 2x").exitCode, 2);
  const auto bad = runKnotbench("weave nosuchknot");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("knotbench: error: unknown knot 'nosuchknot'"), std::string::npos) << bad.err;
  EXPECT_EQ(runKnotbench("weave overhand --bogus").exitCode, 2);
  EXPECT_EQ(runKnotbench("weave overhand --layout nosuch").exitCode, 2);
}
