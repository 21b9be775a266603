#include "render/video_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/gif_palette.hpp"
#include "render/video_join.hpp"
#include "render/video_probe.hpp"
#include "test_support.hpp"

using namespace knot::render;
namespace fs = std::filesystem;

namespace {

// A synthetic frame: a white background with a shaded disc that moves with n.
std::vector<std::uint8_t> syntheticFrame(int w, int h, int n) {
  std::vector<std::uint8_t> px(std::size_t(w) * h * 4, 255);
  const double cx = w * (0.3 + 0.02 * n), cy = h * 0.5, r = h * 0.3;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double d = std::hypot(x - cx, y - cy) / r;
      if (d > 1) continue;
      std::uint8_t* p = px.data() + (std::size_t(y) * w + x) * 4;
      p[0] = static_cast<std::uint8_t>(200 - 120 * d);
      p[1] = static_cast<std::uint8_t>(80 + 60 * d);
      p[2] = static_cast<std::uint8_t>(40 + 30 * (x % 7) / 7.0);
    }
  return px;
}

// Writes `count` synthetic frames to `path`; returns the files written.
std::vector<std::string> writeFrames(const std::string& path, int w, int h, int count, int first = 0,
                                     GifDither dither = VideoOptions{}.gifDither) {
  VideoOptions o;
  o.width = w;
  o.height = h;
  o.gifDither = dither;
  o.fps = 24;
  auto writer = VideoWriter::open(path, o);
  EXPECT_TRUE(writer.ok()) << (writer.ok() ? "" : writer.error().message);
  if (!writer.ok()) return {};
  for (int n = first; n < first + count; ++n) {
    auto px = syntheticFrame(w, h, n);
    auto ok = (*writer)->write(n, FrameView{px.data(), w, h});
    EXPECT_TRUE(ok.ok()) << (ok.ok() ? "" : ok.error().message);
  }
  auto files = (*writer)->finish();
  EXPECT_TRUE(files.ok()) << (files.ok() ? "" : files.error().message);
  return files.ok() ? *files : std::vector<std::string>{};
}



// Mean absolute RGB difference between two RGBA buffers.
double meanAbsDiff(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); i += 4)
    for (int c = 0; c < 3; ++c, ++n) sum += std::abs(int(a[i + c]) - int(b[i + c]));
  return n ? sum / n : 1e9;
}

}  // namespace

TEST(VideoWriter, KindFromPath) {
  EXPECT_EQ(*videoKindForPath("out.mp4"), VideoKind::Mp4);
  EXPECT_EQ(*videoKindForPath("a/b/OUT.MP4"), VideoKind::Mp4);
  EXPECT_EQ(*videoKindForPath("slides.gif"), VideoKind::Gif);
  EXPECT_EQ(*videoKindForPath("x.webm"), VideoKind::WebM);
  EXPECT_EQ(*videoKindForPath("frames/%04d.png"), VideoKind::PngSequence);
  EXPECT_EQ(*videoKindForPath("f%d.png"), VideoKind::PngSequence);
  EXPECT_EQ(videoKindForPath("still.png").error().message,
            "output 'still.png': an animation to PNG needs a frame template such as frames/%04d.png");
  EXPECT_FALSE(videoKindForPath("frames/%04d.jpg").ok());
  EXPECT_FALSE(videoKindForPath("f%d_%d.png").ok());
  EXPECT_FALSE(videoKindForPath("f%s.png").ok());
  EXPECT_FALSE(videoKindForPath("out.avi").ok());
  EXPECT_EQ(*videoKindForPath("100%%_%03d.png"), VideoKind::PngSequence);
}

TEST(VideoWriter, ExpandsFrameTemplates) {
  EXPECT_EQ(*expandFrameTemplate("frames/%04d.png", 7), "frames/0007.png");
  EXPECT_EQ(*expandFrameTemplate("f%d.png", 123), "f123.png");
  EXPECT_EQ(*expandFrameTemplate("100%%_%03d.png", 5), "100%_005.png");
  EXPECT_FALSE(expandFrameTemplate("f.png", 1).ok());
  EXPECT_FALSE(expandFrameTemplate("f%s.png", 1).ok());
}

