#include "core/codes/jones.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "core/codes/gauss_parser.hpp"
#include "core/codes/pd_code.hpp"

using namespace knot::core;

namespace {

LaurentPolynomial poly(const char* s) {
  auto p = parseLaurentPolynomial(s);
  EXPECT_TRUE(p.ok()) << s << ": " << (p.ok() ? "" : p.error().message);
  return p.ok() ? p.value() : LaurentPolynomial();
}

LaurentPolynomial jonesOf(const Result<PlanarDiagram>& pd) {
  EXPECT_TRUE(pd.ok()) << (pd.ok() ? "" : pd.error().message);
  if (!pd) return {};
  auto v = jonesPolynomial(pd.value());
  EXPECT_TRUE(v.ok()) << (v.ok() ? "" : v.error().message);
  return v.ok() ? v.value() : LaurentPolynomial();
}

// The right-handed trefoil in KnotInfo's PD convention (positive crossings).
const char* kRightTrefoilPD = "[[1,5,2,4],[3,1,4,6],[5,3,6,2]]";

// The braid (σ1 σ2 … σ(p−1))^q, whose closure is the torus knot T(p, q).
std::vector<int> torusBraid(int p, int q) {
  std::vector<int> w;
  for (int r = 0; r < q; ++r)
    for (int i = 1; i < p; ++i) w.push_back(i);
  return w;
}

// V(T(p,q)) = t^((p−1)(q−1)/2) (1 − t^(p+1) − t^(q+1) + t^(p+q)) / (1 − t²), by long
// division in the test itself.
LaurentPolynomial torusJones(int p, int q) {
  std::vector<long long> num(p + q + 1, 0);
  num[0] += 1;
  num[p + 1] -= 1;
  num[q + 1] -= 1;
  num[p + q] += 1;
  // Divide by 1 − t² from the low end: quot[i] = num[i] + quot[i−2].
  LaurentPolynomial v;
  std::vector<long long> quot(p + q + 1, 0);
  for (int i = 0; i + 2 <= p + q; ++i) {
    quot[i] = num[i] + (i >= 2 ? quot[i - 2] : 0);
    v += LaurentPolynomial::monomial(quot[i], i + (p - 1) * (q - 1) / 2);
  }
  return v;
}

// A signed Gauss code of the connected sum: the second code's labels shifted past the first's.
SignedGaussCode connectedSum(const SignedGaussCode& a, const SignedGaussCode& b) {
  std::vector<Pass> p = a.code.passes();
  const int k = a.code.crossingCount();
  for (Pass x : b.code.passes()) p.push_back({x.label + k, x.over});
  std::vector<int> s = a.signs;
  s.insert(s.end(), b.signs.begin(), b.signs.end());
  return {ClosedGaussCode::fromPasses(p).value(), s};
}

SignedGaussCode mirrorOf(const SignedGaussCode& a) {
  std::vector<Pass> p = a.code.passes();
  for (Pass& x : p) x.over = !x.over;
  std::vector<int> s = a.signs;
  for (int& x : s) x = -x;
  return {ClosedGaussCode::fromPasses(p).value(), s};
}

}  // namespace

TEST(LaurentPolynomial, FormatsInKnotInfoStyle) {
  LaurentPolynomial p = LaurentPolynomial::monomial(1, 1) + LaurentPolynomial::monomial(1, 3) -
                        LaurentPolynomial::monomial(1, 4);
  EXPECT_EQ(p.toString(), "t+ t^3-t^4");
  LaurentPolynomial q = LaurentPolynomial::monomial(1, -2) - LaurentPolynomial::monomial(1, -1) +
                        LaurentPolynomial::constant(1) - LaurentPolynomial::monomial(1, 1) +
                        LaurentPolynomial::monomial(1, 2);
  EXPECT_EQ(q.toString(), "t^(-2)-t^(-1)+ 1-t+ t^2");
  EXPECT_EQ((LaurentPolynomial::monomial(-1, -3) + LaurentPolynomial::monomial(2, -2)).toString(),
            "-t^(-3)+ 2*t^(-2)");
  EXPECT_EQ(LaurentPolynomial().toString(), "0");
  EXPECT_EQ(LaurentPolynomial::constant(-2).toString(), "-2");
}

TEST(LaurentPolynomial, ParsesWhatItFormats) {
  for (const char* s : {"t+ t^3-t^4", "t^(-2)-t^(-1)+ 1-t+ t^2", "-t^(-3)+ 2*t^(-2)-2*t^(-1)+ 3-2*t",
                        "t^2+ t^4-t^5+ t^6-t^7", "-1", "0", "12*t^(-10)"}) {
    auto p = parseLaurentPolynomial(s);
    ASSERT_TRUE(p.ok()) << s << ": " << p.error().message;
    EXPECT_EQ(p->toString(), s);
  }
  // Other spellings of the same polynomial.
  EXPECT_EQ(poly("t^-2 - t^{-1} + 1 - t + t ^ 2"), poly("t^(-2)-t^(-1)+ 1-t+ t^2"));
  EXPECT_EQ(poly("2 t^3 + t^3"), LaurentPolynomial::monomial(3, 3));
  EXPECT_TRUE(poly("t - t").isZero());
}

