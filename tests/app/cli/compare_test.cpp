// The layered golden tolerance and its presets, the files a golden check writes and removes,
// and the update policy, on synthetic images and through the CLI.

#include <gtest/gtest.h>

#include <filesystem>

#include "app/exec/golden.hpp"
#include "test_support.hpp"

namespace knot::app {
namespace {

// A 64x48 test card: a gradient with a dark disc, so that edges exist.
render::Image card() {
  render::Image img(64, 48);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      std::uint8_t* p = img.at(x, y);
      const bool disc = (x - 32) * (x - 32) + (y - 24) * (y - 24) < 15 * 15;
      p[0] = disc ? 40 : static_cast<std::uint8_t>(4 * x);
      p[1] = disc ? 30 : static_cast<std::uint8_t>(5 * y);
      p[2] = disc ? 90 : 200;
      p[3] = 255;
    }
  return img;
}

render::GoldenComparison compare(const render::Image& a, const render::Image& b, const std::string& preset) {
  return render::compareImages(a, b, renderTolerance(*tolerancePreset(preset)));
}

TEST(GoldenTolerance, IdenticalImagesMatchExactly) {
  auto c = compare(card(), card(), "exact");
  EXPECT_TRUE(c.exact);
  EXPECT_TRUE(c.withinTolerance);
}

TEST(GoldenTolerance, OnePixelChangeFailsUnderStrict) {
  render::Image b = card();
  b.at(10, 10)[0] ^= 0x40;
  auto strict = compare(card(), b, "strict");
  EXPECT_FALSE(strict.withinTolerance);
  EXPECT_EQ(strict.differingPixels, 1u);
  // Even a 2-level change of one pixel fails under strict, which allows rounding only.
  render::Image c = card();
  c.at(3, 4)[1] += 2;
  EXPECT_FALSE(compare(card(), c, "strict").withinTolerance);
  EXPECT_FALSE(compare(card(), c, "exact").withinTolerance);
}

TEST(GoldenTolerance, TwoLevelChangeEverywherePassesUnderDefault) {
  render::Image b = card();
  for (std::size_t i = 0; i < b.rgba.size(); i += 4)
    for (int k = 0; k < 3; ++k) b.rgba[i + k] = static_cast<std::uint8_t>(b.rgba[i + k] >= 2 ? b.rgba[i + k] - 2 : b.rgba[i + k] + 2);
  auto c = compare(card(), b, "default");
  EXPECT_FALSE(c.exact);
  EXPECT_TRUE(c.withinTolerance);
  EXPECT_EQ(c.differingPixels, 0u);
  EXPECT_EQ(c.maxChannelDelta, 2);
  // Four levels is beyond the channel delta, on every pixel: a mismatch.
  render::Image d = card();
  for (std::size_t i = 0; i < d.rgba.size(); i += 4) d.rgba[i + 2] = static_cast<std::uint8_t>(d.rgba[i + 2] - 4);
  EXPECT_FALSE(compare(card(), d, "default").withinTolerance);
}

TEST(GoldenTolerance, CountAndRatioBothApply) {
  // 10 strongly changed pixels of 3072: 0.33 %, over the default ratio of 0.1 %.
  render::Image b = card();
  for (int i = 0; i < 10; ++i) b.at(i, 0)[0] ^= 0xff;
  auto c = compare(card(), b, "default");
  EXPECT_EQ(c.differingPixels, 10u);
  EXPECT_FALSE(c.withinTolerance);
  Tolerance loose = *tolerancePreset("default");
  loose.maxRatio = 0.01;
  EXPECT_TRUE(render::compareImages(card(), b, renderTolerance(loose)).withinTolerance);
  loose.maxPixels = 9;
  EXPECT_FALSE(render::compareImages(card(), b, renderTolerance(loose)).withinTolerance);
}

TEST(GoldenTolerance, DifferentSizesNeverMatch) {
  render::Image small(32, 24, 0xffffffff);
  auto c = compare(card(), small, "default");
  EXPECT_FALSE(c.sizeMatches);
  EXPECT_FALSE(c.withinTolerance);
}

TEST(GoldenTolerance, Presets) {
  EXPECT_EQ(tolerancePreset("exact")->channelDelta, 0);
  EXPECT_EQ(tolerancePreset("strict")->channelDelta, 1);
  EXPECT_EQ(tolerancePreset("strict")->maxPixels, 0u);
  Tolerance d = *tolerancePreset("default");
  EXPECT_EQ(d.channelDelta, 3);
  EXPECT_EQ(d.maxPixels, 400u);
  EXPECT_DOUBLE_EQ(d.maxRatio, 0.001);
  EXPECT_FALSE(tolerancePreset("lenient").has_value());
}

TEST(GoldenTolerance, DescriptionNamesMetricAndThresholds) {
  render::Image b = card();
  for (int i = 0; i < 5; ++i) b.at(i, 1)[2] = 0;
  Tolerance t = *tolerancePreset("default");
  auto c = render::compareImages(card(), b, renderTolerance(t));
  EXPECT_EQ(describeComparison(c, t),
            "5 pixels differ (0.163 %), max channel delta 200; allowed: channel delta > 3 on at most 400 pixels "
            "and 0.1 % (tolerance default)");
  EXPECT_EQ(describeComparison(compare(card(), card(), "exact"), t), "identical pixels");
}

class GoldenFiles : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = knot::test::tempDir("golden"); }
  GoldenRequest request(const std::string& name, UpdateGoldens u = UpdateGoldens::None) {
    GoldenRequest r;
    r.goldenPath = dir_ + "/golden/" + name + ".png";
    r.outStem = dir_ + "/out/" + name;
    r.tolerance = *tolerancePreset("default");
    r.update = u;
    r.sidecar.glRenderer = "test renderer";
    r.sidecar.glVersion = "1.0";
    r.sidecar.width = 64;
    r.sidecar.height = 48;
    r.sidecar.msaa = 4;
    return r;
  }
  bool exists(const std::string& rel) const { return std::filesystem::exists(dir_ + "/" + rel); }
  // Writes `img` as the golden NAME.png, as --update-goldens=missing does.
  void accept(const std::string& name, const render::Image& img) {
    auto r = checkGolden(img, request(name, UpdateGoldens::Missing));
    ASSERT_TRUE(r.ok() && r->write.has_value());
    ASSERT_TRUE(commitGolden(*r->write).ok());
  }
  std::string dir_;
};