TEST(VideoWriter, Mp4FrameCountSizeAndContent) {
  const std::string dir = knot::test::tempDir("mp4");
  const std::string path = dir + "/orbit.mp4";
  auto files = writeFrames(path, 96, 64, 12);
  ASSERT_EQ(files, std::vector<std::string>{path});
  auto probe = probeVideo(path);
  ASSERT_TRUE(probe.ok()) << probe.error().message;
  EXPECT_EQ(probe->codec, "h264");
  EXPECT_EQ(probe->pixelFormat, "yuv420p");
  EXPECT_EQ(probe->width, 96);
  EXPECT_EQ(probe->height, 64);
  EXPECT_EQ(probe->frames, 12);
  EXPECT_NEAR(probe->fps, 24, 1e-6);
  EXPECT_NEAR(probe->duration, 0.5, 1e-6);
  auto decoded = decodeVideoFrames(path);
  ASSERT_TRUE(decoded.ok());
  ASSERT_EQ(decoded->size(), 12u);
  // Frames come back in order and close to what went in (lossy, but not by much).
  for (int n : {0, 5, 11}) EXPECT_LT(meanAbsDiff((*decoded)[std::size_t(n)], syntheticFrame(96, 64, n)), 3.0) << n;
  EXPECT_GT(meanAbsDiff((*decoded)[0], syntheticFrame(96, 64, 11)), 5.0);
  // Only the output is left in the folder: no temporary files.
  EXPECT_EQ(knot::test::listDir(dir), std::vector<std::string>{"orbit.mp4"});
}

TEST(VideoWriter, OddSizesAreRefusedForYuv420) {
  const std::string dir = knot::test::tempDir("odd");
  VideoOptions o;
  o.width = 641;
  o.height = 360;
  auto w = VideoWriter::open(dir + "/x.mp4", o);
  ASSERT_FALSE(w.ok());
  EXPECT_EQ(w.error().kind, knot::core::ErrorKind::Input);
  EXPECT_EQ(w.error().message,
            "MP4 (H.264 yuv420p) needs an even width and height, and 641x360 is not; use e.g. --size 640x360");
  o.width = 640;
  o.height = 361;
  EXPECT_FALSE(VideoWriter::open(dir + "/x.webm", o).ok());
  // GIF and PNG frames take any size.
  o.height = 361;
  EXPECT_TRUE(VideoWriter::open(dir + "/x.gif", o).ok());
  EXPECT_TRUE(knot::test::listDir(dir).empty());  // nothing written, not even a temporary file
}

TEST(VideoWriter, EncodesAreDeterministic) {
  const std::string dir = knot::test::tempDir("det");
  for (const char* ext : {"mp4", "gif", "webm"}) {
    const std::string a = dir + "/a." + ext, b = dir + "/b." + ext;
    writeFrames(a, 64, 48, 10);
    writeFrames(b, 64, 48, 10);
    const std::string ba = knot::test::readFile(a), bb = knot::test::readFile(b);
    EXPECT_GT(ba.size(), 100u) << ext;
    EXPECT_TRUE(ba == bb) << ext << ": two encodes of the same frames differ";
  }
}

TEST(VideoWriter, GifTwoPassPaletteDecodesCloseToTheSource) {
  const std::string dir = knot::test::tempDir("gif");
  const std::string path = dir + "/slide.gif";
  writeFrames(path, 80, 60, 8);
  auto probe = probeVideo(path);
  ASSERT_TRUE(probe.ok()) << probe.error().message;
  EXPECT_EQ(probe->codec, "gif");
  EXPECT_EQ(probe->width, 80);
  EXPECT_EQ(probe->height, 60);
  EXPECT_EQ(probe->frames, 8);
  auto decoded = decodeVideoFrames(path);
  ASSERT_TRUE(decoded.ok()) << decoded.error().message;
  ASSERT_EQ(decoded->size(), 8u);
  for (int n = 0; n < 8; ++n) {
    const auto src = syntheticFrame(80, 60, n);
    EXPECT_LT(meanAbsDiff((*decoded)[std::size_t(n)], src), 3.0) << n;
    // The background is held exactly by the palette: the corner pixel is pure white.
    EXPECT_EQ((*decoded)[std::size_t(n)][0], 255);
    EXPECT_EQ((*decoded)[std::size_t(n)][1], 255);
    EXPECT_EQ((*decoded)[std::size_t(n)][2], 255);
  }
  EXPECT_EQ(knot::test::listDir(dir), std::vector<std::string>{"slide.gif"});
}

TEST(VideoWriter, GifNearestColoursAreTheDefaultSmallerAndCloserThanTheDither) {
  // On shaded frames the nearest palette entry gives a smaller file that decodes closer
  // to the source than the ordered dither (as FFmpeg's paletteuse without dither does
  // against its own dithers; docs/animation.md).
  EXPECT_EQ(VideoOptions{}.gifDither, GifDither::None);
  const std::string dir = knot::test::tempDir("gif-dither");
  double err[2] = {0, 0};
  std::uintmax_t bytes[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const std::string path = dir + (k == 0 ? "/nearest.gif" : "/bayer.gif");
    writeFrames(path, 160, 120, 12, 0, k == 0 ? GifDither::None : GifDither::Bayer);
    bytes[k] = fs::file_size(path);
    auto decoded = decodeVideoFrames(path);
    ASSERT_TRUE(decoded.ok()) << decoded.error().message;
    for (int n = 0; n < 12; ++n) err[k] += meanAbsDiff((*decoded)[std::size_t(n)], syntheticFrame(160, 120, n)) / 12;
  }
  EXPECT_LT(bytes[0], bytes[1]);
  EXPECT_LT(err[0], err[1]);
}