TEST(LaurentPolynomial, ParseErrorsPointAtTheTerm) {
  auto r = parseLaurentPolynomial("t+ t^3 t^4");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().offset, 7u);
  EXPECT_NE(r.error().message.find("expected '+' or '-'"), std::string::npos);
  r = parseLaurentPolynomial("t+ x");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().offset, 1u);
  r = parseLaurentPolynomial("t^(-2");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("expected ')'"), std::string::npos);
  EXPECT_FALSE(parseLaurentPolynomial("  ").ok());
}

TEST(LaurentPolynomial, Arithmetic) {
  LaurentPolynomial a = poly("1+ t"), b = poly("1-t");
  EXPECT_EQ(a * b, poly("1-t^2"));
  EXPECT_EQ(a - a, LaurentPolynomial());
  EXPECT_EQ(-a, poly("-1-t"));
  EXPECT_EQ(poly("t+ t^3-t^4").mirrored(), poly("-t^(-4)+ t^(-3)+ t^(-1)"));
  EXPECT_EQ(poly("t^(-1)+ 2*t").substitutePower(2), poly("t^(-2)+ 2*t^2"));
  EXPECT_EQ(poly("t^(-1)+ 2*t").coefficient(1), 2);
  EXPECT_EQ(poly("t^(-1)+ 2*t").coefficient(0), 0);
  EXPECT_EQ(poly("t^(-1)+ 2*t").minDegree(), -1);
  EXPECT_EQ(poly("t^(-1)+ 2*t").maxDegree(), 1);
}

TEST(Jones, RightHandedTrefoil) {
  EXPECT_EQ(jonesOf(parsePDCode(kRightTrefoilPD)), poly("t+ t^3-t^4"));
  // Its mirror image: V(1/t), a different polynomial (the trefoil is chiral).
  auto pd = parsePDCode(kRightTrefoilPD);
  ASSERT_TRUE(pd.ok());
  EXPECT_EQ(jonesOf(pd->mirrored()), poly("-t^(-4)+ t^(-3)+ t^(-1)"));
  EXPECT_TRUE(jonesUpToMirror(jonesOf(pd->mirrored()), poly("t+ t^3-t^4")));
  EXPECT_FALSE(jonesUpToMirror(poly("t+ t^3-t^4"), poly("t^(-2)-t^(-1)+ 1-t+ t^2")));
}

TEST(Jones, KauffmanBracketOfTheTrefoil) {
  // ⟨right trefoil⟩ = −A^5 − A^(−3) + A^(−7) (normalised so ⟨O⟩ = 1), writhe 3.
  auto pd = parsePDCode(kRightTrefoilPD);
  ASSERT_TRUE(pd.ok());
  EXPECT_EQ(pd->writhe(), 3);
  auto b = kauffmanBracket(pd.value());
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b.value(), LaurentPolynomial::monomial(-1, 5) - LaurentPolynomial::monomial(1, -3) +
                           LaurentPolynomial::monomial(1, -7));
}

TEST(Jones, FigureEightFromABraid) {
  // σ1 σ2⁻¹ σ1 σ2⁻¹ closes to the figure-eight knot, which is amphichiral.
  LaurentPolynomial v = jonesOf(braidClosureDiagram(3, {1, -2, 1, -2}));
  EXPECT_EQ(v, poly("t^(-2)-t^(-1)+ 1-t+ t^2"));
  EXPECT_EQ(v, v.mirrored());
}

TEST(Jones, UnknotDiagrams) {
  // One kink either way, a Reidemeister II pair, and a twisted braid closure.
  EXPECT_EQ(jonesOf(parsePDCode("[[1,1,2,2]]")), LaurentPolynomial::constant(1));
  EXPECT_EQ(jonesOf(parsePDCode("[[1,2,2,1]]")), LaurentPolynomial::constant(1));
  EXPECT_EQ(jonesOf(braidClosureDiagram(2, {1})), LaurentPolynomial::constant(1));
  EXPECT_EQ(jonesOf(braidClosureDiagram(3, {1, 2})), LaurentPolynomial::constant(1));
  EXPECT_EQ(jonesOf(braidClosureDiagram(4, {1, -2, 3, 2, 2, -2, -2})), LaurentPolynomial::constant(1));
  // A Reidemeister I kink has writhe ±1 and bracket −A^(±3).
  auto kink = parsePDCode("[[1,1,2,2]]");
  ASSERT_TRUE(kink.ok());
  EXPECT_EQ(kink->writhe(), 1);
  EXPECT_EQ(kauffmanBracket(kink.value()).value(), LaurentPolynomial::monomial(-1, 3));
  auto other = parsePDCode("[[1,2,2,1]]");
  ASSERT_TRUE(other.ok());
  EXPECT_EQ(other->writhe(), -1);
  EXPECT_EQ(kauffmanBracket(other.value()).value(), LaurentPolynomial::monomial(-1, -3));
}

