// The values both front ends parse: colours, numbers, sizes, sample counts, frame rates.
#include "app/exec/values.hpp"

#include <gtest/gtest.h>

namespace knot::app {
namespace {

TEST(Colours, HexNamesAndBareDigits) {
  EXPECT_EQ(parseColour("#fff"), (render::Color{1, 1, 1, 1}));
  EXPECT_EQ(parseColour("#00000080").value().a, 128 / 255.0f);
  EXPECT_EQ(parseColour("black"), (render::Color{0, 0, 0, 1}));
  EXPECT_EQ(parseColour("ff8000"), render::Color::hex(0xff8000));  // the command line's RRGGBB
  EXPECT_EQ(parseColour("#ff8000"), render::Color::hex(0xff8000));
  EXPECT_FALSE(parseColour("#12345").has_value());
  EXPECT_FALSE(parseColour("#ggg").has_value());
  EXPECT_FALSE(parseColour("nocolour").has_value());
  // A short bare word is never a colour, even when its letters are hex digits.
  EXPECT_FALSE(parseColour("bad").has_value());
  EXPECT_FALSE(parseColour("fade").has_value());
}

TEST(Numbers, WholeTokensOnly) {
  EXPECT_EQ(parseNumber("3"), 3.0);
  EXPECT_EQ(parseNumber("-0.5"), -0.5);
  EXPECT_EQ(parseNumber("1e3"), 1000.0);
  for (const char* bad : {"", "3abc", " 3", "3 ", "inf", "nan", "0x10", "1e999", "--1"})
    EXPECT_FALSE(parseNumber(bad).has_value()) << bad;
  EXPECT_EQ(parseInteger("7", 0, 10), 7);
  EXPECT_FALSE(parseInteger("7.5", 0, 10).has_value());
  EXPECT_FALSE(parseInteger("-1", 0, 10).has_value());
  EXPECT_FALSE(parseInteger("1e30", 0, 1000000).has_value());
}

TEST(Sizes, WidthByHeightWithinTheLimit) {
  auto s = parseImageSize("1280x720");
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->width, 1280);
  EXPECT_EQ(s->height, 720);
  EXPECT_TRUE(parseImageSize("8192X8192").ok());
  for (const char* bad : {"1280", "0x10", "8193x10", "12.5x10", "axb", "10x"})
    EXPECT_FALSE(parseImageSize(bad).ok()) << bad;
  EXPECT_NE(parseImageSize("9000x10").error().message.find("1 to 8192"), std::string::npos);
}

TEST(Limits, SamplesAndFps) {
  EXPECT_EQ(checkSamples(0).value(), 1);
  EXPECT_EQ(checkSamples(4).value(), 4);
  EXPECT_FALSE(checkSamples(3).ok());
  EXPECT_FALSE(checkSamples(32).ok());
  EXPECT_TRUE(checkFps(1000).ok());
  EXPECT_FALSE(checkFps(0).ok());
  EXPECT_FALSE(checkFps(1001).ok());
  EXPECT_EQ(checkFps(2000).error().message, "fps must be between 0 and 1000");
}

}  // namespace
}  // namespace knot::app
