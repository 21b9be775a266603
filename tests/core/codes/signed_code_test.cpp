#include "core/codes/signed_code.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <set>

#include "core/codes/catalog.hpp"
#include "core/codes/gauss_parser.hpp"
#include "support/random_moves.hpp"
#include "test_support.hpp"

using namespace knot::core;

namespace {

const char* kTrefoilPD = "[[1,5,2,4],[3,1,4,6],[5,3,6,2]]";

// The code rotated by r passes and, with `reverse`, walked backwards.
SignedCode turned(const SignedCode& c, std::size_t r, bool reverse) {
  std::vector<Pass> p;
  const std::size_t m = c.passes.size();
  for (std::size_t i = 0; i < m; ++i) p.push_back(c.passes[reverse ? (r + m - i) % m : (r + i) % m]);
  std::vector<int> s(c.signs.size() + 1);
  for (std::size_t l = 0; l < c.signs.size(); ++l) s[l + 1] = c.signs[l];
  return normalizedSignedCode(p, s);
}

}  // namespace

TEST(SignedCode, TheTrefoilHasFiveFacesInTwoColours) {
  const SignedCode c = knot::test::signedCodeOfPD(kTrefoilPD);
  EXPECT_EQ(c.crossingCount(), 3);
  EXPECT_EQ(c.signs, (std::vector<int>{1, 1, 1}));
  auto f = diagramFaces(c);
  ASSERT_TRUE(f.ok()) << f.error().message;
  ASSERT_EQ(f->faces.size(), 5u);
  std::multiset<std::size_t> sizes;
  int colour0 = 0;
  for (std::size_t i = 0; i < f->faces.size(); ++i) {
    sizes.insert(f->faces[i].size());
    colour0 += f->colour[i] == 0;
  }
  // Three bigons and two triangles; the bigons one colour, the triangles the other.
  EXPECT_EQ(sizes, (std::multiset<std::size_t>{2, 2, 2, 3, 3}));
  EXPECT_TRUE(colour0 == 2 || colour0 == 3);
  for (int c = 0; c < 3; ++c)
    for (int s = 0; s < 4; ++s) EXPECT_NE(f->colour[f->face(c, s)], f->colour[f->face(c, s + 1)]);
}

TEST(SignedCode, SignsOfNoPlanarDrawingAreRefused) {
  SignedCode c = knot::test::signedCodeOfPD(kTrefoilPD);
  c.signs[1] = -1;
  auto f = diagramFaces(c);
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.error().kind, ErrorKind::Input);
  EXPECT_NE(f.error().message.find("no planar diagram"), std::string::npos) << f.error().message;
}

TEST(SignedCode, EveryTableDiagramAndItsMirrorIsPlanar) {
  const auto table = knot::test::sharedKnotTable();
  if (table.empty()) GTEST_SKIP() << "shared knot table absent";
  for (const auto& row : table) {
    SCOPED_TRACE(row.at("name"));
    const SignedCode c = knot::test::signedCodeOfPD(row.at("pd_notation"));
    auto f = diagramFaces(c);
    ASSERT_TRUE(f.ok()) << f.error().message;
    EXPECT_EQ(static_cast<int>(f->faces.size()), c.crossingCount() + 2);
    EXPECT_TRUE(diagramFaces(mirrored(c)).ok());
    // The PD code's crossing signs are the table's.
    std::string signs;
    for (int s : c.signs) signs += (signs.empty() ? "" : " ") + std::string(s > 0 ? "+1" : "-1");
    EXPECT_EQ(signs, row.at("crossing_signs"));
  }
}

TEST(SignedCode, CanonicalKeysForgetCutsDirectionAndTurningOver) {
  const SignedCode c = knot::test::signedCodeOfPD(kTrefoilPD);
  const std::string key = canonicalKey(c, true);
  for (std::size_t r = 0; r < 6; ++r)
    for (bool rev : {false, true}) EXPECT_EQ(canonicalKey(turned(c, r, rev), true), key);
  // Over and under swapped at every crossing with the same signs: the same knot.
  SignedCode over = c;
  for (Pass& p : over.passes) p.over = !p.over;
  EXPECT_EQ(canonicalKey(over, true), key);
  // The mirror image differs with signs, not without.
  EXPECT_NE(canonicalKey(mirrored(c), true), key);
  EXPECT_EQ(canonicalKey(mirrored(c), false), canonicalKey(c, false));
  // The figure-eight's diagram is its own mirror image.
  const SignedCode e = knot::test::signedCodeOfPD("[[4,2,5,1],[8,6,1,5],[6,3,7,4],[2,7,3,8]]");
  EXPECT_EQ(canonicalKey(mirrored(e), true), canonicalKey(e, true));
  EXPECT_NE(canonicalKey(e, false), canonicalKey(c, false));
}

