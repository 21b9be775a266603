// Rendering through the language: views, determinism, golden frames and their tolerance
// on real renders (needs a GL context: ctest label "gl").

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "app/exec/golden.hpp"
#include "test_support.hpp"

using knot::test::runKnotbench;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string script(const std::string& dir, const std::string& name, const std::string& text) {
  std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

const char* kScene =
    "layout paper\n"
    "knot overhand\n"
    "size 240x180\n"
    "view lift\n"
    "camera orbit=-50 elevation=40\n";

TEST(ScriptRenderGL, ViewsHaveTheRequestedSizeAndContent) {
  std::string dir = knot::test::tempDir("views");
  std::string s = script(dir, "v.kb", std::string(kScene) + "for v in diagram lift both top { view $v; render \"%s.png\" }\n");
  auto r = runKnotbench("run '" + s + "' --out '" + dir + "/out'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* v : {"diagram", "lift", "both", "top"}) {
    auto img = knot::render::readPng(dir + "/out/" + v + ".png");
    ASSERT_TRUE(img.ok()) << v;
    EXPECT_EQ(img->width, 240);
    EXPECT_EQ(img->height, 180);
    // The background at a corner, and something drawn in the middle third.
    const std::uint8_t* corner = img->at(0, 0);
    EXPECT_EQ(corner[0], 255);
    std::size_t ink = 0;
    for (int y = 60; y < 120; ++y)
      for (int x = 0; x < 240; ++x) ink += img->at(x, y)[0] < 200;
    EXPECT_GT(ink, 50u) << v;
  }
}

TEST(ScriptRenderGL, RenderingTheSameScriptTwiceGivesIdenticalBytes) {
  std::string dir = knot::test::tempDir("determinism");
  std::string s = script(dir, "d.kb", std::string(kScene) + "render \"a.png\"\nrender \"b.png\"\n");
  ASSERT_EQ(runKnotbench("run '" + s + "' --out '" + dir + "/1'").exitCode, 0);
  ASSERT_EQ(runKnotbench("run '" + s + "' --out '" + dir + "/2'").exitCode, 0);
  const std::string a = slurp(dir + "/1/a.png");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, slurp(dir + "/1/b.png"));
  EXPECT_EQ(a, slurp(dir + "/2/a.png"));
}

class GoldenFlowGL : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = knot::test::tempDir("goldenflow");
    std::filesystem::create_directories(dir_ + "/golden");
  }
  knot::test::RunResult run(const std::string& expect, const std::string& extra = "") {
    std::string s = script(dir_, "g.kb", std::string(kScene) + extra + expect + "\n");
    return runKnotbench("run '" + s + "' --golden-dir '" + dir_ + "/golden' --out '" + dir_ + "/out'");
  }
  knot::test::RunResult update(const std::string& policy) {
    std::string s = script(dir_, "g.kb", std::string(kScene) + "expect golden \"g.png\"\n");
    return runKnotbench("run '" + s + "' --golden-dir '" + dir_ + "/golden' --out '" + dir_ + "/out' --update-goldens=" + policy);
  }
  bool exists(const std::string& rel) const { return std::filesystem::exists(dir_ + "/" + rel); }
  std::string dir_;
};

TEST_F(GoldenFlowGL, MissingGoldenFailsWritesACandidateThenUpdateAccepts) {
  auto miss = run("expect golden \"g.png\"");
  EXPECT_EQ(miss.exitCode, 1) << miss.err;
  EXPECT_NE(miss.err.find("error: golden '" + dir_ + "/golden/g.png' does not exist; a candidate was written"),
            std::string::npos)
      << miss.err;
  EXPECT_TRUE(exists("out/g.candidate.png"));
  EXPECT_FALSE(exists("golden/g.png"));
  auto upd = update("missing");
  ASSERT_EQ(upd.exitCode, 0) << upd.err;
  ASSERT_TRUE(exists("golden/g.png"));
  ASSERT_TRUE(exists("golden/g.json"));
  auto side = knot::app::readSidecar(dir_ + "/golden/g.json");
  ASSERT_TRUE(side.has_value());
  EXPECT_NE(side->glRenderer, "");
  EXPECT_NE(side->glVersion, "");
  EXPECT_EQ(side->width, 240);
  EXPECT_EQ(side->height, 180);
  EXPECT_EQ(side->msaa, 4);
  auto pass = run("expect golden \"g.png\"");
  EXPECT_EQ(pass.exitCode, 0) << pass.err;
  EXPECT_EQ(pass.out, "golden 'g.png': identical pixels\n");
}

