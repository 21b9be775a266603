// The rope measure of the framing tests (tests/support/rope_measure.hpp) on images whose
// answer is known: strips and a ring of known width, the rope's colours against grey.
#include <gtest/gtest.h>

#include <cmath>

#include "support/rope_measure.hpp"

namespace knot::test {
namespace {

TEST(RopeMeasure, TheRopesColoursAndNothingGrey) {
  // The default gradient's ends and middle, lit and in shade.
  for (unsigned v : {0x2a6fdbu, 0xd9352bu, 0x82528au, 0x41225au, 0x9c2a22u, 0x1d4c96u})
    EXPECT_TRUE(ropePixel((v >> 16) & 255, (v >> 8) & 255, v & 255)) << std::hex << v;
  // Background, grid, shadow, text, posts, released fingers, and the fingertips' skin.
  for (unsigned v : {0xffffffu, 0xc9ccd1u, 0xa0a4aau, 0x8c8c8cu, 0x1b1b1bu, 0xb9bdc4u, 0x7d8590u, 0xe3b89au, 0x9c7a62u})
    EXPECT_FALSE(ropePixel((v >> 16) & 255, (v >> 8) & 255, v & 255)) << std::hex << v;
}

TEST(RopeMeasure, StripsOfKnownWidth) {
  for (int w : {3, 8, 12, 21}) {
    const int W = 200, H = 100;
    std::vector<unsigned char> m(std::size_t(W) * H, 0);
    // A horizontal strip w rows tall and a vertical one w columns wide.
    for (int y = 20; y < 20 + w; ++y)
      for (int x = 10; x < 190; ++x) m[std::size_t(y) * W + x] = 1;
    for (int y = 5; y < 95; ++y)
      for (int x = 150; x < 150 + w; ++x) m[std::size_t(y) * W + x] = 1;
    const RopeMeasure r = measureRope(m, W, H);
    EXPECT_NEAR(r.medianWidth, w, 0.6) << w;
    std::size_t on = 0;
    for (unsigned char c : m) on += c;
    EXPECT_DOUBLE_EQ(r.coverage, double(on) / (W * H));
  }
}

TEST(RopeMeasure, ARingAndAnImage) {
  // A ring 10 px wide (radii 30 to 40) in the rope's red on white.
  render::Image img(120, 120, 0xffffffffu);
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 120; ++x) {
      const double d = std::hypot(x + 0.5 - 60, y + 0.5 - 60);
      if (d >= 30 && d < 40) {
        std::uint8_t* p = &img.rgba[(std::size_t(y) * 120 + x) * 4];
        p[0] = 0xd9, p[1] = 0x35, p[2] = 0x2b;
      }
    }
  const RopeMeasure r = measureRope(img);
  EXPECT_NEAR(r.medianWidth, 10, 1.0);
  EXPECT_NEAR(r.coverage, M_PI * (40 * 40 - 30 * 30) / (120.0 * 120), 0.01);
  EXPECT_EQ(measureRope(render::Image(50, 40, 0xffffffffu)).medianWidth, 0);
}

}  // namespace
}  // namespace knot::test
