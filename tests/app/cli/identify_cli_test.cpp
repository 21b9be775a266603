// knotbench identify, the names of the built-in table, knots read from files and standard
// input, and the budgets of the invariants, run as a user would.

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include "support/random_knots.hpp"
#include "test_support.hpp"

using knot::test::runKnotbench;

namespace {

bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

// Runs knotbench and returns the seconds it took.
double timed(const std::string& args, knot::test::RunResult& r) {
  const auto start = std::chrono::steady_clock::now();
  r = runKnotbench(args);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TEST(IdentifyCli, NamesCodesNamesAndTheirMirrors) {
  auto r = runKnotbench("identify '1+ 2- 3+ 1- 2+ 3-'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* line :
       {"knot:         3_1\n", "chirality:    undetermined: the code carries no crossing signs",
        "match:        its diagram is 3_1's in the built-in table (a proof, up to mirror image)\n",
        "simplified:   1 -2 3 -1 2 -3, 3 crossings after 0 Reidemeister moves (I 0, II 0, III 0)\n",
        "alexander:    t^(-1)-1+ t\n", "determinant:  3\n"})
    EXPECT_TRUE(has(r.out, line)) << line << r.out;
  // A PD code fixes the chirality: KnotInfo's 3_1 is the right-handed trefoil.
  r = runKnotbench("identify '[[1,5,2,4],[3,1,4,6],[5,3,6,2]]'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "knot:         3_1\nchirality:    table:")) << r.out;
  r = runKnotbench("identify m8_19");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "knot:         m8_19\nchirality:    mirror:")) << r.out;
  r = runKnotbench("identify 8_19 --cut 5");
  EXPECT_TRUE(has(r.out, "knot:         8_19\n")) << r.out;
  // A kinked code is the unknot; the paper's shoelace too.
  r = runKnotbench("identify '1+ 2- 3+ 3- 2+ 1-'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "knot:         unknot (the code simplifies to no crossings)\n")) << r.out;
  r = runKnotbench("identify shoelace");
  EXPECT_TRUE(has(r.out, "knot:         unknot")) << r.out;
}

TEST(IdentifyCli, CompositesNameTheirUnits) {
  auto r = runKnotbench("identify '1+ 2- 3+ 1- 2+ 3- 4+ 5- 6+ 4- 7+ 6- 5+ 7-'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* line :
       {"knot:         3_1#4_1 (composite: 2 factors)\n", "factor 1:     3_1 (diagram; chirality",
        "factor 2:     4_1 (diagram; chirality", "units:        passes 1..6: 3_1; passes 7..14: 4_1\n"})
    EXPECT_TRUE(has(r.out, line)) << line << r.out;
  r = runKnotbench("identify square --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* key : {"\"name\": \"3_1#m3_1\"", "\"signs_known\": true", "\"units\": [", "\"factors\": [",
                          "\"chirality\": \"mirror\"", "\"match\": \"diagram\"", "\"reidemeister_3\": 0",
                          "\"signature\": 0", "\"determinant\": 9"})
    EXPECT_TRUE(has(r.out, key)) << key << "\n" << r.out;
}

TEST(IdentifyCli, EveryTableKnotByNameWithoutATable) {
  auto r = runKnotbench("info 8_19");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "name:         8_19\n")) << r.out;
  EXPECT_TRUE(has(r.out, "jones:        t^3+ t^5-t^8\n")) << r.out;
  EXPECT_TRUE(has(r.out, "identified:   8_19\n")) << r.out;
  r = runKnotbench("info 3_1#3_1 --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "\"name\": \"3_1#3_1\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"jones\": \"t^2+ 2*t^4-2*t^5+ t^6-2*t^7+ t^8\"")) << r.out;
  const std::string dir = knot::test::tempDir("identify-export");
  r = runKnotbench("export 10_165 -o " + dir + "/k.svg");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_FALSE(knot::test::readFile(dir + "/k.svg").empty());
  r = runKnotbench("list --crossings 8");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  int lines = 0;
  for (char c : r.out) lines += c == '\n';
  EXPECT_EQ(lines, 21) << r.out;
  EXPECT_TRUE(has(r.out, "8_19                knot 8_19\n")) << r.out;
  EXPECT_TRUE(
      has(r.out, "8_18                the double-coin (Carrick mat) knot (double-coin, carrick-mat)\n"));
  r = runKnotbench("list --crossings 8 --json");
  EXPECT_TRUE(has(r.out, "\"name\": \"8_21\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"alternating\": false")) << r.out;
  EXPECT_EQ(runKnotbench("list --crossings eight").exitCode, 2);
  // Every knot of the table is listed, and the catalog's other entries after them.
  r = runKnotbench("list");
  lines = 0;
  for (char c : r.out) lines += c == '\n';
  EXPECT_EQ(lines, 249 + 4);
}

