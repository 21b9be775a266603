// The run, check and repl subcommands, through the built binary.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_support.hpp"

using knot::test::runKnotbench;

namespace {

std::string writeScript(const std::string& dir, const std::string& name, const std::string& text) {
  std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(RunCli, PrintsFromStdin) {
  auto r = runKnotbench("run -", "set k = overhand\nknot $k\nprint name crossings code\nprint \"k is\" 2+1\n");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "3_1 3 1+ 2- 3+ 1- 2+ 3-\nk is 3\n");
  EXPECT_EQ(r.err, "");
}

TEST(RunCli, AnUnknownCommandStopsTheRunWithADiagnostic) {
  auto r = runKnotbench("run -", "print 1\nrendr \"x.png\"\nprint 2\n");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.out, "1\n");
  EXPECT_EQ(r.err,
            "<stdin>:2:1: error: unknown command 'rendr' (did you mean 'render'?)\n"
            "  rendr \"x.png\"\n"
            "  ^~~~~\n");
}

TEST(RunCli, AMisspelledOptionIsNeverIgnored) {
  auto r = runKnotbench("run -", "camera orbit=30 elevaton=20\nprint 1\n");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("<stdin>:1:17: error: unknown option 'elevaton' for 'camera' (did you mean 'elevation'?)"),
            std::string::npos)
      << r.err;
}

TEST(RunCli, ABadKnotCodeIsAScriptErrorPointingIntoTheCode) {
  auto r = runKnotbench("run -", "knot gauss \"1+ 2- 1- 7+\"\n");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.rfind("<stdin>:1:", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("error: "), std::string::npos) << r.err;
  auto u = runKnotbench("run -", "knot overhnd\n");
  EXPECT_EQ(u.exitCode, 2);
  EXPECT_NE(u.err.find("<stdin>:1:6: error: unknown knot 'overhnd'"), std::string::npos) << u.err;
}

TEST(RunCli, SetOverridesTheScript) {
  auto r = runKnotbench("run - --set n=7 --set name=figure-eight", "layout paper\nset n = 1\nknot $name\nprint $n crossings\n");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "7 4\n");
  auto tmpl = runKnotbench("run - --set 'pattern=f%03d.png'", "for i in 7..8 { print $pattern }\n");
  EXPECT_EQ(tmpl.exitCode, 0) << tmpl.err;
  EXPECT_EQ(tmpl.out, "f007.png\nf008.png\n");
  auto bad = runKnotbench("run - --set 9x=1", "print 1\n");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("knotbench: error: --set takes NAME=VALUE"), std::string::npos) << bad.err;
}

TEST(RunCli, ScriptFilesAndIncludes) {
  std::string dir = knot::test::tempDir("runcli");
  std::filesystem::create_directories(dir + "/lib");
  writeScript(dir + "/lib", "knots.kb", "set first = overhand\n");
  std::string main = writeScript(dir, "main.kb", "layout paper\ninclude \"lib/knots.kb\"\nknot $first\nprint crossings\n");
  auto r = runKnotbench("run '" + main + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "3\n");
  std::string cyc = writeScript(dir, "cycle.kb", "include \"cycle.kb\"\n");
  auto c = runKnotbench("run '" + cyc + "'");
  EXPECT_EQ(c.exitCode, 2);
  EXPECT_NE(c.err.find("error: include cycle: cycle.kb -> cycle.kb"), std::string::npos) << c.err;
}

TEST(RunCli, UsageErrors) {
  EXPECT_EQ(runKnotbench("run").exitCode, 2);
  EXPECT_EQ(runKnotbench("run a.kb b.kb").exitCode, 2);
  auto missing = runKnotbench("run /nonexistent/x.kb");
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("knotbench: error: cannot read the script: cannot read '/nonexistent/x.kb'"), std::string::npos)
      << missing.err;
  auto upd = runKnotbench("run - --update-goldens=sometimes", "print 1\n");
  EXPECT_EQ(upd.exitCode, 2);
  EXPECT_NE(upd.err.find("--update-goldens takes none, missing or all"), std::string::npos) << upd.err;
  EXPECT_EQ(runKnotbench("run - --bogus", "print 1\n").exitCode, 2);
}

TEST(CheckCli, ValidScriptsPass) {
  auto r = runKnotbench("check -", "knot overhand\nfor i in 0..3 { camera orbit=$i*90\n }\nprint crossings\n");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "<stdin>: ok (6 commands checked)\n");
}