TEST_F(GoldenFiles, AMissingGoldenFailsAndWritesACandidate) {
  auto r = checkGolden(card(), request("a"));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->status, GoldenResult::Status::Missing);
  EXPECT_FALSE(r->passed());
  EXPECT_TRUE(exists("out/a.candidate.png"));
  EXPECT_TRUE(exists("out/a.candidate.json"));
  EXPECT_FALSE(exists("golden/a.png"));
}

TEST_F(GoldenFiles, UpdateMissingWritesTheGoldenAndItsSidecar) {
  auto r = checkGolden(card(), request("b", UpdateGoldens::Missing));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->status, GoldenResult::Status::Accepted);
  EXPECT_TRUE(r->passed());
  // Accepted, not yet written: the caller commits it once the script has completed.
  EXPECT_FALSE(exists("golden/b.png"));
  ASSERT_TRUE(r->write.has_value());
  EXPECT_EQ(r->write->path, dir_ + "/golden/b.png");
  ASSERT_TRUE(commitGolden(*r->write).ok());
  ASSERT_TRUE(exists("golden/b.png"));
  auto side = readSidecar(dir_ + "/golden/b.json");
  ASSERT_TRUE(side.has_value());
  EXPECT_EQ(side->glRenderer, "test renderer");
  EXPECT_EQ(side->glVersion, "1.0");
  EXPECT_EQ(side->width, 64);
  EXPECT_EQ(side->height, 48);
  EXPECT_EQ(side->msaa, 4);
  // Now it exists: the same image matches exactly, and nothing else is written.
  auto again = checkGolden(card(), request("b"));
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->status, GoldenResult::Status::Exact);
  EXPECT_FALSE(exists("out"));
}

