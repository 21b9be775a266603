// Title and caption bands without GL: wrapping in the renderer's font, band heights, band
// images drawn by the recording back end, and stacking.
#include "render/frame_layout.hpp"

#include <gtest/gtest.h>

#include "render/renderer.hpp"
#include "render/text.hpp"

namespace knot::render {
namespace {

TEST(FrameLayout, TextWrapsAtSpacesWithinTheWidth) {
  const std::string text = "The end is pulled back through the crossings along the rod";
  auto one = wrapText(text, 18, 2000);
  ASSERT_TRUE(one.ok()) << one.error().message;
  EXPECT_EQ(one->lines, std::vector<std::string>{text});
  auto narrow = wrapText(text, 18, 260);
  ASSERT_TRUE(narrow.ok());
  ASSERT_GE(narrow->lines.size(), 2u);
  auto atlas = FontAtlas::build(fontPath(), 18);
  ASSERT_TRUE(atlas.ok());
  std::string joined;
  for (const std::string& l : narrow->lines) {
    EXPECT_LE(atlas->textWidth(l), 260) << l;
    joined += (joined.empty() ? "" : " ") + l;
  }
  EXPECT_EQ(joined, text);  // nothing lost, words kept whole
}

TEST(FrameLayout, TextShrinksToFitItsLines) {
  const std::string text = "The hand lets go of the end, two fingers hold the loop, and the hand takes the end again";
  auto w = wrapText(text, 18, 200, 2);
  ASSERT_TRUE(w.ok());
  EXPECT_LE(w->lines.size(), 2u);
  EXPECT_LT(w->pixelSize, 18.0f);
  EXPECT_GE(w->pixelSize, 8.0f);
  EXPECT_TRUE(wrapText("", 18, 100)->lines.empty());
}

TEST(FrameLayout, BandsGrowWithTheirLines) {
  EXPECT_EQ(bandHeight(0, 18), 0);
  EXPECT_GT(bandHeight(2, 18), bandHeight(1, 18));
  EXPECT_GE(bandHeight(1, 18), 18 + 6);  // a line and a margin
  EXPECT_FLOAT_EQ(captionPixels(360), 18);
  EXPECT_FLOAT_EQ(captionPixels(120), 12);  // never below 12
  EXPECT_GT(titlePixels(360), captionPixels(360));
  const Color band = bandColor(Color::hex(0xffffff));
  EXPECT_LT(band.r, 1.0f);  // a shade darker than the background
  EXPECT_GT(band.r, 0.9f);
}

TEST(FrameLayout, ABandHoldsItsLinesCentred) {
  auto recorder = std::make_shared<FrameRecorder>("");
  auto renderer = Renderer::recording(recorder);
  auto img = renderBand(*renderer, 400, 60, {{"first line", 16, Color::hex(0x1b1b1b)}, {"second", 12, Color::hex(0x4a5059)}},
                        Color::hex(0xffffff), 4);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(img->width, 400);
  EXPECT_EQ(img->height, 60);
  const auto frames = recorder->frames();
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].labels.size(), 2u);
  EXPECT_EQ(frames[0].labels[0].text, "first line");
  EXPECT_DOUBLE_EQ(frames[0].labels[0].pixel.x(), 200);
  EXPECT_LT(frames[0].labels[0].pixel.y(), frames[0].labels[1].pixel.y());
  EXPECT_GT(frames[0].labels[0].pixel.y(), 0);
  EXPECT_LT(frames[0].labels[1].pixel.y(), 60);
  EXPECT_TRUE(frames[0].meshes.empty());  // text only
}

TEST(FrameLayout, ImagesStackTopFirst) {
  Image a(4, 2, 0xff0000ff), b(4, 3, 0x00ff00ff);
  const Image s = stackImages({&a, &b});
  EXPECT_EQ(s.width, 4);
  EXPECT_EQ(s.height, 5);
  EXPECT_EQ(s.rgba[0], 0xff);  // red on top
  EXPECT_EQ(s.rgba[std::size_t(4 * 4 * 4)], 0x00);
  EXPECT_EQ(s.rgba[std::size_t(4 * 4 * 4) + 1], 0xff);  // row 4 is green
}

}  // namespace
}  // namespace knot::render
