// The executing target without rendering: knot state, print, exports that need no GL.

#include "app/lang/interpreter.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/lang/evaluator.hpp"
#include "recording_target.hpp"
#include "test_support.hpp"

namespace knot::app {
namespace {

struct ScriptRun {
  std::ostringstream out;
  std::string dir = knot::test::tempDir("interp");
  Interpreter target;
  Evaluator ev;
  ScriptRun() : target(options()), ev(target) {}
  InterpreterOptions options() {
    InterpreterOptions o;
    o.outDir = dir;
    o.out = &out;
    return o;
  }
  std::vector<std::string> operator()(const std::string& text) { return knot::test::runText(ev, text); }
  // What the script printed, line by line.
  std::vector<std::string> lines() const {
    std::istringstream in(out.str());
    std::vector<std::string> l;
    for (std::string line; std::getline(in, line);) l.push_back(line);
    return l;
  }
};

TEST(Interpreter, PrintsTheAnalysisOfThePapersDoubleCoin) {
  ScriptRun run;
  auto errs = run("layout paper\nknot double-coin-paper\nprint name code crossings units\nprint layout segments "
                  "exterior\nprint bounds\nprint certified\n");
  ASSERT_TRUE(errs.empty()) << errs[0];
  const std::vector<std::string> l = run.lines();
  ASSERT_EQ(l.size(), 4u);
  const std::string &l1 = l[0], &l2 = l[1], &l3 = l[2], &l4 = l[3];
  EXPECT_EQ(l1, "double-coin-paper 1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5- 8 1");
  // Algorithm 1 finds the exterior crossings {1, 4, 5, 6, 7} (paper §3.2).
  EXPECT_EQ(l2.substr(0, 6), "paper ");
  EXPECT_NE(l2.find(" 1 4 5 6 7"), std::string::npos) << l2;
  // Theorem 10 and Corollary 1 for k = 8: 6..15 segments, 7..16 fingers; Theorem 12: 45
  // links and 46 fingers; Theorem 15: 16 sliding fingers.
  EXPECT_EQ(l3, "segments=6..15 fingers=7..16 fold_links=45 fold_fingers=46 sliding_fingers=16");
  EXPECT_EQ(l4, "diagram=yes lift=yes");
}

TEST(Interpreter, AlignedLayoutPutsThePapersWeavingSequenceOnTheDragLine) {
  // The double coin from the right end: one weaving sequence 5, 8, 3, 7, 1 (paper §5.3),
  // aligned by Algorithm 5 (§5.4) with its lift.
  ScriptRun run;
  auto errs = run("knot double-coin-paper\nlayout aligned\nshow dragline\nprint layout aligned\nprint certified\n");
  ASSERT_TRUE(errs.empty()) << errs[0];
  std::istringstream lines(run.out.str());
  std::string l1, l2;
  std::getline(lines, l1);
  std::getline(lines, l2);
  EXPECT_EQ(l1.rfind("aligned 5 8 3 7 1 (", 0), 0u) << l1;
  EXPECT_NE(l1.find("Lemma 18: 15)"), std::string::npos) << l1;
  EXPECT_EQ(l2, "diagram=yes lift=yes");
}

TEST(Interpreter, AlignedLayoutErrors) {
  auto errorOf = [](const std::string& script) {
    ScriptRun run;
    auto errs = run(script);
    return errs.empty() ? std::string("(no error)") : errs[0];
  };
  // A monotone code has no weaving sequence (m = 0).
  EXPECT_NE(errorOf("knot gauss \"1+ 2+ 2- 1-\"\nlayout aligned\nprint segments\n").find("no weaving sequence to align (m = 0)"),
            std::string::npos);
  EXPECT_NE(errorOf("knot overhand\nlayout aligned sequence=2\nprint segments\n")
                .find("sequence=2 but the better end has 1 weaving sequence(s)"),
            std::string::npos);
  EXPECT_NE(errorOf("knot overhand\nlayout aligned\nlift smooth\nprint segments\n").find("has its own lift"),
            std::string::npos);
  EXPECT_NE(errorOf("knot overhand\nprint aligned\n").find("needs 'layout aligned'"), std::string::npos);
}

TEST(Interpreter, SettingsQueriesNeedNoKnot) {
  ScriptRun run;
  auto errs = run("size 320x200\nview both\ncamera orbit=10 elevation=20 distance=5 ortho\nprint size view camera\n");
  ASSERT_TRUE(errs.empty()) << errs[0];
  EXPECT_EQ(run.out.str(), "320x200 both orbit=10 elevation=20 distance=5 ortho\n");
}

TEST(Interpreter, OnlyWordsWrittenInTheScriptAreQueries) {
  ScriptRun run;
  auto errs = run("size 10x10\nset w = size\nfor k in view { print $w $k size }\n");
  ASSERT_TRUE(errs.empty()) << errs[0];
  EXPECT_EQ(run.out.str(), "size view 10x10\n");
}

TEST(Interpreter, AnalysisQueriesNeedAKnot) {
  ScriptRun run;
  EXPECT_EQ(run("print segments\n"),
            (std::vector<std::string>{"t.kb:1:7: error: 'print segments' needs a knot first (e.g. knot overhand)"}));
  ScriptRun r2;
  EXPECT_EQ(r2("render \"x.png\"\n"),
            (std::vector<std::string>{"t.kb:1:1: error: 'render' needs a knot first (e.g. knot overhand)"}));
}

TEST(Interpreter, AnUnrealizableCodeIsAScriptErrorAndKeepsThePreviousKnot) {
  ScriptRun run;
  auto errs = run("layout paper\nknot overhand\n");
  ASSERT_TRUE(errs.empty()) << errs[0];
  // 1+ 2- 1- 2+ can only be drawn with an end trapped inside a loop.
  run.ev.clearDiagnostics();
  errs = run("knot gauss \"1+ 2- 1- 2+\"\n");
  ASSERT_EQ(errs.size(), 1u);
  EXPECT_EQ(errs[0].rfind("t.kb:1:12: error: no planar diagram", 0), 0u) << errs[0];
  EXPECT_EQ(run.ev.exitCode(), 2);
  run.ev.clearDiagnostics();
  errs = run("print code\n");
  ASSERT_TRUE(errs.empty());
  EXPECT_NE(run.out.str().find("1+ 2- 3+ 1- 2+ 3-"), std::string::npos);
}

TEST(Interpreter, ExportsSvgJsonAndMeshesAtomically) {
  ScriptRun run;
  auto errs = run("layout paper\nknot overhand\nexport svg \"d/o.svg\"\nexport \"o.json\"\nexport glb \"m/o.glb\"\n"
                  "export \"o.stl\"\n");
  ASSERT_TRUE(errs.empty()) << errs[0];
  for (const char* f : {"d/o.svg", "o.json", "m/o.glb", "o.stl"})
    EXPECT_TRUE(std::filesystem::exists(run.dir + "/" + f)) << f;
  std::ifstream json(run.dir + "/o.json");
  std::stringstream ss;
  ss << json.rdbuf();
  EXPECT_NE(ss.str().find("\"code\": \"1+ 2- 3+ 1- 2+ 3-\""), std::string::npos);
  EXPECT_NE(ss.str().find("\"certified\": true"), std::string::npos);
  // No temporary file is left behind.
  for (const auto& e : std::filesystem::recursive_directory_iterator(run.dir))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  EXPECT_EQ(run.target.written().size(), 4u);
}

TEST(Interpreter, ExportFormatErrors) {
  ScriptRun run;
  EXPECT_EQ(run("export \"x.pdf\"\n").at(0).substr(0, 51), "t.kb:1:8: error: cannot tell the export format from");
  ScriptRun r2;
  EXPECT_EQ(r2("export svg \"x.glb\"\n"),
            (std::vector<std::string>{"t.kb:1:12: error: the file name 'x.glb' does not end in .svg"}));
}

TEST(Interpreter, KnotsFromDtCodesAndCutPoints) {
  ScriptRun run;
  // The trefoil's DT code, with and without brackets; the closure is the signed code.
  auto errs = run("knot dt \"4 6 2\"\nprint name code closed crossings\nknot dt \"[4, 6, 2]\" cut=1\nprint code\n"
                  "knot 4_1\nprint code\nknot 4_1 cut=3\nprint code closed\n");
  ASSERT_TRUE(errs.empty()) << errs[0];
  const std::vector<std::string> l = run.lines();
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0], "(code) 1+ 2- 3+ 1- 2+ 3- 1 -2 3 -1 2 -3 3");
  // Cut after the first pass: the string starts at the closed code's second pass, an under.
  EXPECT_EQ(l[1], "1- 2+ 3- 1+ 2- 3+");
  // 4_1 is 1+ 2- 3+ 1- 4+ 3- 2+ 4- closed; cut 3 starts at its fourth pass (1-), relabelled
  // in order of first appearance.
  EXPECT_EQ(l[2], "1+ 2- 3+ 1- 4+ 3- 2+ 4-");
  EXPECT_EQ(l[3], "1- 2+ 3- 4+ 2- 1+ 4- 3+ -1 2 -3 4 -2 1 -4 3");
}

