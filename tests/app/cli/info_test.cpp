// knotbench info and list, run as a user would.

#include <gtest/gtest.h>

#include <fstream>

#include "test_support.hpp"

using knot::test::runKnotbench;

namespace {
bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }
}  // namespace

TEST(InfoCli, DescribesACatalogKnot) {
  auto r = runKnotbench("info overhand");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_TRUE(has(r.out, "name:         3_1\n")) << r.out;
  EXPECT_TRUE(has(r.out, "code:         1+ 2- 3+ 1- 2+ 3-\n")) << r.out;
  EXPECT_TRUE(has(r.out, "crossings:    3\n")) << r.out;
  EXPECT_TRUE(has(r.out, "knot units:   1\n")) << r.out;
  EXPECT_TRUE(has(r.out, "closed code:  1 -2 3 -1 2 -3\n")) << r.out;
  // The catalog's trefoil carries the built-in table's crossing signs: the right-handed
  // trefoil, its invariants exact, and named.
  for (const char* line : {"jones:        t+ t^3-t^4\n", "alexander:    t^(-1)-1+ t\n", "determinant:  3\n",
                           "signature:    -2\n", "identified:   3_1\n",
                           "chirality:    table: the diagram is the table's, with its crossing signs\n"})
    EXPECT_TRUE(has(r.out, line)) << line << r.out;
  // Its code alone is either trefoil, and says so.
  r = runKnotbench("info '1+ 2- 3+ 1- 2+ 3-'");
  EXPECT_TRUE(has(r.out, "jones:        -t^(-4)+ t^(-3)+ t^(-1)   (up to mirror image") ||
              has(r.out, "jones:        t+ t^3-t^4   (up to mirror image"))
      << r.out;
  EXPECT_TRUE(has(r.out, "signature:    2   (up to sign)\n") || has(r.out, "signature:    -2   (up to sign)\n"))
      << r.out;
  EXPECT_TRUE(has(r.out, "identified:   3_1\nchirality:    undetermined: the code carries no crossing signs")) << r.out;
}

TEST(InfoCli, JsonHasTheDocumentedKeys) {
  auto r = runKnotbench("info figure-eight --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* key : {"\"name\": \"4_1\"", "\"format\": \"dt\"", "\"code\": \"1+ 2- 3+ 1- 4+ 3- 2+ 4-\"",
                          "\"crossings\": 4", "\"knot_units\": [", "\"closed_code\": ",
                          "\"jones\": \"t^(-2)-t^(-1)+ 1-t+ t^2\"", "\"jones_exact\": true",
                          "\"alexander\": \"-t^(-1)+ 3-t\"", "\"determinant\": 5", "\"signature\": 0",
                          "\"signature_exact\": true", "\"identified\": {", "\"chirality\": \"amphichiral\""})
    EXPECT_TRUE(has(r.out, key)) << key << "\n" << r.out;
}

TEST(InfoCli, PdCodesGiveTheExactJonesPolynomial) {
  auto r = runKnotbench("info '[[1,5,2,4],[3,1,4,6],[5,3,6,2]]' --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "\"format\": \"pd\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"jones\": \"t+ t^3-t^4\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"jones_exact\": true")) << r.out;
  // Granny and square share a code but not a polynomial.
  auto g = runKnotbench("info granny"), s = runKnotbench("info square");
  ASSERT_EQ(g.exitCode, 0);
  ASSERT_EQ(s.exitCode, 0);
  EXPECT_TRUE(has(g.out, "jones:        t^2+ 2*t^4-2*t^5+ t^6-2*t^7+ t^8\n")) << g.out;
  EXPECT_TRUE(has(s.out, "jones:        -t^(-3)+ t^(-2)-t^(-1)+ 3-t+ t^2-t^3\n")) << s.out;
  EXPECT_TRUE(has(g.out, "note:         over/under codes cannot tell the granny and square knots apart")) << g.out;
}

TEST(InfoCli, PaperCodes) {
  auto r = runKnotbench("info shoelace");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "jones:        1   (up to mirror image")) << r.out;
  EXPECT_TRUE(has(r.out, "identified:   unknot (the code simplifies to no crossings)\n")) << r.out;
  // A literal code is named by what it ties: the paper's double coin is 8_18.
  r = runKnotbench("info '1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-' --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "\"name\": \"8_18\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"jones_exact\": false")) << r.out;
  EXPECT_TRUE(has(r.out, "\"jones\": \"t^(-4)-4*t^(-3)+ 6*t^(-2)-7*t^(-1)+ 9-7*t+ 6*t^2-4*t^3+ t^4\"")) << r.out;
}

