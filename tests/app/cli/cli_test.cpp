// The command line itself (app/cli/cli.cpp, subcommands.cpp): help, suggestions, the
// common options, and that every command's help lists exactly the options it reads.

#include "app/cli/cli.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "test_support.hpp"

namespace knot::app {
namespace {

using knot::test::runKnotbench;

bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

std::set<std::string> declaredOptions(const Subcommand& s) {
  std::set<std::string> out;
  for (const OptionHelp& o : s.options)
    for (const std::string& n : o.nameList()) out.insert(n);
  return out;
}

// Both ways: every option a command reads is in its help, and every option its help lists
// is read. Each command runs in process with only an unknown option (and animate's output,
// which it checks first), so it reads all of its options and then stops at the leftover
// one (exit 2) before doing any work.
TEST(CliHelp, EveryCommandReadsExactlyTheOptionsItsHelpLists) {
  ASSERT_GE(subcommands().size(), 16u);
  for (const Subcommand& s : subcommands()) {
    std::vector<std::string> argv = {"--zzz-probe"};
    if (s.name == "animate") argv.insert(argv.begin(), {"-o", "probe.mp4"});
    ArgList args(argv);
    testing::internal::CaptureStderr();
    const int rc = s.run(args);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(rc, kExitUsage) << s.name << ": " << err;
    EXPECT_TRUE(has(err, "--zzz-probe")) << s.name << ": " << err;
    const std::set<std::string> read(args.queried().begin(), args.queried().end());
    const std::set<std::string> listed = declaredOptions(s);
    for (const std::string& o : read) EXPECT_TRUE(listed.count(o)) << s.name << " reads " << o << ", its help does not list it";
    for (const std::string& o : listed) EXPECT_TRUE(read.count(o)) << s.name << "'s help lists " << o << ", it does not read it";
    // No option is listed twice, nor shadows a common one.
    std::vector<std::string> names = s.optionNames();
    std::sort(names.begin(), names.end());
    EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end()) << s.name;
  }
}

TEST(CliHelp, ReadingAnUnlistedOptionIsABug) {
  ArgList args({"--size", "10x10"}, {"--view"});
  EXPECT_THROW(args.value("--size"), std::logic_error);
  EXPECT_FALSE(args.value("--view"));
}

TEST(CliHelp, HelpCommandEqualsDashDashHelp) {
  for (const Subcommand& s : subcommands()) {
    const auto a = runKnotbench("help " + s.name);
    const auto b = runKnotbench(s.name + " --help");
    EXPECT_EQ(a.exitCode, 0) << s.name;
    EXPECT_EQ(b.exitCode, 0) << s.name;
    EXPECT_EQ(a.out, b.out) << s.name;
    EXPECT_EQ(a.out, helpText(s)) << s.name;
    EXPECT_EQ(a.out.rfind("usage: knotbench " + s.name, 0), 0u) << a.out;
    // Each option it lists, with its value, and the common ones.
    for (const std::string& o : s.optionNames()) EXPECT_TRUE(has(a.out, o)) << s.name << " " << o;
  }
  // -h anywhere among the arguments, as --help.
  EXPECT_EQ(runKnotbench("render overhand -h").out, runKnotbench("help render").out);
  const auto top = runKnotbench("help");
  EXPECT_EQ(top.exitCode, 0);
  EXPECT_EQ(top.out, runKnotbench("--help").out);
  EXPECT_TRUE(has(top.out, "knotbench help <command>")) << top.out;
}

TEST(CliHelp, HelpOfAnUnknownCommandSuggests) {
  const auto r = runKnotbench("help inof");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "knotbench: error: unknown command 'inof' (did you mean 'info'?)\n");
  EXPECT_EQ(runKnotbench("help info render").exitCode, 2);
}

TEST(CliSuggest, UnknownCommandsGetTheClosestName) {
  auto r = runKnotbench("inof overhand");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err, "knotbench: error: unknown command 'inof' (did you mean 'info'?)\n");
  r = runKnotbench("rendr overhand");
  EXPECT_EQ(r.err, "knotbench: error: unknown command 'rendr' (did you mean 'render'?)\n");
  r = runKnotbench("frobnicate");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err, "knotbench: error: unknown command 'frobnicate' (see 'knotbench --help')\n");
}

