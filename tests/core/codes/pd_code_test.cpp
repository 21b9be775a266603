#include "core/codes/pd_code.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "core/codes/gauss_parser.hpp"
#include "test_support.hpp"

using namespace knot::core;

namespace {
std::size_t errorOffset(const char* s) {
  auto r = parsePDCode(s);
  EXPECT_FALSE(r.ok()) << s;
  return r.ok() || !r.error().offset ? std::string::npos : *r.error().offset;
}
std::string errorMessage(const char* s) {
  auto r = parsePDCode(s);
  return r.ok() ? std::string("parsed") : r.error().message;
}
}  // namespace

TEST(PDCode, ParsesKnotInfoAndKnotTheoryForms) {
  auto a = parsePDCode("[[1,5,2,4],[3,1,4,6],[5,3,6,2]]");
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(a->crossings.size(), 3u);
  EXPECT_EQ(a->toString(), "[[1,5,2,4],[3,1,4,6],[5,3,6,2]]");
  auto b = parsePDCode("PD[X[1, 5, 2, 4], X[3, 1, 4, 6], X[5, 3, 6, 2]]");
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(b->toString(), a->toString());
  auto c = parsePDCode("{{1,5,2,4},{3,1,4,6},{5,3,6,2}}");
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->toString(), a->toString());
}

TEST(PDCode, SignsFollowTheOverStrandsDirection) {
  // Over-strand d → b (4 → 5) is positive: the right-handed trefoil.
  auto r = parsePDCode("[[1,5,2,4],[3,1,4,6],[5,3,6,2]]");
  ASSERT_TRUE(r.ok());
  for (const PDCrossing& c : r->crossings) EXPECT_EQ(c.sign, 1);
  EXPECT_EQ(r->writhe(), 3);
  PlanarDiagram m = r->mirrored();
  EXPECT_EQ(m.writhe(), -3);
  EXPECT_EQ(m.toString(), "[[4,1,5,2],[6,3,1,4],[2,5,3,6]]");
  // Mirroring twice rotates back to the original listing.
  EXPECT_EQ(m.mirrored().toString(), r->toString());
}

TEST(PDCode, ErrorsPointAtTheCrossing) {
  EXPECT_EQ(errorOffset("[[1,5,2,4],[3,1,4],[5,3,6,2]]"), 11u);
  EXPECT_NE(errorMessage("[[1,5,2,4],[3,1,4],[5,3,6,2]]").find("has 3"), std::string::npos);
  // Edge 7 appears once, edge 6 once: not every edge joins two slots.
  EXPECT_NE(errorMessage("[[1,5,2,4],[3,1,4,6],[5,3,7,2]]").find("appears 1 time"), std::string::npos);
  EXPECT_EQ(errorOffset("[[1,5,2,4],[3,1,4,y],[5,3,6,2]]"), 18u);
  EXPECT_NE(errorMessage("[[1,-5,2,4]]").find("positive"), std::string::npos);
  EXPECT_NE(errorMessage("[[1,5,2,4]").find("not closed"), std::string::npos);
  EXPECT_NE(errorMessage("[]").find("empty PD code"), std::string::npos);
  EXPECT_NE(errorMessage("1 5 2 4").find("outside a crossing"), std::string::npos);
  // Two components (the Hopf link) are a link, not a knot.
  EXPECT_NE(errorMessage("[[1,3,2,4],[3,1,4,2]]").find("more than one component"), std::string::npos);
  // A strand entering at c contradicts the a → c orientation of the under-strand.
  EXPECT_NE(errorMessage("[[1,5,2,4],[1,3,6,4],[5,3,6,2]]").find("outgoing under-strand"), std::string::npos);
}

TEST(PDCode, GaussRoundTrip) {
  auto r = parsePDCode("[[1,5,2,4],[3,1,4,6],[5,3,6,2]]");
  ASSERT_TRUE(r.ok());
  auto g = gaussCodeFromPD(r.value());
  ASSERT_TRUE(g.ok());
  EXPECT_EQ(g->code.toString(), "-1 2 -3 1 -2 3");
  EXPECT_EQ(g->signs, (std::vector<int>{1, 1, 1}));
  PlanarDiagram back = planarDiagramFromPasses(g->code.passes(), g->signs);
  auto again = planarDiagramFromCrossings([&] {
    std::vector<std::array<int, 4>> x;
    for (const auto& c : back.crossings) x.push_back(c.edges);
    return x;
  }());
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again->writhe(), 3);
  auto g2 = gaussCodeFromPD(again.value());
  ASSERT_TRUE(g2.ok());
  EXPECT_EQ(g2->code.toString(), g->code.toString());
  EXPECT_EQ(g2->signs, g->signs);
}

TEST(PDCode, BraidClosures) {
  auto t = braidClosureDiagram(2, {1, 1, 1});
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->writhe(), 3);
  auto g = gaussCodeFromPD(t.value());
  ASSERT_TRUE(g.ok());
  EXPECT_EQ(g->code.cut(0).toString(), "1+ 2- 3+ 1- 2+ 3-");
  EXPECT_FALSE(braidClosureDiagram(2, {1, 1}).ok());  // the Hopf link
  EXPECT_FALSE(braidClosureDiagram(3, {1, 3}).ok());
  EXPECT_FALSE(braidClosureDiagram(3, {}).ok());
}

TEST(PDCode, SharedTableWalksMatchItsGaussCodesAndSigns) {
  auto rows = knot::test::sharedKnotTable();
  if (rows.empty()) GTEST_SKIP() << "shared knot table absent (../shared/data/knots_upto10.tsv)";
  int checked = 0;
  for (auto& row : rows) {
    SCOPED_TRACE(row["name"]);
    auto pd = parsePDCode(row["pd_notation"]);
    ASSERT_TRUE(pd.ok()) << pd.error().message;
    auto g = gaussCodeFromPD(pd.value());
    ASSERT_TRUE(g.ok()) << g.error().message;
    EXPECT_EQ(g->code.toString(), row["gauss_over_plus"]);
    std::ostringstream signs;
    for (std::size_t i = 0; i < g->signs.size(); ++i) signs << (i ? " " : "") << (g->signs[i] > 0 ? "+1" : "-1");
    EXPECT_EQ(signs.str(), row["crossing_signs"]);
    EXPECT_EQ(std::to_string(pd->writhe()), row["writhe"]);
    ++checked;
  }
  EXPECT_EQ(checked, 249);
}
