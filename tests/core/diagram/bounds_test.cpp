// Tests of the grasp and fold figures (Theorems 10–15, Corollary 1).
#include "core/diagram/bounds.hpp"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>

#include "core/diagram/certificate.hpp"
#include "core/codes/gauss_parser.hpp"

namespace knot::core {
namespace {

TEST(Bounds, SegmentsLowerBoundOfThePapersKnots) {
  EXPECT_EQ(segmentsLowerBound(3), 4);  // overhand: (3 + 5) / 2 exactly
  EXPECT_EQ(segmentsLowerBound(4), 5);  // figure-eight: (3 + √33) / 2 ≈ 4.37
  EXPECT_EQ(segmentsLowerBound(8), 6);  // double coin: (3 + √65) / 2 ≈ 5.53
  EXPECT_EQ(segmentsLowerBound(1), 3);
  EXPECT_EQ(segmentsLowerBound(0), 2);
}

TEST(Bounds, SegmentsLowerBoundIsLemma4sCount) {
  // Lemma 4: n sequential segments make at most (n−1)(n−2)/2 crossings, so the bound is
  // the least n reaching k. Checked by brute force, including every triangular k where
  // √(8k+1) is an integer and a floating-point ceiling is most fragile.
  long long n = 2;
  for (int k = 0; k <= 200000; ++k) {
    while ((n - 1) * (n - 2) / 2 < k) ++n;
    ASSERT_EQ(segmentsLowerBound(k), n) << "k=" << k;
  }
}

TEST(Bounds, SegmentsLowerBoundForHugeK) {
  // k = T(m) = m(m+1)/2 is triangular: 8k+1 = (2m+1)², bound m + 2.
  const long long m = 65000;
  const int k = static_cast<int>(m * (m + 1) / 2);
  EXPECT_EQ(segmentsLowerBound(k), m + 2);
  EXPECT_EQ(segmentsLowerBound(k + 1), m + 3);
  EXPECT_GT(segmentsLowerBound(INT_MAX), 65000);
}

TEST(Bounds, FiguresOfTheDoubleCoin) {
  const GraspBounds b = graspBounds(8);
  EXPECT_EQ(b.crossings, 8);
  EXPECT_EQ(b.segmentsLower, 6);
  EXPECT_EQ(b.segmentsUpper, 15);  // Fig. 6 uses 15 segments
  EXPECT_EQ(b.fingersLower, 7);
  EXPECT_EQ(b.fingersUpper, 16);
  EXPECT_EQ(b.foldLinks, 45);
  EXPECT_EQ(b.foldFingers, 46);
  EXPECT_EQ(b.slidingFingers, 16);
}

TEST(Bounds, UseOfADiagram) {
  // A 4-segment overhand: 4 segments, 5 fingers, within 4…5 and 5…6.
  std::vector<Eigen::Vector2d> p = {{-2, 2}, {5, 3}, {1, 0}, {2, 4}, {2, 0}};
  auto d = certifyDiagram(parseGaussCode("1+ 2- 3+ 1- 2+ 3-").value(), p, "hand");
  ASSERT_TRUE(d.ok());
  GraspUse u = graspUse(*d);
  EXPECT_EQ(u.segments, 4);
  EXPECT_EQ(u.fingers, 5);
  EXPECT_TRUE(u.segmentsWithinBounds);
  EXPECT_TRUE(u.fingersWithinBounds);
  // A kink drawn with 4 segments exceeds 2k − 1 = 1.
  std::vector<Eigen::Vector2d> q = {{0, 0}, {4, 0}, {4, 2}, {2, 0}, {1, -2}};
  auto e = certifyDiagram(parseGaussCode("1+ 1-").value(), q, "hand");
  ASSERT_TRUE(e.ok());
  GraspUse v = graspUse(*e);
  EXPECT_EQ(v.segments, 4);
  EXPECT_FALSE(v.segmentsWithinBounds);
  EXPECT_FALSE(v.fingersWithinBounds);
}

}  // namespace
}  // namespace knot::core
