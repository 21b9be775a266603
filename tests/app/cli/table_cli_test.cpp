// --table wherever a knot is accepted: every subcommand that takes a KNOT finds the
// names of a user's table, and so does a script's `knot … table=`. Drawing commands run
// on the recording back end, so no GL context is needed.
#include <gtest/gtest.h>

#include <fstream>

#include "test_support.hpp"

namespace knot::app {
namespace {


using knot::test::runKnotbench;

class TableCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::tempDir("table-cli");
    table_ = dir_ + "/my_knots.tsv";
    // A KnotInfo-style table whose names the catalog does not know.
    std::ofstream(table_) << "name\tdt_notation\nmy-trefoil\t[4, 6, 2]\nmy-eight\t[4, 6, 8, 2]\n";
  }
  test::RunResult run(const std::string& args) {
    return runKnotbench(args + " --table " + test::quoted(table_), {}, "KNOT_GL_BACKEND=recording");
  }
  std::string dir_, table_;
};

TEST_F(TableCli, Info) {
  auto r = run("info my-eight --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"name\": \"my-eight\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"crossings\": 4"), std::string::npos) << r.out;
}

TEST_F(TableCli, Analyze) {
  auto r = run("analyze my-trefoil --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"name\": \"my-trefoil\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"crossings\": 3"), std::string::npos) << r.out;
}

TEST_F(TableCli, Weave) {
  auto r = run("weave my-eight");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("name:        my-eight"), std::string::npos) << r.out;
}

TEST_F(TableCli, Render) {
  auto r = run("render my-trefoil -o " + test::quoted(dir_ + "/r.png"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("3 crossings"), std::string::npos) << r.out;
}

TEST_F(TableCli, Export) {
  auto r = run("export my-eight -o " + test::quoted(dir_ + "/e.svg"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("SVG diagram, 4 crossings"), std::string::npos) << r.out;
}

TEST_F(TableCli, Motion) {
  auto r = run("motion my-trefoil --motion weave --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"target_code\": \"1+ 2- 3+ 1- 2+ 3-\""), std::string::npos) << r.out;
}

TEST_F(TableCli, Animate) {
  auto r = run("animate my-eight --frames 2 --size 64x48 --progress none -o " + test::quoted(dir_ + "/a/%04d.png"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("(2 frames, 64x48, 30 fps, "), std::string::npos) << r.out;
}

TEST_F(TableCli, ScriptsNameTheTableOnTheKnotCommand) {
  auto r = runKnotbench("run -", "knot my-eight table=\"" + table_ + "\"\nprint name crossings\n");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "my-eight 4\n");
  auto missing = runKnotbench("run -", "knot my-eight table=\"" + dir_ + "/none.tsv\"\n");
  EXPECT_EQ(missing.exitCode, 2) << missing.err;  // a file that cannot be read: the user's input
  EXPECT_NE(missing.err.find("<stdin>:1:21: error:"), std::string::npos) << missing.err;
}

TEST_F(TableCli, AColumnNeedsATable) {
  auto r = runKnotbench("info overhand --column dt_notation");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--column needs --table FILE"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace knot::app
