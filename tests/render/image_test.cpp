#include "render/image.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_support.hpp"

namespace knot::render {
namespace {

Image pattern(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.at(x, y);
      p[0] = std::uint8_t(x * 7), p[1] = std::uint8_t(y * 11), p[2] = std::uint8_t(x ^ y), p[3] = std::uint8_t(255 - x);
    }
  return img;
}

TEST(ImageTest, PngRoundTripKeepsEveryByte) {
  const std::string dir = test::tempDir("png");
  const Image img = pattern(37, 19);
  ASSERT_TRUE(writePng(img, dir + "/a.png").ok());
  auto back = readPng(dir + "/a.png");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->width, 37);
  EXPECT_EQ(back->height, 19);
  EXPECT_EQ(back->rgba, img.rgba);
}

TEST(ImageTest, EncodingIsDeterministic) {
  const Image img = pattern(64, 48);
  auto a = encodePng(img), b = encodePng(img);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.value(), b.value());
  EXPECT_EQ(a.value().substr(1, 3), "PNG");
}

TEST(ImageTest, AtomicWriteLeavesOnlyTheTarget) {
  const std::string dir = test::tempDir("atomic");
  ASSERT_TRUE(writeFileAtomic(dir + "/x.txt", "hello").ok());
  ASSERT_TRUE(writeFileAtomic(dir + "/x.txt", "again").ok());
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(e.path().filename(), "x.txt");
  }
  EXPECT_EQ(files, 1u);
  std::ifstream in(dir + "/x.txt");
  std::string s;
  in >> s;
  EXPECT_EQ(s, "again");
}

TEST(ImageTest, WriteIntoMissingFolderIsARuntimeError) {
  auto r = writePng(pattern(2, 2), "/nonexistent-folder-knotbench/a.png");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, core::ErrorKind::Runtime);
  EXPECT_NE(r.error().message.find("cannot write"), std::string::npos);
}

TEST(ImageTest, ReadingANonPngFails) {
  const std::string dir = test::tempDir("notpng");
  std::ofstream(dir + "/a.png") << "this is text";
  auto r = readPng(dir + "/a.png");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("not a PNG"), std::string::npos);
}

TEST(ImageTest, BlitClipsToTheDestination) {
  Image dst(4, 3, 0x000000ff);
  Image src(3, 3, 0xff0000ff);
  blitImage(dst, src, 2, 1);
  EXPECT_EQ(dst.at(1, 1)[0], 0);
  EXPECT_EQ(dst.at(2, 1)[0], 255);
  EXPECT_EQ(dst.at(3, 2)[0], 255);
  EXPECT_EQ(dst.at(2, 0)[0], 0);
}

}  // namespace
}  // namespace knot::render