TEST(VideoWriter, WebMVp9) {
  const std::string dir = knot::test::tempDir("webm");
  const std::string path = dir + "/clip.webm";
  writeFrames(path, 64, 48, 6);
  auto probe = probeVideo(path);
  ASSERT_TRUE(probe.ok()) << probe.error().message;
  EXPECT_NE(probe->codec.find("vp9"), std::string::npos);
  EXPECT_EQ(probe->width, 64);
  EXPECT_EQ(probe->height, 48);
  EXPECT_EQ(probe->frames, 6);
}

TEST(VideoWriter, AbortLeavesNothingUnderTheFinalName) {
  const std::string dir = knot::test::tempDir("abort");
  for (const char* name : {"a.mp4", "b.gif", "c.webm"}) {
    VideoOptions o;
    o.width = 32;
    o.height = 32;
    auto w = VideoWriter::open(dir + "/" + name, o);
    ASSERT_TRUE(w.ok()) << w.error().message;
    auto px = syntheticFrame(32, 32, 0);
    ASSERT_TRUE((*w)->write(0, FrameView{px.data(), 32, 32}).ok());
    EXPECT_FALSE(knot::test::listDir(dir).empty());  // the temporary file exists while writing
    (*w)->abort();
    EXPECT_TRUE(knot::test::listDir(dir).empty()) << name;
  }
  {
    // Destroying an unfinished writer aborts it too.
    VideoOptions o;
    o.width = 32;
    o.height = 32;
    auto w = VideoWriter::open(dir + "/d.mp4", o);
    ASSERT_TRUE(w.ok());
  }
  EXPECT_TRUE(knot::test::listDir(dir).empty());
}

TEST(VideoWriter, ErrorsNameTheProblem) {
  VideoOptions o;
  o.width = 32;
  o.height = 32;
  auto missing = VideoWriter::open("/nonexistent-knotbench-dir/x.mp4", o);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, knot::core::ErrorKind::Runtime);
  EXPECT_NE(missing.error().message.find("does not exist"), std::string::npos);
  const std::string dir = knot::test::tempDir("err");
  auto w = VideoWriter::open(dir + "/x.mp4", o);
  ASSERT_TRUE(w.ok());
  auto px = syntheticFrame(16, 16, 0);
  EXPECT_FALSE((*w)->write(0, FrameView{px.data(), 16, 16}).ok());  // wrong size
  auto empty = (*w)->finish();
  EXPECT_FALSE(empty.ok());  // no frames
  EXPECT_TRUE(knot::test::listDir(dir).empty());
  o.fps = 0;
  EXPECT_FALSE(VideoWriter::open(dir + "/y.mp4", o).ok());
}