TEST(IdentifyCli, KnotsFromFilesAndStandardInput) {
  const std::string dir = knot::test::tempDir("identify-files");
  // A PD code over several lines.
  std::ofstream(dir + "/granny.txt")
      << "[[4,2,5,1],[2,6,3,5],[6,4,7,3],\n [10,8,11,7],[8,12,9,11],[12,10,1,9]]\n\n";
  auto r = runKnotbench("identify @" + dir + "/granny.txt");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "knot:         3_1#3_1")) << r.out;
  r = runKnotbench("info -", "1+ 2- 3+ 1- 4+ 3- 2+ 4-\n");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "identified:   4_1\n")) << r.out;
  // Every command that takes a knot reads them.
  std::ofstream(dir + "/trefoil.txt") << "1+ 2- 3+ 1- 2+ 3-\n";
  for (const char* cmd : {"weave", "analyze", "motion"}) {
    r = runKnotbench(std::string(cmd) + " @" + dir + "/trefoil.txt");
    EXPECT_EQ(r.exitCode, 0) << cmd << ": " << r.err;
  }
  r = runKnotbench("export - -o " + dir + "/t.svg", "8_19");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  // Errors point into the file: its name, line and column, and the line itself.
  std::ofstream(dir + "/bad.txt") << "1+ 2- 3+\n1- 2x 3-\n";
  r = runKnotbench("identify @" + dir + "/bad.txt");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "knotbench: error: " + dir + "/bad.txt:2:4: unknown token '2x'")) << r.err;
  EXPECT_TRUE(has(r.err, "\n  1- 2x 3-\n     ^~\n")) << r.err;
  r = runKnotbench("info @" + dir + "/absent.txt");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "knotbench: error: info: the knot file: cannot read '" + dir + "/absent.txt'"))
      << r.err;
  // The files are read with the scripts' bound (docs/reliability.md): not a folder, not
  // past 16 MiB, whatever the file.
  r = runKnotbench("identify @" + dir);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "the knot file: '" + dir + "' is a folder, not a file")) << r.err;
  r = runKnotbench("info @/dev/zero");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "the knot file: '/dev/zero' is larger than the limit of 16 MiB")) << r.err;
  std::ofstream(dir + "/empty.txt") << "\n \n";
  r = runKnotbench("info @" + dir + "/empty.txt");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "is empty")) << r.err;
}

