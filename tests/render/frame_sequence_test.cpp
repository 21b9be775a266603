#include "render/frame_sequence.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/video_probe.hpp"
#include "test_support.hpp"

using namespace knot::render;
namespace fs = std::filesystem;

namespace {

std::vector<std::uint8_t> frame(int w, int h, int n) {
  std::vector<std::uint8_t> px(std::size_t(w) * h * 4, 255);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = px.data() + (std::size_t(y) * w + x) * 4;
      p[0] = static_cast<std::uint8_t>((x * 4 + n * 9) & 255);
      p[1] = static_cast<std::uint8_t>((y * 5) & 255);
      p[2] = static_cast<std::uint8_t>((x + y + n * 3) & 255);
    }
  return px;
}

void write(const std::string& path, int w, int h, int first, int count) {
  VideoOptions o;
  o.width = w;
  o.height = h;
  auto wr = VideoWriter::open(path, o);
  ASSERT_TRUE(wr.ok()) << wr.error().message;
  for (int n = first; n < first + count; ++n) {
    auto px = frame(w, h, n);
    ASSERT_TRUE((*wr)->write(n, FrameView{px.data(), w, h}).ok());
  }
  ASSERT_TRUE((*wr)->finish().ok());
}


}  // namespace

TEST(FrameSequence, ListsTheTemplatesFramesOnly) {
  const std::string dir = knot::test::tempDir("seq");
  write(dir + "/f%04d.png", 8, 8, 5, 3);
  std::ofstream(dir + "/f12.png") << "x";       // not a %04d name
  std::ofstream(dir + "/g0006.png") << "x";     // another prefix
  std::ofstream(dir + "/f0007.png.txt") << "x"; // another suffix
  auto frames = listSequenceFrames(dir + "/f%04d.png");
  ASSERT_TRUE(frames.ok()) << frames.error().message;
  EXPECT_EQ(*frames, (std::vector<int>{5, 6, 7}));
  EXPECT_FALSE(listSequenceFrames(dir + "/f.mp4").ok());
  EXPECT_FALSE(listSequenceFrames(dir + "/nope/f%04d.png").ok());
}

TEST(FrameSequence, PngPartsEncodeToTheSameBytesAsADirectEncode) {
  // Two PNG parts (frames 0-5 and 6-11) in one folder are the whole sequence; encoding it
  // gives exactly the MP4 that encoding the frames directly gives (PNG is lossless).
  const std::string dir = knot::test::tempDir("seqenc");
  write(dir + "/%04d.png", 48, 32, 0, 6);
  write(dir + "/%04d.png", 48, 32, 6, 6);
  write(dir + "/direct.mp4", 48, 32, 0, 12);
  VideoOptions o;
  auto n = encodeSequence(dir + "/%04d.png", std::nullopt, dir + "/joined.mp4", o);
  ASSERT_TRUE(n.ok()) << n.error().message;
  EXPECT_EQ(*n, 12);
  const std::string a = knot::test::readFile(dir + "/direct.mp4"), b = knot::test::readFile(dir + "/joined.mp4");
  EXPECT_GT(a.size(), 100u);
  EXPECT_TRUE(a == b) << "PNG parts -> MP4 differs from the direct MP4";
  // A sub-range, and GIF output.
  auto g = encodeSequence(dir + "/%04d.png", knot::core::FrameRange{3, 8}, dir + "/part.gif", o);
  ASSERT_TRUE(g.ok()) << g.error().message;
  auto probe = probeVideo(dir + "/part.gif");
  ASSERT_TRUE(probe.ok());
  EXPECT_EQ(probe->frames, 6);
  EXPECT_EQ(probe->width, 48);
}

TEST(FrameSequence, AGapIsAnError) {
  const std::string dir = knot::test::tempDir("seqgap");
  write(dir + "/%04d.png", 16, 16, 0, 3);
  write(dir + "/%04d.png", 16, 16, 4, 2);
  auto n = encodeSequence(dir + "/%04d.png", std::nullopt, dir + "/x.mp4", VideoOptions{});
  ASSERT_FALSE(n.ok());
  EXPECT_EQ(n.error().message, "frame 3 (" + dir + "/0003.png) is missing from the sequence 0-5");
  EXPECT_FALSE(fs::exists(dir + "/x.mp4"));
}