TEST(Interpreter, BadDtCodesAndCutPointsArePlacedErrors) {
  ScriptRun a;
  EXPECT_EQ(a("knot 4_1 cut=99\n"), (std::vector<std::string>{"t.kb:1:14: error: cut point 99 is out of range 0..7"}));
  EXPECT_EQ(a.ev.exitCode(), 2);
  ScriptRun b;
  // The column is that of the bad entry inside the quoted code.
  EXPECT_EQ(b("knot dt \"4 6 3\"\n"),
            (std::vector<std::string>{"t.kb:1:14: error: DT entry 3 is odd: DT codes list even numbers"}));
  ScriptRun c;
  EXPECT_EQ(c("knot dt \"4 6\"\n"),
            (std::vector<std::string>{
                "t.kb:1:12: error: DT entry 6 exceeds 2n = 4: not a permutation of the even numbers 2..4"}));
}

// Counts of an OBJ file's "v " and "f " lines.
std::pair<int, int> objCounts(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  int v = 0, f = 0;
  while (std::getline(in, line)) {
    v += line.rfind("v ", 0) == 0;
    f += line.rfind("f ", 0) == 0;
  }
  return {v, f};
}

// The "element vertex N" and "element face N" counts of a PLY header.
std::pair<long, long> plyCounts(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  long v = -1, f = -1;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream w(line);
    std::string element, kind;
    long n = 0;
    if (w >> element >> kind >> n && element == "element") (kind == "vertex" ? v : f) = n;
  }
  return {v, f};
}