// A code of 1 000 crossings, far past a command line's limit, from a file: info answers in
// under 5 s, saying which invariants it skipped and why; an error in it is shown as an
// excerpt of its line.
TEST(IdentifyCli, LargeCodesAnswerQuickly) {
  const knot::test::RandomKnot k =
      knot::test::randomKnot(1000, 2024, {knot::test::RandomFamily::LongSegments});
  const std::string code = k.code.toString();
  ASSERT_GT(code.size(), 8000u);
  const std::string dir = knot::test::tempDir("identify-large");
  std::ofstream(dir + "/big.txt") << code << "\n";
  knot::test::RunResult r;
  const double seconds = timed("info @" + dir + "/big.txt", r);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_LT(seconds, 5.0);
  EXPECT_TRUE(has(r.out, "crossings:    1000\n")) << r.out.substr(0, 400);
  EXPECT_TRUE(has(r.out, "jones:        skipped: its estimated work"))
      << r.out.substr(r.out.find("jones:"), 300);
  EXPECT_TRUE(has(r.out, "--jones=force computes it")) << r.out;
  r = runKnotbench("info @" + dir + "/big.txt --jones=skip --invariants=skip --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "\"jones_error\": \"skipped (--jones=skip)\"")) << r.out.substr(0, 300);
  EXPECT_TRUE(has(r.out, "\"alexander_error\": \"skipped (--invariants=skip)\""));
  const std::size_t at = code.find(' ', 5000) + 1;  // a token starts here
  std::ofstream(dir + "/bad.txt") << code.substr(0, at) << "17x " << code.substr(at) << "\n";
  r = runKnotbench("info @" + dir + "/bad.txt");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "bad.txt:1:" + std::to_string(at + 1) + ": unknown token '17x'"))
      << r.err.substr(0, 300);
  EXPECT_LT(r.err.size(), 400u);  // an excerpt, not the whole line
  EXPECT_EQ(runKnotbench("info overhand --jones=sometimes").exitCode, 2);
}

// Up to the readers' limit of crossings, naming stays polite: T(2, 20001) and a sum of
// 2 000 table knots (20 000 crossings) are answered in seconds, with what is past a
// budget skipped and said so; a sum of names past the limit is refused before it is built.
TEST(IdentifyCli, CodesNearTheCrossingLimitAnswerInSeconds) {
  const std::string dir = knot::test::tempDir("identify-limit");
  {
    std::ofstream torus(dir + "/torus.txt");
    const int n = 20001;
    for (int i = 0; i < 2 * n; ++i) torus << (i % n + 1) << (i % 2 == 0 ? "+ " : "- ");
    std::ofstream sum(dir + "/sum.txt"), over(dir + "/over.txt");
    for (int i = 0; i < 2000; ++i) sum << (i ? "#" : "") << "10_165";
    for (int i = 0; i < 5001; ++i) over << (i ? "#" : "") << "10_165";
  }
  knot::test::RunResult r;
  EXPECT_LT(timed("info @" + dir + "/torus.txt", r), 20.0);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "crossings:    20001\n")) << r.out.substr(0, 300);
  EXPECT_TRUE(has(r.out, "alexander:    skipped: its estimated work")) << r.out.substr(0, 300);
  EXPECT_LT(timed("identify @" + dir + "/sum.txt", r), 20.0);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "knot:         10_165#10_165#")) << r.out.substr(0, 300);
  EXPECT_TRUE(has(r.out, "(the product of the factors' polynomials)")) << r.out.substr(0, 300);
  EXPECT_TRUE(has(r.out, "signature:    4000")) << r.out.substr(0, 300);
  r = runKnotbench("info @" + dir + "/over.txt");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "has more than the limit of 50000 crossings")) << r.err.substr(0, 300);
}

TEST(IdentifyCli, MotionsNameTheKnotTheirFinalFrameTies) {
  auto r = runKnotbench("motion overhand --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "\"final_knot\": {")) << r.out;
  EXPECT_TRUE(has(r.out, "\"signs_known\": true")) << r.out;
  EXPECT_TRUE(has(r.out, "\"name\": \"3_1\"") || has(r.out, "\"name\": \"m3_1\"")) << r.out;
  r = runKnotbench("motion figure-eight");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "ties:            4_1 (chirality amphichiral)\n")) << r.out;
  r = runKnotbench("motion overhand --motion untangle --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "\"name\": \"unknot\"")) << r.out;
}