TEST_F(GoldenFiles, AMismatchWritesActualExpectedAndDiff) {
  accept("c", card());
  render::Image changed = card();
  for (int y = 0; y < 48; ++y) changed.at(5, y)[0] ^= 0xff;
  GoldenRequest rq = request("c");
  rq.sidecar.glRenderer = "another renderer";
  auto r = checkGolden(changed, rq);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->status, GoldenResult::Status::Mismatch);
  EXPECT_NE(r->message.find("48 pixels differ"), std::string::npos) << r->message;
  EXPECT_TRUE(exists("out/c.actual.png"));
  EXPECT_TRUE(exists("out/c.expected.png"));
  ASSERT_TRUE(exists("out/c.diff.png"));
  auto diff = render::readPng(dir_ + "/out/c.diff.png");
  ASSERT_TRUE(diff.ok());
  const std::uint8_t* red = diff->at(5, 10);
  EXPECT_EQ(red[0], 255);
  EXPECT_EQ(red[1], 0);
  EXPECT_EQ(red[2], 0);
  const std::uint8_t* same = diff->at(20, 10);
  EXPECT_EQ(same[0], same[1]);  // unchanged pixels are grey
  ASSERT_EQ(r->notes.size(), 2u);
  EXPECT_NE(r->notes[1].find("made with 'test renderer'"), std::string::npos) << r->notes[1];
  // --update-goldens=all rewrites it.
  auto upd = checkGolden(changed, request("c", UpdateGoldens::All));
  ASSERT_TRUE(upd.ok());
  EXPECT_EQ(upd->status, GoldenResult::Status::Accepted);
  ASSERT_TRUE(upd->write.has_value());
  ASSERT_TRUE(commitGolden(*upd->write).ok());
  EXPECT_EQ(checkGolden(changed, request("c"))->status, GoldenResult::Status::Exact);
}

TEST_F(GoldenFiles, AVariantGoldenAlsoApproves) {
  accept("v", card());
  render::Image other = card();
  for (int y = 0; y < 48; ++y) other.at(9, y)[1] ^= 0xff;
  EXPECT_EQ(checkGolden(other, request("v"))->status, GoldenResult::Status::Mismatch);
  ASSERT_TRUE(render::writePng(other, dir_ + "/golden/v@other-cpu.png").ok());
  EXPECT_EQ(goldenVariants(dir_ + "/golden/v.png"), (std::vector<std::string>{dir_ + "/golden/v@other-cpu.png"}));
  auto r = checkGolden(other, request("v"));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->status, GoldenResult::Status::Exact);
  EXPECT_EQ(r->message, "golden 'v@other-cpu.png' (a variant of 'v.png'): identical pixels");
  EXPECT_EQ(checkGolden(card(), request("v"))->status, GoldenResult::Status::Exact);
}

TEST_F(GoldenFiles, AStaleCandidateActualAndDiffGoAwayOnceTheCheckPasses) {
  // Missing: a candidate (with its sidecar) is left for review.
  ASSERT_EQ(checkGolden(card(), request("s"))->status, GoldenResult::Status::Missing);
  EXPECT_TRUE(exists("out/s.candidate.png"));
  EXPECT_TRUE(exists("out/s.candidate.json"));
  // Accepted: the golden exists, and the candidate of the missing golden is gone.
  accept("s", card());
  EXPECT_FALSE(exists("out/s.candidate.png"));
  EXPECT_FALSE(exists("out/s.candidate.json"));
  // A mismatch leaves actual, expected and diff; a later passing run removes them.
  render::Image changed = card();
  for (int y = 0; y < 48; ++y) changed.at(3, y)[2] ^= 0xff;
  auto bad = checkGolden(changed, request("s"));
  ASSERT_EQ(bad->status, GoldenResult::Status::Mismatch);
  EXPECT_EQ(bad->actualPath, dir_ + "/out/s.actual.png");
  EXPECT_EQ(bad->diffPath, dir_ + "/out/s.diff.png");
  EXPECT_EQ(bad->measured, "48 pixels differ (1.56 %), max channel delta 145");
  EXPECT_EQ(bad->allowed, "channel delta > 3 on at most 400 pixels and 0.1 % (tolerance default)");
  EXPECT_TRUE(exists("out/s.actual.png") && exists("out/s.expected.png") && exists("out/s.diff.png"));
  auto good = checkGolden(card(), request("s"));
  ASSERT_EQ(good->status, GoldenResult::Status::Exact);
  EXPECT_TRUE(good->actualPath.empty());
  EXPECT_FALSE(exists("out/s.actual.png"));
  EXPECT_FALSE(exists("out/s.expected.png"));
  EXPECT_FALSE(exists("out/s.diff.png"));
  // A golden that goes missing after a mismatch: the stale mismatch files go, a candidate comes.
  ASSERT_EQ(checkGolden(changed, request("s"))->status, GoldenResult::Status::Mismatch);
  std::filesystem::remove(dir_ + "/golden/s.png");
  ASSERT_EQ(checkGolden(changed, request("s"))->status, GoldenResult::Status::Missing);
  EXPECT_FALSE(exists("out/s.actual.png") || exists("out/s.diff.png") || exists("out/s.expected.png"));
  EXPECT_TRUE(exists("out/s.candidate.png"));
}