TEST(InfoCli, UnrealizableCodesHaveNoJonesPolynomial) {
  auto r = runKnotbench("info '1+ 2- 1- 2+' --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "\"jones\": null")) << r.out;
  EXPECT_TRUE(has(r.out, "\"jones_error\": \"no planar diagram")) << r.out;
  EXPECT_TRUE(has(r.out, "\"identified\": null")) << r.out;
  r = runKnotbench("info '1+ 2- 1- 2+'");
  EXPECT_TRUE(has(r.out, "jones:        none: no planar diagram")) << r.out;
  EXPECT_TRUE(has(r.out, "identified:   none (no invariant without a diagram)\n")) << r.out;
}

TEST(InfoCli, InputErrorsExitWith2) {
  auto r = runKnotbench("info nosuch");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(r.err, "knotbench: error: unknown knot 'nosuch': not a catalog name (see 'knotbench list') nor a code\n");
  r = runKnotbench("info '1+ 2- 1+ 2+'");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "knotbench: error: column 7: crossing 1 is passed over twice")) << r.err;
  r = runKnotbench("info '[[1,5,2,4],[3,1,4]]'");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "knotbench: error: column 12: a crossing lists 4 edge labels, this one has 3")) << r.err;
  r = runKnotbench("info overhand --cut 6");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err, "knotbench: error: cut point 6 is out of range 0..5\n");
  r = runKnotbench("info");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "knotbench: error: info: takes one KNOT")) << r.err;
  r = runKnotbench("info overhand --bogus");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "knotbench: error: info: unknown option '--bogus'")) << r.err;
}

TEST(InfoCli, UserTables) {
  const std::string dir = knot::test::tempDir("info");
  std::ofstream(dir + "/mine.csv") << "name,pd_notation\nmy-trefoil,\"[[1,5,2,4],[3,1,4,6],[5,3,6,2]]\"\n";
  auto r = runKnotbench("info my-trefoil --table '" + dir + "/mine.csv' --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "\"name\": \"my-trefoil\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"jones\": \"t+ t^3-t^4\"")) << r.out;
  // Catalog names still resolve with a table given.
  r = runKnotbench("info 8_18 --table '" + dir + "/mine.csv'");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  r = runKnotbench("list --table '" + dir + "/mine.csv'");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "my-trefoil          3 crossings  [[1,5,2,4],[3,1,4,6],[5,3,6,2]]\n")) << r.out;
  // Table errors: input errors (2) name file, line and column; unreadable files are runtime errors (3).
  std::ofstream(dir + "/bad.csv") << "name,dt_notation\nk,\"4 6 6\"\n";
  r = runKnotbench("info k --table '" + dir + "/bad.csv'");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "knotbench: error: " + dir + "/bad.csv:2:8: column 'dt_notation' of 'k': DT entry 6 repeats"))
      << r.err;
  r = runKnotbench("list --table '" + dir + "/absent.csv'");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "knotbench: error: the knot table: cannot read '" + dir + "/absent.csv'")) << r.err;
}

TEST(ListCli, ListsTheCatalog) {
  auto r = runKnotbench("list");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* line : {"3_1                 the overhand knot (trefoil) (overhand, trefoil)\n",
                           "8_18                the double-coin (Carrick mat) knot (double-coin, carrick-mat)\n",
                           "9_32                knot 9_32\n", "shoelace            the paper's shoelace unknot",
                           "square              the square (reef) knot"})
    EXPECT_TRUE(has(r.out, line)) << line;
  r = runKnotbench("list --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(has(r.out, "\"name\": \"7_4\"")) << r.out;
  EXPECT_TRUE(has(r.out, "\"aliases\": [\"endless\"]")) << r.out;
  EXPECT_EQ(runKnotbench("list extra").exitCode, 2);
}

TEST(Cli, HelpAndVersion) {
  auto r = runKnotbench("--help");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_TRUE(has(r.out, "info")) << r.out;
  EXPECT_TRUE(has(r.out, "list")) << r.out;
  r = runKnotbench("info --help");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_TRUE(has(r.out, "--table FILE")) << r.out;
  r = runKnotbench("--version");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_TRUE(has(r.out, "knotbench ")) << r.out;
}