TEST(Jones, TorusKnotsMatchTheClosedFormula) {
  for (int q = 3; q <= 17; q += 2) {
    SCOPED_TRACE("T(2," + std::to_string(q) + ")");
    EXPECT_EQ(jonesOf(braidClosureDiagram(2, torusBraid(2, q))), torusJones(2, q));
  }
  for (auto [p, q] : std::vector<std::pair<int, int>>{{3, 4}, {3, 5}, {3, 7}, {4, 5}, {3, 8}, {5, 6}}) {
    SCOPED_TRACE("T(" + std::to_string(p) + "," + std::to_string(q) + ")");
    EXPECT_EQ(jonesOf(braidClosureDiagram(p, torusBraid(p, q))), torusJones(p, q));
  }
}

TEST(Jones, ExactValuesOfSmallKnots) {
  // 5_1 = T(2,5), 7_1 = T(2,7), 8_19 = T(3,4), 10_124 = T(3,5): positive braids.
  EXPECT_EQ(jonesOf(braidClosureDiagram(2, {1, 1, 1, 1, 1})), poly("t^2+ t^4-t^5+ t^6-t^7"));
  EXPECT_EQ(jonesOf(braidClosureDiagram(2, torusBraid(2, 7))), poly("t^3+ t^5-t^6+ t^7-t^8+ t^9-t^10"));
  EXPECT_EQ(jonesOf(braidClosureDiagram(3, torusBraid(3, 4))), poly("t^3+ t^5-t^8"));
  EXPECT_EQ(jonesOf(braidClosureDiagram(3, torusBraid(3, 5))), poly("t^4+ t^6-t^10"));
  // 5_2 as the closure of σ1³ σ2 σ1⁻¹ σ2 (a 3-braid of 5_2), up to mirror image.
  EXPECT_TRUE(jonesUpToMirror(jonesOf(braidClosureDiagram(3, {1, 1, 1, 2, -1, 2})),
                              poly("t-t^2+ 2*t^3-t^4+ t^5-t^6")));
  // 6_1 (stevedore) is σ1² σ2 σ1⁻¹ σ3⁻¹ σ2 σ3⁻¹ on 4 strands.
  EXPECT_TRUE(jonesUpToMirror(jonesOf(braidClosureDiagram(4, {1, 1, 2, -1, -3, 2, -3})),
                              poly("t^(-2)-t^(-1)+ 2-2*t+ t^2-t^3+ t^4")));
}

TEST(Jones, GrannyAndSquareFromPD) {
  auto trefoil = parsePDCode(kRightTrefoilPD);
  ASSERT_TRUE(trefoil.ok());
  auto signed3 = gaussCodeFromPD(trefoil.value());
  ASSERT_TRUE(signed3.ok());
  const LaurentPolynomial j = poly("t+ t^3-t^4");
  const SignedGaussCode granny = connectedSum(signed3.value(), signed3.value());
  const SignedGaussCode square = connectedSum(signed3.value(), mirrorOf(signed3.value()));
  // The same classical code (over/under only) up to relabelling...
  EXPECT_EQ(granny.code.cut(0).toString(), "1- 2+ 3- 1+ 2- 3+ 4- 5+ 6- 4+ 5- 6+");
  EXPECT_EQ(square.code.cut(0).toString(), "1- 2+ 3- 1+ 2- 3+ 4+ 5- 6+ 4- 5+ 6-");
  // ...but PD codes carry the signs, and tell them apart.
  auto grannyPD = parsePDCode(planarDiagramFromPasses(granny.code.passes(), granny.signs).toString());
  auto squarePD = parsePDCode(planarDiagramFromPasses(square.code.passes(), square.signs).toString());
  EXPECT_EQ(jonesOf(grannyPD), j * j);
  EXPECT_EQ(jonesOf(squarePD), j * j.mirrored());
  EXPECT_EQ(jonesOf(squarePD), jonesOf(squarePD).mirrored());  // the square knot is amphichiral
  EXPECT_FALSE(jonesUpToMirror(j * j, j * j.mirrored()));
  EXPECT_EQ(grannyPD->writhe(), 6);
  EXPECT_EQ(squarePD->writhe(), 0);
}

TEST(Jones, MirrorAndRelabellingInvariance) {
  // Cutting the closed code elsewhere relabels the PD; the polynomial stays.
  auto pd = braidClosureDiagram(4, {1, 1, 2, -1, -3, 2, -3});
  ASSERT_TRUE(pd.ok());
  auto g = gaussCodeFromPD(pd.value());
  ASSERT_TRUE(g.ok());
  const LaurentPolynomial v = jonesOf(pd);
  for (std::size_t cut = 0; cut < g->code.size(); ++cut) {
    GaussCode open = g->code.cut(cut);
    // Signs follow the labels: find each new label's old crossing through the pass order.
    std::vector<int> signs(open.crossingCount());
    for (std::size_t i = 0; i < open.size(); ++i)
      signs[open[i].label - 1] = g->signs[g->code.passes()[(i + cut) % g->code.size()].label - 1];
    EXPECT_EQ(jonesOf(planarDiagramFromPasses(open.passes(), signs)), v) << "cut " << cut;
  }
  EXPECT_EQ(jonesOf(pd->mirrored()), v.mirrored());
}