TEST(CliSuggest, UnknownOptionsGetTheClosestOptionOfTheCommand) {
  auto r = runKnotbench("render overhand -o x.png --szie 10x10");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err, "knotbench: error: render: unknown option '--szie' (did you mean '--size'?)\n");
  // --view is render's, not export's.
  r = runKnotbench("export overhand -o x.svg --view lift");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(has(r.err, "export: unknown option '--view'")) << r.err;
  r = runKnotbench("info overhand --jsno");
  EXPECT_EQ(r.err, "knotbench: error: info: unknown option '--jsno' (did you mean '--json'?)\n");
  // --name=value is checked by its name.
  r = runKnotbench("weave overhand --layuot=paper");
  EXPECT_EQ(r.err, "knotbench: error: weave: unknown option '--layuot' (did you mean '--layout'?)\n");
  // An option's value is not taken for an option, whatever it looks like.
  r = runKnotbench("info overhand --table --jsno");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_FALSE(has(r.err, "unknown option")) << r.err;
  EXPECT_TRUE(has(r.err, "--jsno")) << r.err;  // the table file it could not read
  // Nothing is near: the command's help is named.
  r = runKnotbench("info overhand --zzzzzz");
  EXPECT_EQ(r.err, "knotbench: error: info: unknown option '--zzzzzz' (see 'knotbench info --help')\n");
}

TEST(CliCommonOptions, QuietAndVerboseAreAcceptedEverywhere) {
  for (const Subcommand& s : subcommands()) {
    // Each command still fails on its missing arguments, not on the option.
    for (const char* o : {"--quiet", "-q", "--verbose", "-v"}) {
      const auto r = runKnotbench(s.name + " " + o + " --zzz-probe");
      EXPECT_EQ(r.exitCode, 2) << s.name << " " << o;
      EXPECT_TRUE(has(r.err, "unknown option '--zzz-probe'")) << s.name << " " << o << ": " << r.err;
    }
  }
  const auto both = runKnotbench("info overhand --quiet --verbose");
  EXPECT_EQ(both.exitCode, 2);
  EXPECT_EQ(both.err, "knotbench: error: info: give --quiet or --verbose, not both\n");
}

TEST(CliVersion, NamesTheVersionAndTheCommit) {
  const auto r = runKnotbench("--version");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.out.rfind("knotbench " KNOTBENCH_VERSION " (commit ", 0), 0u) << r.out;
  EXPECT_EQ(r.out.back(), '\n');
  // A hash (with -dirty for local changes), or "unknown" outside a git checkout.
  const std::string commit = r.out.substr(r.out.find("(commit ") + 8, r.out.find(')') - r.out.find("(commit ") - 8);
  EXPECT_TRUE(commit == "unknown" || (commit.size() >= 12 && std::all_of(commit.begin(), commit.begin() + 12, [](char c) {
                                        return std::isxdigit(static_cast<unsigned char>(c));
                                      })))
      << commit;
}

// KNOT_LARGE_PAGES (app/exec/process_memory.hpp): 0 or 1, else an input error before any work.
TEST(CliEnvironment, KnotLargePagesTakesZeroOrOneAndRefusesAnythingElse) {
  for (const char* good : {"0", "1", ""}) {
    const auto r = runKnotbench("analyze overhand", "", std::string("KNOT_LARGE_PAGES=") + good);
    EXPECT_EQ(r.exitCode, 0) << good << ": " << r.err;
  }
  for (const char* bad : {"off", "yes", "2"}) {
    const auto r = runKnotbench("analyze overhand", "", std::string("KNOT_LARGE_PAGES=") + bad);
    EXPECT_EQ(r.exitCode, 2) << bad;
    EXPECT_EQ(r.err, std::string("knotbench: error: KNOT_LARGE_PAGES: '") + bad +
                         "' is not 0 or 1 (0 keeps the C library's allocator settings)\n");
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

}  // namespace
}  // namespace knot::app
