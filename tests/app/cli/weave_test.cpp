#include <gtest/gtest.h>

#include <string>
#include <vector>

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

// Algorithm 5 for every catalog knot: certified, on one line. The default (balanced)
// layout when the build has it, else the paper layout; knots that layout cannot draw are
// counted, not aligned.
TEST(WeaveCli, CatalogAlignsCertified) {
  // The catalog's own entries ("catalog": true in list --json), not the whole built-in
  // table: the pipeline tests sweep that.
  const auto list = runKnotbench("list --json");
  ASSERT_EQ(list.exitCode, 0);
  std::vector<std::string> names;
  for (std::size_t at = list.out.find("\"name\": \""); at != std::string::npos;
       at = list.out.find("\"name\": \"", at + 1)) {
    const std::size_t b = at + 9, e = list.out.find('"', b);
    const std::size_t end = list.out.find('}', at);
    if (list.out.substr(at, end - at).find("\"catalog\": true") != std::string::npos)
      names.push_back(list.out.substr(b, e - b));
  }
  EXPECT_EQ(names.size(), 29u);
  ASSERT_GT(names.size(), 20u);
  std::string layout;
  if (runKnotbench("weave overhand").out.find("is not part of this build") != std::string::npos)
    layout = " --layout paper";
  int aligned = 0;
  for (const std::string& name : names) {
    const auto r = runKnotbench("weave " + name + layout);
    ASSERT_EQ(r.exitCode, 0) << name << ": " << r.err;
    if (r.out.find("not aligned: paper layout: construction fails") != std::string::npos) continue;
    EXPECT_NE(r.out.find("on one line"), std::string::npos) << name << "\n" << r.out;
    EXPECT_NE(r.out.find(", certified\n"), std::string::npos) << name << "\n" << r.out;
    ++aligned;
  }
  EXPECT_GE(aligned, 20) << "layout:" << layout;
}
