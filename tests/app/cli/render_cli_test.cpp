// `knotbench export` without GL: standard output, --format, --quiet/--verbose and output
// folders (the PNG side is in render_cli_gltest.cpp).
#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.hpp"

namespace {

using knot::test::quoted;
using knot::test::runKnotbench;

bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

TEST(ExportCli, DashWritesEveryFormatToStandardOutput) {
  const std::string dir = knot::test::tempDir("export-stdout");
  for (const char* format : {"svg", "obj", "glb", "stl", "ply", "json"}) {
    const auto piped = runKnotbench(std::string("export overhand -o - --format ") + format);
    ASSERT_EQ(piped.exitCode, 0) << format << ": " << piped.err;
    EXPECT_TRUE(has(piped.err, "wrote standard output (")) << piped.err;
    // The bytes are the file's.
    const std::string file = dir + "/k." + format;
    const auto written = runKnotbench("export overhand -o " + quoted(file));
    ASSERT_EQ(written.exitCode, 0) << written.err;
    EXPECT_EQ(written.out, "");  // the note goes to standard error
    EXPECT_TRUE(has(written.err, "wrote " + file + " (")) << written.err;
    EXPECT_FALSE(piped.out.empty()) << format;
    EXPECT_TRUE(piped.out == knot::test::readFile(file)) << format << ": standard output differs from the file";
  }
  EXPECT_TRUE(has(runKnotbench("export overhand -o - --format svg").out, "<svg"));
}

TEST(ExportCli, FormatIsForStandardOutputOnly) {
  auto r = runKnotbench("export overhand -o -");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err, "knotbench: error: export: -o - needs --format svg|obj|glb|stl|ply|json\n");
  r = runKnotbench("export overhand -o x.svg --format svg");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "--format applies to -o - only")) << r.err;
  r = runKnotbench("export overhand -o - --format fbx");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "--format takes svg, obj, glb, stl, ply or json, not 'fbx'")) << r.err;
  EXPECT_FALSE(std::filesystem::exists("-"));
}

// An option the chosen format does not use is an error, not ignored, and nothing is
// written.
TEST(ExportCli, AnOptionTheFormatDoesNotUseIsAnError) {
  const std::string dir = knot::test::tempDir("export-unused");
  struct Case {
    std::string file, option, message;
  };
  const std::vector<Case> cases = {
      {"a.svg", "--samples 8", "export: --samples does not apply to an SVG (the diagram)"},
      {"a.svg", "--spheres", "export: --spheres does not apply to an SVG (the diagram)"},
      {"a.svg", "--smooth", "export: --smooth does not apply to an SVG (the diagram)"},
      {"a.obj", "--size 64x48", "export: --size does not apply to a mesh"},
      {"a.stl", "--cells", "export: --cells does not apply to a mesh"},
      {"a.ply", "--azimuth 10", "export: --azimuth does not apply to a mesh"},
      {"a.json", "--height-scale 2", "export: --height-scale does not apply to the JSON analysis"},
      {"a.json", "--title=T", "export: --title does not apply to the JSON analysis"},
  };
  for (const Case& c : cases) {
    auto r = runKnotbench("export overhand " + c.option + " -o " + quoted(dir + "/" + c.file));
    EXPECT_EQ(r.exitCode, 2) << c.option << " " << c.file;
    EXPECT_EQ(r.err, "knotbench: error: " + c.message + "\n") << c.option << " " << c.file;
    EXPECT_FALSE(std::filesystem::exists(dir + "/" + c.file)) << c.file;
  }
  // What each format does use is still accepted.
  for (const std::string& ok : {std::string("--size 64x48 --cells -o ") + quoted(dir + "/b.svg"),
                                std::string("--spheres --height-scale 2 -o ") + quoted(dir + "/b.obj")}) {
    auto r = runKnotbench("export overhand " + ok);
    EXPECT_EQ(r.exitCode, 0) << ok << ": " << r.err;
  }
}

TEST(ExportCli, QuietAndVerbose) {
  const std::string dir = knot::test::tempDir("export-quiet");
  auto r = runKnotbench("export overhand --quiet -o " + quoted(dir + "/q.svg"));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(std::filesystem::exists(dir + "/q.svg"));
  r = runKnotbench("export overhand -v -o " + quoted(dir + "/v.svg"));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.err, "wrote " + dir + "/v.svg (")) << r.err;
  EXPECT_TRUE(has(r.err, "knotbench: export took ")) << r.err;
  EXPECT_TRUE(has(r.err, " s, exit 0\n")) << r.err;
  // Errors stay under --quiet.
  r = runKnotbench("export nosuch --quiet -o " + quoted(dir + "/e.svg"));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "knotbench: error: unknown knot 'nosuch'")) << r.err;
}

// The one rule for output folders, as scripts have it: missing parents are created.
TEST(ExportCli, CreatesMissingOutputFolders) {
  const std::string dir = knot::test::tempDir("export-folders");
  const std::string out = dir + "/a/b/c/k.svg";
  auto r = runKnotbench("export overhand -o " + quoted(out));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out));
  // A script writes the same way.
  r = runKnotbench("run - --out " + quoted(dir + "/script"), "knot overhand\nexport \"x/y/k.svg\"\n");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/script/x/y/k.svg"));
  // And says what it wrote (on standard error).
  EXPECT_TRUE(has(r.err, "wrote " + dir + "/script/x/y/k.svg (SVG diagram, 3 crossings)")) << r.err;
  // A parent that is a file cannot become a folder: a runtime error.
  r = runKnotbench("export overhand -o " + quoted(out + "/inside.svg"));
  EXPECT_EQ(r.exitCode, 3) << r.err;
  EXPECT_TRUE(has(r.err, "cannot create folder")) << r.err;
}

}  // namespace