TEST_F(GoldenFlowGL, ToleranceOnARealRender) {
  ASSERT_EQ(update("missing").exitCode, 0);
  auto golden = knot::render::readPng(dir_ + "/golden/g.png");
  ASSERT_TRUE(golden.ok());
  const knot::render::Image original = golden.value();

  // One pixel changed: fails under strict, passes under the default.
  knot::render::Image one = original;
  one.at(120, 90)[0] ^= 0x80;
  ASSERT_TRUE(knot::render::writePng(one, dir_ + "/golden/g.png").ok());
  auto strict = run("expect golden \"g.png\" tolerance=strict");
  EXPECT_EQ(strict.exitCode, 1) << strict.err;
  EXPECT_NE(strict.err.find("1 pixel differs"), std::string::npos) << strict.err;
  EXPECT_NE(strict.err.find("allowed: channel delta > 1 on at most 0 pixels"), std::string::npos) << strict.err;
  EXPECT_TRUE(exists("out/g.actual.png"));
  EXPECT_TRUE(exists("out/g.expected.png"));
  EXPECT_TRUE(exists("out/g.diff.png"));
  EXPECT_EQ(run("expect golden \"g.png\"").exitCode, 0);

  // Every pixel moved by 2 levels: passes under the default tolerance.
  knot::render::Image two = original;
  for (std::size_t i = 0; i < two.rgba.size(); i += 4)
    for (int k = 0; k < 3; ++k) two.rgba[i + k] = static_cast<std::uint8_t>(two.rgba[i + k] >= 128 ? two.rgba[i + k] - 2 : two.rgba[i + k] + 2);
  ASSERT_TRUE(knot::render::writePng(two, dir_ + "/golden/g.png").ok());
  auto dflt = run("expect golden \"g.png\"");
  EXPECT_EQ(dflt.exitCode, 0) << dflt.err;
  EXPECT_NE(dflt.out.find("within tolerance, 0 pixels differ"), std::string::npos) << dflt.out;
  EXPECT_EQ(run("expect golden \"g.png\" tolerance=strict").exitCode, 1);

  // The same scene without anti-aliasing fails under the default tolerance.
  ASSERT_TRUE(knot::render::writePng(original, dir_ + "/golden/g.png").ok());
  auto noaa = run("expect golden \"g.png\"", "msaa off\n");
  EXPECT_EQ(noaa.exitCode, 1) << noaa.err;
  EXPECT_NE(noaa.err.find("does not match"), std::string::npos) << noaa.err;
  EXPECT_NE(noaa.err.find("note: the golden was made with msaa 4, this run uses msaa 1"), std::string::npos) << noaa.err;
}

TEST_F(GoldenFlowGL, AMismatchDoesNotStopTheScript) {
  ASSERT_EQ(update("missing").exitCode, 0);
  auto r = run("expect golden \"g.png\"\nprint \"after\"", "camera orbit=40\n");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.out.find("after"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("knotbench: 1 expectation failed"), std::string::npos) << r.err;
  // --update-goldens=all rewrites it; then it passes.
  std::string s = script(dir_, "h.kb", std::string(kScene) + "camera orbit=40\nexpect golden \"g.png\"\n");
  EXPECT_EQ(runKnotbench("run '" + s + "' --golden-dir '" + dir_ + "/golden' --out '" + dir_ +
                         "/out' --update-goldens=all").exitCode,
            0);
  EXPECT_EQ(runKnotbench("run '" + s + "' --golden-dir '" + dir_ + "/golden' --out '" + dir_ + "/out'").exitCode, 0);
}

TEST(ScriptRenderGL, AScriptFailingHalfwayLeavesOnlyWholeFiles) {
  std::string dir = knot::test::tempDir("halfway");
  std::string s = script(dir, "h.kb", std::string(kScene) + "render \"a.png\"\nexport \"a.glb\"\nstyle radius=-1\nrender \"b.png\"\n");
  auto r = runKnotbench("run '" + s + "' --out '" + dir + "/out'");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("h.kb:8:14: error: option 'radius' of 'style' must be positive"), std::string::npos) << r.err;
  auto a = knot::render::readPng(dir + "/out/a.png");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->width, 240);
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/a.glb"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/b.png"));
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/out")) {
    ++files;
    EXPECT_EQ(e.path().filename().string().find("tmp"), std::string::npos) << e.path();
  }
  EXPECT_EQ(files, 2u);
}

TEST(ScriptRenderGL, ReplRerendersThePreviewAfterSceneChanges) {
  std::string dir = knot::test::tempDir("replpreview");
  auto r = runKnotbench("repl --out '" + dir + "' --preview p.png",
                        "layout paper\nprint \"no knot yet\"\nknot overhand\nsize 64x48\n");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto img = knot::render::readPng(dir + "/p.png");
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img->width, 64);
}