TEST_F(GoldenFiles, UpdateAllRewritesTheGoldenOfThisPlatformOnly) {
  // x.png was made elsewhere; x@here.png by this renderer.
  GoldenRequest elsewhere = request("x", UpdateGoldens::Missing);
  elsewhere.sidecar.glRenderer = "another renderer";
  auto first = checkGolden(card(), elsewhere);
  ASSERT_TRUE(commitGolden(*first->write).ok());
  render::Image mine = card();
  for (int y = 0; y < 48; ++y) mine.at(9, y)[1] ^= 0xff;
  GoldenWrite variant{dir_ + "/golden/x@here.png", mine, request("x").sidecar};
  ASSERT_TRUE(commitGolden(variant).ok());
  // An exact match with this platform's variant is never rewritten.
  auto same = checkGolden(mine, request("x", UpdateGoldens::All));
  EXPECT_EQ(same->status, GoldenResult::Status::Exact);
  EXPECT_FALSE(same->write.has_value());
  // A change is written into the variant whose sidecar names this renderer, not into x.png.
  render::Image changed = mine;
  changed.at(0, 0)[0] ^= 0x01;
  auto upd = checkGolden(changed, request("x", UpdateGoldens::All));
  ASSERT_EQ(upd->status, GoldenResult::Status::Accepted);
  EXPECT_EQ(upd->write->path, dir_ + "/golden/x@here.png");
  ASSERT_TRUE(commitGolden(*upd->write).ok());
  EXPECT_EQ(readSidecar(dir_ + "/golden/x@here.json")->glRenderer, "test renderer");
  EXPECT_EQ(readSidecar(dir_ + "/golden/x.json")->glRenderer, "another renderer");
  auto original = render::readPng(dir_ + "/golden/x.png");
  ASSERT_TRUE(original.ok());
  EXPECT_TRUE(render::compareImages(card(), *original, renderTolerance(*tolerancePreset("exact"))).exact);
}

class CompareCli : public GoldenFiles {};

TEST_F(CompareCli, ExitCodesAndDiff) {
  std::filesystem::create_directories(dir_);
  render::Image a = card(), b = card();
  b.at(7, 7)[1] ^= 0x80;
  ASSERT_TRUE(render::writePng(a, dir_ + "/a.png").ok());
  ASSERT_TRUE(render::writePng(b, dir_ + "/b.png").ok());
  auto same = knot::test::runKnotbench("compare '" + dir_ + "/a.png' '" + dir_ + "/a.png'");
  EXPECT_EQ(same.exitCode, 0) << same.err;
  EXPECT_EQ(same.out, "match: identical pixels\n");
  auto dflt = knot::test::runKnotbench("compare '" + dir_ + "/b.png' '" + dir_ + "/a.png'");
  // One pixel of 3072 is 0.033 %: within the default's 400 pixels and 0.1 %.
  EXPECT_EQ(dflt.exitCode, 0) << dflt.out;
  auto strict = knot::test::runKnotbench("compare '" + dir_ + "/b.png' '" + dir_ + "/a.png' --tolerance strict --diff '" +
                                         dir_ + "/d.png'");
  EXPECT_EQ(strict.exitCode, 1);
  EXPECT_EQ(strict.out.rfind("mismatch: 1 pixel differs", 0), 0u) << strict.out;
  EXPECT_TRUE(exists("d.png"));
  auto missing = knot::test::runKnotbench("compare '" + dir_ + "/nope.png' '" + dir_ + "/a.png'");
  EXPECT_EQ(missing.exitCode, 2);
  // The file is named once, with why it cannot be read.
  EXPECT_EQ(missing.err, "knotbench: error: compare: cannot read '" + dir_ + "/nope.png': No such file or directory\n");
  auto bad = knot::test::runKnotbench("compare a.png b.png --tolerance lenient");
  EXPECT_EQ(bad.exitCode, 2);
  auto help = knot::test::runKnotbench("compare --help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_EQ(help.out.rfind("usage: knotbench compare", 0), 0u);
}

}  // namespace
}  // namespace knot::app