TEST(SignedCode, DiagramFactorsOfConnectedSums) {
  const SignedCode t = knot::test::signedCodeOfPD(kTrefoilPD);
  const SignedCode e = knot::test::signedCodeOfPD("[[4,2,5,1],[8,6,1,5],[6,3,7,4],[2,7,3,8]]");
  EXPECT_EQ(diagramFactors(t).size(), 1u);
  EXPECT_TRUE(diagramFactors(SignedCode{}).empty());
  const SignedCode sum = connectedSum(connectedSum(t, e), mirrored(t));
  EXPECT_TRUE(diagramFaces(sum).ok());
  // Cut anywhere, even inside a factor, the closure still splits into its three factors.
  for (std::size_t r = 0; r < sum.passes.size(); r += 3) {
    const std::vector<SignedCode> parts = diagramFactors(turned(sum, r, false));
    ASSERT_EQ(parts.size(), 3u) << r;
    std::multiset<std::string> keys,
        expected = {canonicalKey(t, true), canonicalKey(e, true), canonicalKey(mirrored(t), true)};
    for (const SignedCode& p : parts) keys.insert(canonicalKey(p, true));
    EXPECT_EQ(keys, expected) << r;
  }
}

// A factor nested in a stretch of another: the figure-eight's code inserted between two
// passes of the trefoil's. The factors come in the order of their first passes.
TEST(SignedCode, NestedFactorsComeInTheOrderOfTheirFirstPasses) {
  const SignedCode t = knot::test::signedCodeOfPD(kTrefoilPD);
  const SignedCode e = knot::test::signedCodeOfPD("[[4,2,5,1],[8,6,1,5],[6,3,7,4],[2,7,3,8]]");
  SignedCode nested;
  nested.signs = t.signs;
  nested.signs.insert(nested.signs.end(), e.signs.begin(), e.signs.end());
  for (std::size_t i = 0; i < t.passes.size(); ++i) {
    nested.passes.push_back(t.passes[i]);
    if (i == 1)
      for (const Pass& p : e.passes) nested.passes.push_back({p.label + t.crossingCount(), p.over});
  }
  ASSERT_TRUE(diagramFaces(nested).ok());
  const std::vector<SignedCode> parts = diagramFactors(nested);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(canonicalKey(parts[0], true), canonicalKey(t, true));
  EXPECT_EQ(canonicalKey(parts[1], true), canonicalKey(e, true));
}

// Large codes split in O(m log m): a prime one of 40 000 crossings stays whole, a sum of
// 5 000 trefoils splits into them.
TEST(SignedCode, LargeCodesSplitQuickly) {
  SignedCode torus;  // T(2, 40001)
  const int n = 40001;
  for (int i = 0; i < 2 * n; ++i) torus.passes.push_back({i % n + 1, i % 2 == 0});
  torus.signs.assign(n, 1);
  SignedCode sum;
  const SignedCode t = knot::test::signedCodeOfPD(kTrefoilPD);
  for (int i = 0; i < 5000; ++i) sum = connectedSum(sum, t);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(diagramFactors(torus).size(), 1u);
  const std::vector<SignedCode> parts = diagramFactors(sum);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(parts.size(), 5000u);
  for (const SignedCode& p : parts) EXPECT_EQ(canonicalKey(p, true), canonicalKey(t, true));
  EXPECT_LT(seconds, 2.0);
}

TEST(SignedCode, OpenCodesTakeTheirEmbeddingsSigns) {
  auto parsed = parseKnotCode("1+ 2- 3+ 1- 2+ 3-");
  ASSERT_TRUE(parsed.ok());
  auto c = signedCodeOfOpen(parsed->open);
  ASSERT_TRUE(c.ok());
  EXPECT_TRUE(diagramFaces(c.value()).ok());
  EXPECT_TRUE(c->signs == (std::vector<int>{1, 1, 1}) || c->signs == (std::vector<int>{-1, -1, -1}));
  auto bad = parseKnotCode("1+ 2- 1- 2+");
  ASSERT_TRUE(bad.ok());
  auto none = signedCodeOfOpen(bad->open);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("no planar diagram"), std::string::npos);
}