TEST(VideoWriter, PngSequenceNamesFramesByNumber) {
  const std::string dir = knot::test::tempDir("pngseq");
  fs::create_directory(dir + "/frames");
  auto files = writeFrames(dir + "/frames/%04d.png", 40, 30, 3, 100);
  EXPECT_EQ(files, (std::vector<std::string>{dir + "/frames/0100.png", dir + "/frames/0101.png",
                                             dir + "/frames/0102.png"}));
  EXPECT_EQ(knot::test::listDir(dir + "/frames"), (std::vector<std::string>{"0100.png", "0101.png", "0102.png"}));
  const std::string png = knot::test::readFile(dir + "/frames/0100.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  auto missing = VideoWriter::open(dir + "/nope/%04d.png", VideoOptions{40, 30});
  EXPECT_FALSE(missing.ok());
}

TEST(GifPalette, FewColoursAreKeptExactly) {
  // 4 colours: the palette holds each exactly and mapping is lossless.
  const std::uint8_t colours[4][3] = {{255, 255, 255}, {10, 20, 30}, {200, 40, 40}, {40, 200, 41}};
  std::vector<std::uint8_t> rgb;
  for (int i = 0; i < 64; ++i)
    for (int c = 0; c < 3; ++c) rgb.push_back(colours[i % 4][c]);
  GifHistogram h;
  h.add(rgb.data(), 64);
  GifPalette p = h.buildPalette(255);
  ASSERT_EQ(p.colors.size(), 4u);
  GifMapper m(p, GifDither::Bayer);
  std::vector<std::uint8_t> idx(64);
  m.map(rgb.data(), 8, 8, idx.data());
  for (int i = 0; i < 64; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(p.colors[idx[std::size_t(i)]][std::size_t(c)], colours[i % 4][c]);
  EXPECT_EQ(p.argb(0) >> 24, 0xffu);
  EXPECT_EQ(p.argb(255), 0u);  // unused entries are transparent
}

TEST(GifPalette, MedianCutSplitsTheBusiestRegion) {
  // A grey ramp of 256 levels reduced to 16 entries: entries spread over the whole ramp,
  // and every pixel maps within one palette step.
  std::vector<std::uint8_t> rgb;
  for (int v = 0; v < 256; ++v)
    for (int c = 0; c < 3; ++c) rgb.push_back(static_cast<std::uint8_t>(v));
  GifHistogram h;
  h.add(rgb.data(), 256);
  GifPalette p = h.buildPalette(16);
  EXPECT_EQ(p.colors.size(), 16u);
  int lo = 255, hi = 0;
  for (const auto& c : p.colors) {
    lo = std::min<int>(lo, c[0]);
    hi = std::max<int>(hi, c[0]);
  }
  EXPECT_LT(lo, 12);
  EXPECT_GT(hi, 243);
  GifMapper m(p, GifDither::None);
  for (int v = 0; v < 256; v += 5) EXPECT_LE(std::abs(int(p.colors[m.nearest(v, v, v)][0]) - v), 12) << v;
}

TEST(VideoJoin, Mp4SegmentsJoinIntoTheWholeAnimation) {
  const std::string dir = knot::test::tempDir("join");
  // The whole animation, and the same frames rendered as two parts 0-9 and 10-19.
  writeFrames(dir + "/whole.mp4", 64, 48, 20);
  writeFrames(dir + "/part-0000.mp4", 64, 48, 10, 0);
  writeFrames(dir + "/part-0010.mp4", 64, 48, 10, 10);
  auto n = joinVideos({dir + "/part-0000.mp4", dir + "/part-0010.mp4"}, dir + "/joined.mp4");
  ASSERT_TRUE(n.ok()) << n.error().message;
  EXPECT_EQ(*n, 20);
  auto probe = probeVideo(dir + "/joined.mp4");
  ASSERT_TRUE(probe.ok()) << probe.error().message;
  EXPECT_EQ(probe->frames, 20);
  EXPECT_EQ(probe->width, 64);
  EXPECT_EQ(probe->height, 48);
  EXPECT_NEAR(probe->duration, 20 / 24.0, 1e-3);  // time-base rounding at the seam, far below a frame
  auto joined = decodeVideoFrames(dir + "/joined.mp4");
  auto whole = decodeVideoFrames(dir + "/whole.mp4");
  ASSERT_TRUE(joined.ok() && whole.ok());
  ASSERT_EQ(joined->size(), 20u);
  // Frame by frame, in order: each joined frame matches the source frame of its number
  // (both are lossy encodes of it) and is far from its neighbours' sources.
  for (int i = 0; i < 20; ++i) {
    const auto src = syntheticFrame(64, 48, i);
    EXPECT_LT(meanAbsDiff((*joined)[std::size_t(i)], src), 3.0) << i;
    EXPECT_LT(meanAbsDiff((*joined)[std::size_t(i)], (*whole)[std::size_t(i)]), 3.0) << i;
  }
  EXPECT_GT(meanAbsDiff((*joined)[10], syntheticFrame(64, 48, 0)), 5.0);
  // Only the inputs and the result remain: the list file and temporary output are gone.
  EXPECT_EQ(knot::test::listDir(dir), (std::vector<std::string>{"joined.mp4", "part-0000.mp4", "part-0010.mp4", "whole.mp4"}));
}

TEST(VideoJoin, RefusesMismatchedParts) {
  const std::string dir = knot::test::tempDir("joinbad");
  writeFrames(dir + "/a.mp4", 64, 48, 4);
  writeFrames(dir + "/b.mp4", 32, 32, 4);
  auto n = joinVideos({dir + "/a.mp4", dir + "/b.mp4"}, dir + "/j.mp4");
  ASSERT_FALSE(n.ok());
  EXPECT_NE(n.error().message.find("does not match"), std::string::npos) << n.error().message;
  EXPECT_FALSE(joinVideos({dir + "/a.mp4"}, dir + "/j.gif").ok());
  EXPECT_FALSE(fs::exists(dir + "/j.mp4"));
}