TEST(Interpreter, ShowAndHideChooseWhatMeshExportsHold) {
  ScriptRun run;
  auto errs = run("layout paper\nknot overhand\nexport obj \"all.obj\"\nexport ply \"all.ply\"\nhide fingers\n"
                  "export obj \"rope.obj\"\nexport ply \"rope.ply\"\nshow fingers\nhide rope\nexport obj \"fingers.obj\"\n");
  ASSERT_TRUE(errs.empty()) << errs[0];
  const auto all = objCounts(run.dir + "/all.obj"), rope = objCounts(run.dir + "/rope.obj"),
             fingers = objCounts(run.dir + "/fingers.obj");
  EXPECT_GT(rope.first, 100);
  EXPECT_GT(fingers.first, 100);
  // The rope and the six finger markers (Corollary 1: 2k = 6 grasp points), nothing else.
  EXPECT_EQ(all.first, rope.first + fingers.first);
  EXPECT_EQ(all.second, rope.second + fingers.second);
  // PLY holds the same triangles as OBJ (its vertices are not shared across seams).
  EXPECT_EQ(plyCounts(run.dir + "/all.ply").second, all.second);
  EXPECT_EQ(plyCounts(run.dir + "/rope.ply").second, rope.second);
  EXPECT_GE(plyCounts(run.dir + "/rope.ply").first, rope.first);
  // A scene with nothing to export is an error, not an empty file.
  errs = run("hide fingers\nexport obj \"none.obj\"\n");
  ASSERT_EQ(errs.size(), 1u);
  EXPECT_FALSE(std::filesystem::exists(run.dir + "/none.obj"));
}

}  // namespace
}  // namespace knot::app
