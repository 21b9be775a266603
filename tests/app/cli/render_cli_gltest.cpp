// `knotbench render` and `knotbench export` end to end (ctest label "gl").
#include <gtest/gtest.h>
#include <libxml/parser.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/image.hpp"
#include "support/scoped_env.hpp"
#include "test_support.hpp"

namespace knot::app {
namespace {

// Skips when this build has no layout for catalog knots yet.
#define SKIP_WITHOUT_LAYOUT(r)                                                         \
  if ((r).err.find("not part of this build") != std::string::npos) GTEST_SKIP() << (r).err

// Runs knotbench with one environment variable set (inherited by the child).
test::RunResult runWithEnv(const char* name, const char* value, const std::string& args) {
  const test::ScopedEnv set(name, value);
  return test::runKnotbench(args);
}

TEST(RenderCliGLTest, NoGlContextIsARuntimeErrorWithAReason) {
  // Mesa cannot give a 3.3 core context when the GL version is forced down to 2.1.
  const std::string out = test::tempDir("nogl") + "/x.png";
  const auto r = runWithEnv("MESA_GL_VERSION_OVERRIDE", "2.1", "render overhand -o '" + out + "'");
  EXPECT_EQ(r.exitCode, 3) << r.err;
  EXPECT_NE(r.err.find("knotbench: error: cannot render: GL context: OSMesaCreateContextAttribs"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(RenderCliGLTest, UsageErrorsExitTwo) {
  EXPECT_EQ(test::runKnotbench("render overhand").exitCode, 2);
  const auto size = test::runKnotbench("render overhand -o x.png --size 12");
  EXPECT_EQ(size.exitCode, 2);
  EXPECT_NE(size.err.find("--size: the size must be WIDTHxHEIGHT"), std::string::npos) << size.err;
  const auto view = test::runKnotbench("render overhand -o x.png --view sideways");
  EXPECT_EQ(view.exitCode, 2);
  EXPECT_NE(view.err.find("unknown view 'sideways'"), std::string::npos) << view.err;
  EXPECT_EQ(test::runKnotbench("export overhand -o x.fbx").exitCode, 2);
  EXPECT_EQ(test::runKnotbench("render no-such-knot -o x.png").exitCode, 2);
}

TEST(RenderCliGLTest, RenderWritesAPngOfTheRequestedSize) {
  const std::string dir = test::tempDir("cli-render");
  for (const char* view : {"diagram", "lift", "both", "top"}) {
    const std::string out = dir + "/" + view + ".png";
    const auto r = test::runKnotbench(std::string("render overhand --layout paper --view ") + view + " --size 320x200 -o '" + out + "'");
    SKIP_WITHOUT_LAYOUT(r);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("wrote " + out), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    auto img = render::readPng(out);
    ASSERT_TRUE(img.ok()) << img.error().message;
    EXPECT_EQ(img->width, 320);
    EXPECT_EQ(img->height, 200);
    const std::uint8_t* corner = img->at(0, 0);
    EXPECT_EQ(corner[0] + corner[1] + corner[2], 3 * 255) << view;  // white background
  }
}

TEST(RenderCliGLTest, PngIsIdenticalAcrossRunsAndThreadCounts) {
  const std::string dir = test::tempDir("determinism");
  const std::string args = "render double-coin --layout paper --view both --size 640x360 -o '" + dir;
  const auto a = runWithEnv("LP_NUM_THREADS", "1", args + "/a.png'");
  SKIP_WITHOUT_LAYOUT(a);
  ASSERT_EQ(a.exitCode, 0) << a.err;
  const auto b = runWithEnv("LP_NUM_THREADS", "2", args + "/b.png'");
  ASSERT_EQ(b.exitCode, 0) << b.err;
  const std::string pa = test::readFile(dir + "/a.png"), pb = test::readFile(dir + "/b.png");
  ASSERT_GT(pa.size(), 1000u);
  EXPECT_TRUE(pa == pb) << "PNG bytes differ between LP_NUM_THREADS=1 and 2";
}

TEST(RenderCliGLTest, ExportWritesEveryFormat) {
  const std::string dir = test::tempDir("cli-export");
  for (const char* ext : {"svg", "obj", "glb", "stl", "ply"}) {
    const std::string out = dir + "/k." + ext;
    const auto r = test::runKnotbench("export overhand --layout paper -o '" + out + "'");
    SKIP_WITHOUT_LAYOUT(r);
    ASSERT_EQ(r.exitCode, 0) << ext << ": " << r.err;
    EXPECT_GT(std::filesystem::file_size(out), 500u) << ext;
  }
  const std::string svg = test::readFile(dir + "/k.svg");
  xmlDoc* doc = xmlReadMemory(svg.data(), int(svg.size()), "k.svg", nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR);
  EXPECT_NE(doc, nullptr);
  if (doc) xmlFreeDoc(doc);
}

}  // namespace
}  // namespace knot::app

namespace knot::app {
namespace {

TEST(RenderCliGLTest, DashWritesThePngToStandardOutput) {
  const std::string dir = test::tempDir("cli-render-stdout");
  const auto piped = test::runKnotbench("render overhand --size 64x48 -o -");
  ASSERT_EQ(piped.exitCode, 0) << piped.err;
  EXPECT_EQ(piped.out.rfind("\x89PNG\r\n", 0), 0u);
  EXPECT_NE(piped.err.find("wrote standard output (64x48, view lift"), std::string::npos) << piped.err;
  const auto file = test::runKnotbench("render overhand --size 64x48 -o '" + dir + "/k.png'");
  ASSERT_EQ(file.exitCode, 0) << file.err;
  EXPECT_TRUE(piped.out == test::readFile(dir + "/k.png"));
  EXPECT_FALSE(std::filesystem::exists("-"));
}

// Missing output folders are created, as scripts create them (docs/cli.md).
TEST(RenderCliGLTest, CreatesMissingOutputFolders) {
  const std::string out = test::tempDir("cli-render-folders") + "/new/sub/k.png";
  const auto r = test::runKnotbench("render overhand --size 64x48 -o '" + out + "'");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out));
  const std::string animated = test::tempDir("cli-animate-folders");
  const std::string frames = animated + "/new/frames/%04d.png";
  const auto a = test::runKnotbench("animate overhand --motion orbit --duration 0.1 --size 64x48 --progress=none -o '" +
                                    frames + "'");
  EXPECT_EQ(a.exitCode, 0) << a.err;
  EXPECT_TRUE(std::filesystem::exists(animated + "/new/frames/0000.png"));
}

}  // namespace
}  // namespace knot::app