// Pixels of `a` and `b` (same size) whose colours differ.
std::size_t differingPixels(const knot::render::Image& a, const knot::render::Image& b) {
  std::size_t n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      n += std::memcmp(a.at(x, y), b.at(x, y), 3) != 0;
  return n;
}

// Pixels that are not the white background.
std::size_t inkPixels(const knot::render::Image& a) {
  std::size_t n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) n += a.at(x, y)[0] < 250 || a.at(x, y)[1] < 250 || a.at(x, y)[2] < 250;
  return n;
}

// Runs script `text` in `dir` and reads the PNGs it renders as out/NAME.png.
std::map<std::string, knot::render::Image> renderScript(const std::string& dir, const std::string& text,
                                                        const std::vector<std::string>& names) {
  const std::string s = script(dir, "s.kb", text);
  auto r = runKnotbench("run '" + s + "' --out '" + dir + "/out'");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  std::map<std::string, knot::render::Image> img;
  for (const std::string& n : names) {
    auto i = knot::render::readPng(dir + "/out/" + n + ".png");
    EXPECT_TRUE(i.ok()) << n;
    if (i.ok()) img[n] = std::move(i).value();
  }
  return img;
}

TEST(ScriptRenderGL, ShowAndHideChangeWhatIsDrawn) {
  auto img = renderScript(knot::test::tempDir("showhide"),
                          "layout paper\nknot overhand\nsize 240x180\nstyle background=white\n"
                          "view diagram\nrender \"d.png\"\nhide labels\nrender \"d-nolabels.png\"\n"
                          "show labels cells\nrender \"d-cells.png\"\nhide diagram\nrender \"d-none.png\"\n"
                          "view lift\nrender \"l.png\"\nhide grid\nrender \"l-nogrid.png\"\n"
                          "show axes\nrender \"l-axes.png\"\nhide axes rope fingers\nrender \"l-none.png\"\n"
                          "show rope fingers diagram\nview top\nrender \"t.png\"\nhide diagram\nrender \"t-nodiagram.png\"\n",
                          {"d", "d-nolabels", "d-cells", "d-none", "l", "l-nogrid", "l-axes", "l-none", "t", "t-nodiagram"});
  ASSERT_EQ(img.size(), 10u);
  // Crossing numbers and cell letters are drawn or not; the strokes stay.
  EXPECT_GT(differingPixels(img["d"], img["d-nolabels"]), 50u);
  EXPECT_GT(differingPixels(img["d"], img["d-cells"]), 50u);
  EXPECT_GT(inkPixels(img["d-nolabels"]), 1000u);
  // Hiding the diagram leaves the background only.
  EXPECT_EQ(inkPixels(img["d-none"]), 0u);
  // The ground grid and the axes.
  EXPECT_GT(differingPixels(img["l"], img["l-nogrid"]), 100u);
  EXPECT_GT(differingPixels(img["l-nogrid"], img["l-axes"]), 50u);
  // Without rope, fingers, grid, axes (and the diagram, hidden above) there is nothing to see.
  EXPECT_EQ(inkPixels(img["l-none"]), 0u);
  // The top view draws the diagram beneath the lift.
  EXPECT_GT(differingPixels(img["t"], img["t-nodiagram"]), 100u);
}

// Pixels near the drag line's teal (0x0f8b8d).
std::size_t tealPixels(const knot::render::Image& im) {
  std::size_t n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const std::uint8_t* p = im.at(x, y);
      if (std::abs(p[0] - 0x0f) < 40 && std::abs(p[1] - 0x8b) < 40 && std::abs(p[2] - 0x8d) < 40) ++n;
    }
  return n;
}

TEST(ScriptRenderGL, DragLineAndItsRingsAreDrawnInTheDiagramAndTheLift) {
  // layout aligned: the teal line of the tip drag and a ring round each of the double
  // coin's five aligned crossings, only with 'show dragline'; in the lift, collars.
  auto img = renderScript(knot::test::tempDir("dragline"),
                          "knot double-coin-paper\nlayout aligned\nsize 240x160\nstyle background=white\n"
                          "view diagram\nrender \"d.png\"\nshow dragline\nrender \"d-line.png\"\n"
                          "view lift\nrender \"l-line.png\"\nhide dragline\nrender \"l.png\"\n",
                          {"d", "d-line", "l", "l-line"});
  ASSERT_EQ(img.size(), 4u);
  EXPECT_EQ(tealPixels(img["d"]), 0u);
  // The line spans most of the width; five rings add their outlines (flat colour).
  EXPECT_GT(tealPixels(img["d-line"]), 150u);
  // Shaded in the lift: what it changes.
  EXPECT_GT(differingPixels(img["l"], img["l-line"]), 100u);
}

}  // namespace
