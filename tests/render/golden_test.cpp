#include "render/golden.hpp"

#include <gtest/gtest.h>

namespace knot::render {
namespace {

TEST(GoldenTest, IdenticalImagesMatchExactly) {
  Image a(10, 10, 0x808080ff);
  const auto c = compareImages(a, a);
  EXPECT_TRUE(c.exact);
  EXPECT_TRUE(c.withinTolerance);
}

TEST(GoldenTest, SmallDeltasAreTolerated) {
  Image a(100, 100, 0x808080ff), b = a;
  for (int i = 0; i < 500; ++i) b.rgba[std::size_t(i) * 4] += 3;
  const auto c = compareImages(b, a);
  EXPECT_FALSE(c.exact);
  EXPECT_EQ(c.differingPixels, 0u);
  EXPECT_EQ(c.maxChannelDelta, 3);
  EXPECT_TRUE(c.withinTolerance);
}

TEST(GoldenTest, RatioStaysFarBelowTheAntiAliasingChange) {
  // 0.65 % of the pixels changing (what removing MSAA does) must fail.
  Image a(1280, 720, 0xffffffff), b = a;
  const std::size_t n = 1280 * 720 * 65 / 10000;
  for (std::size_t i = 0; i < n; ++i) b.rgba[i * 4 * 3] = 0;
  const auto c = compareImages(b, a);
  EXPECT_EQ(c.differingPixels, n);
  EXPECT_FALSE(c.withinTolerance) << c.summary;
  EXPECT_NE(c.summary.find("thresholds"), std::string::npos);
}

TEST(GoldenTest, SizeMismatchFails) {
  const auto c = compareImages(Image(3, 3), Image(3, 4));
  EXPECT_FALSE(c.sizeMatches);
  EXPECT_FALSE(c.withinTolerance);
}

TEST(GoldenTest, DiffImageMarksDifferencesInRed) {
  Image a(2, 1, 0xffffffff), b = a;
  b.at(1, 0)[1] = 0;
  const Image d = diffImage(b, a);
  EXPECT_EQ(d.at(1, 0)[0], 255);
  EXPECT_EQ(d.at(1, 0)[1], 0);
  EXPECT_EQ(d.at(0, 0)[0], d.at(0, 0)[1]);
}

}  // namespace
}  // namespace knot::render