TEST(CheckCli, ReportsEveryErrorWithoutRunning) {
  auto r = runKnotbench("check -",
                        "print crossings\n"
                        "knot overhand\n"
                        "show rop\n"
                        "camera fit distance=3\n"
                        "size 10x\n"
                        "print \"fine\"\n");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.out, "");  // check never prints the script's output
  EXPECT_NE(r.err.find("<stdin>:1:7: error: 'print crossings' needs a knot first"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("<stdin>:3:6: error: a part to show must be one of"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(did you mean 'rope'?)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("<stdin>:4:1: error: 'camera fit' frames the scene itself"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("<stdin>:5:6: error: the size must be WIDTHxHEIGHT"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("knotbench: 4 errors in <stdin>"), std::string::npos) << r.err;
}

TEST(CheckCli, AnUnrealizableCodeFailsTheCheckAsTheRunWould) {
  const std::string text = "knot gauss \"1+ 2- 1- 2+\"\n";
  auto check = runKnotbench("check -", text);
  auto run = runKnotbench("run -", text);
  EXPECT_EQ(check.exitCode, 2);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(check.err.find("<stdin>:1:12: error: no planar diagram"), std::string::npos) << check.err;
  EXPECT_EQ(run.err.substr(0, run.err.find('\n')), check.err.substr(0, check.err.find('\n')));
}

TEST(ReplCli, AnErrorNeverEndsTheSession) {
  auto r = runKnotbench("repl --no-preview",
                        "layout paper\n"
                        "knot overhand\n"
                        "bogus 1\n"
                        "print crossings\n"
                        "for i in 1..2 {\n"
                        "  print $i\n"
                        "}\n"
                        "set x = $undefined\n"
                        "help camera\n"
                        "print \"still here\"\n"
                        "quit\n"
                        "print \"not reached\"\n");
  // From a pipe: no banner, and the exit code of the worst command (2: script errors).
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.out.find("knotbench repl:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3\n1\n2\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("camera [orbit=DEG]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("still here\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("not reached"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("<repl>:1:1: error: unknown command 'bogus'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("error: undefined variable $undefined"), std::string::npos) << r.err;
}

TEST(ReplCli, PrintsThePreviewPathAtStart) {
  auto r = runKnotbench("repl --preview p.png --out /tmp/kbout", "");
  EXPECT_EQ(r.exitCode, 0);
  // Not a terminal: a note on standard error, nothing on standard output.
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("preview image: /tmp/kbout/p.png"), std::string::npos) << r.err;
  EXPECT_EQ(runKnotbench("repl --quiet --preview p.png --out /tmp/kbout", "").err, "");
}

TEST(ReplCli, APipedSessionExitsWithItsWorstStatus) {
  EXPECT_EQ(runKnotbench("repl --no-preview", "knot overhand\nprint crossings\n").exitCode, 0);
  const auto bad = runKnotbench("repl --no-preview", "knot nosuch\nknot overhand\nprint crossings\n");
  EXPECT_EQ(bad.exitCode, 2) << bad.err;
  EXPECT_EQ(bad.out, "3\n");  // the session went on after the error
}

TEST(ScriptCli, EverySubcommandHasHelp) {
  // Every command `knotbench --help` lists (the lines of its "commands:" section).
  auto top = runKnotbench("--help");
  ASSERT_EQ(top.exitCode, 0);
  std::vector<std::string> cmds;
  std::istringstream lines(top.out.substr(top.out.find("commands:\n") + 10));
  for (std::string line; std::getline(lines, line) && line.rfind("  ", 0) == 0;)
    cmds.push_back(line.substr(2, line.find(' ', 2) - 2));
  EXPECT_GE(cmds.size(), 14u);
  for (const char* must : {"run", "check", "repl", "compare", "animate", "render", "motion"})
    EXPECT_NE(std::find(cmds.begin(), cmds.end(), must), cmds.end()) << must;
  for (const std::string& cmd : cmds) {
    auto r = runKnotbench(std::string(cmd) + " --help");
    EXPECT_EQ(r.exitCode, 0) << cmd;
    EXPECT_EQ(r.out.rfind("usage: knotbench " + cmd, 0), 0u) << r.out;
  }
}

}  // namespace
