#include "app/lang/evaluator.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "recording_target.hpp"
#include "test_support.hpp"

namespace knot::app {
namespace {

using knot::test::RecordingTarget;
using knot::test::runText;
using Lines = std::vector<std::string>;

struct Fixture {
  RecordingTarget target;
  Evaluator ev{target};
};

TEST(Evaluator, VariablesArithmeticAndStrings) {
  Fixture f;
  Lines errs = runText(f.ev,
                       "set r = 0.5\n"
                       "set name = overhand\n"
                       "set n = (1 + 2) * 4 - 10 / 4 % 2\n"
                       "print $r*2 $n -$r \"knot ${name}: $r\" $name max(2, 7) round(2.5) 7 % 3\n"
                       "print \"a\" + 1 + \"b\" 2 + 3\n");
  EXPECT_TRUE(errs.empty()) << errs[0];
  EXPECT_EQ(f.target.calls,
            (Lines{"print 1 11.5 -0.5 \"knot overhand: 0.5\" overhand 7 3 1", "print \"a1b\" 5"}));
}

TEST(Evaluator, RangeLoopsAreInclusiveAndScoped) {
  Fixture f;
  Lines errs = runText(f.ev,
                       "set i = 99\n"
                       "for i in 0..10 step 5 { print $i }\n"
                       "for x in 3..1 { print $x }\n"
                       "for t in 0..1 step 0.25 { print $t }\n"
                       "print $i\n");
  EXPECT_TRUE(errs.empty()) << errs[0];
  EXPECT_EQ(f.target.calls, (Lines{"print 0", "print 5", "print 10", "print 3", "print 2", "print 1", "print 0",
                                   "print 0.25", "print 0.5", "print 0.75", "print 1", "print 99"}));
}

TEST(Evaluator, ListLoops) {
  Fixture f;
  Lines errs = runText(f.ev, "for k in overhand \"figure eight\" 3 {\n  knot $k\n}\n");
  EXPECT_TRUE(errs.empty());
  EXPECT_EQ(f.target.calls, (Lines{"knot overhand", "knot \"figure eight\"", "knot 3"}));
}

TEST(Evaluator, TemplatesTakeTheEnclosingLoopVariables) {
  Fixture f;
  Lines errs = runText(f.ev,
                       "for i in 0..2 { render \"frames/%04d.png\" }\n"
                       "for k in a b { for i in 1..1 { render \"%s_%02d.png\" } }\n"
                       "render \"%%d and 50%\"\n"
                       "render \"n%03d\" % 7\n"
                       "render (\"%.2f\" % 255) + (\"|%x\" % 255) + (\"|%-4d|\" % 25) + (\"%+d\" % 5)\n"
                       "set pattern = \"p%02d.png\"\n"
                       "for i in 3..3 { render $pattern; render \"dir/$pattern\" }\n");
  EXPECT_TRUE(errs.empty()) << errs[0];
  EXPECT_EQ(f.target.calls,
            (Lines{"render \"frames/0000.png\"", "render \"frames/0001.png\"", "render \"frames/0002.png\"",
                   "render \"a_01.png\"", "render \"b_01.png\"", "render \"%d and 50%\"", "render \"n007\"",
                   "render \"255.00|ff|25  |+5\"", "render \"p03.png\"", "render \"dir/p03.png\""}));
}

TEST(Evaluator, TemplateErrors) {
  Fixture f;
  EXPECT_EQ(runText(f.ev, "render \"frames/%04d.png\"\n"),
            (Lines{"t.kb:1:8: error: the template \"frames/%04d.png\" has a conversion but no loop variable to "
                   "fill it: use it inside a for loop, format it explicitly (\"…\" % $i), or write %% for a "
                   "literal %"}));
  Fixture g;
  EXPECT_EQ(runText(g.ev, "for t in 0..1 step 0.5 { render \"%d.png\" }\n"),
            (Lines{"t.kb:1:33: error: the template conversion '%d' needs a whole number, not 0.5"}));
}

TEST(Evaluator, SingleQuotedStringsAreNotTemplates) {
  Fixture f;
  Lines errs = runText(f.ev, "set x = 1\nprint '100% $x' '%d'\n");
  EXPECT_TRUE(errs.empty()) << errs[0];
  EXPECT_EQ(f.target.calls, (Lines{"print \"100% $x\" \"%d\""}));
}

TEST(Evaluator, OverridesWinOverTheScriptsSet) {
  Fixture f;
  f.ev.overrideVariable("size", Value::makeNumber(64));
  Lines errs = runText(f.ev, "set size = 512\nset other = 1\nprint $size $other\n");
  EXPECT_TRUE(errs.empty());
  EXPECT_EQ(f.target.calls, (Lines{"print 64 1"}));
}

TEST(Evaluator, UnknownCommandsAndVariablesSuggestNames) {
  Fixture f;
  EXPECT_EQ(runText(f.ev, "rendr \"x.png\"\n"),
            (Lines{"t.kb:1:1: error: unknown command 'rendr' (did you mean 'render'?)"}));
  Fixture g;
  EXPECT_EQ(runText(g.ev, "set radius = 1\nprint $radus\n"),
            (Lines{"t.kb:2:7: error: undefined variable $radus (did you mean 'radius'?)"}));
}

TEST(Evaluator, ArithmeticErrors) {
  Fixture f;
  EXPECT_EQ(runText(f.ev, "print 1/0\n"), (Lines{"t.kb:1:9: error: division by zero"}));
  Fixture g;
  EXPECT_EQ(runText(g.ev, "print rope*2\n"),
            (Lines{"t.kb:1:7: error: the left of '*' takes a number, not word 'rope'"}));
  Fixture h;
  EXPECT_EQ(runText(h.ev, "print sqrt(-1)\n"),
            (Lines{"t.kb:1:7: error: sqrt() is not defined here"}));
  Fixture i;
  EXPECT_EQ(runText(i.ev, "print sine(1)\n"),
            (Lines{"t.kb:1:7: error: unknown function 'sine()' (did you mean 'sin'?)"}));
  Fixture j;
  EXPECT_EQ(runText(j.ev, "for i in 0..10 step -1 { print $i }\n"),
            (Lines{"t.kb:1:21: error: 'step' -1 goes away from the end of the range 0..10"}));
}

TEST(Evaluator, BatchStopsAtTheFirstError) {
  Fixture f;
  Lines errs = runText(f.ev, "print 1\nshow\nbogus\nprint 2\n");
  f.target.failOn = "";
  EXPECT_EQ(errs.size(), 1u);
  EXPECT_EQ(f.target.calls, (Lines{"print 1", "show"}));  // the recorder accepts a bare show
  EXPECT_EQ(f.ev.exitCode(), 2);
}

TEST(Evaluator, RuntimeErrorsEarnExitThree) {
  Fixture f;
  f.target.failOn = "render";
  f.target.failKind = DiagnosticKind::Runtime;
  Lines errs = runText(f.ev, "render \"a.png\"\nprint 1\n");
  EXPECT_EQ(errs, (Lines{"t.kb:1:1: error: rejected"}));
  EXPECT_TRUE(f.target.calls.empty());
  EXPECT_EQ(f.ev.exitCode(), 3);
}

TEST(Evaluator, MismatchesDoNotStopTheRun) {
  Fixture f;
  f.target.failOn = "expect";
  f.target.failKind = DiagnosticKind::Mismatch;
  Lines errs = runText(f.ev, "expect golden \"a.png\"\nprint 1\nexpect golden \"b.png\"\n");
  EXPECT_EQ(errs.size(), 2u);
  EXPECT_EQ(f.target.calls, (Lines{"print 1"}));
  EXPECT_EQ(f.ev.exitCode(), 1);
}

TEST(Evaluator, CheckModeReportsEveryErrorOnce) {
  RecordingTarget target;
  EvalOptions opt;
  opt.keepGoing = true;
  Evaluator ev(target, opt);
  Lines errs = runText(ev, "bogus\nfor i in 1..50 { print $nope }\nprint 1\n");
  EXPECT_EQ(errs, (Lines{"t.kb:1:1: error: unknown command 'bogus'", "t.kb:2:24: error: undefined variable $nope"}));
  EXPECT_EQ(target.calls, (Lines{"print 1"}));
  EXPECT_EQ(ev.exitCode(), 2);
}

TEST(Evaluator, LoopErrorsNoteTheIteration) {
  Fixture f;
  f.target.failOn = "render";
  f.ev.runSource(makeSource("t.kb", "for i in 0..3 {\n  render \"x\"\n}\n"));
  ASSERT_EQ(f.ev.diagnostics().size(), 1u);
  const Diagnostic& d = f.ev.diagnostics()[0];
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0].first.str(), "t.kb:1:1");
  EXPECT_EQ(d.notes[0].second, "in the loop with i = 0");
}

class IncludeTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = knot::test::tempDir("include"); }
  void write(const std::string& name, const std::string& text) {
    std::filesystem::create_directories(std::filesystem::path(dir_ + "/" + name).parent_path());
    std::ofstream(dir_ + "/" + name) << text;
  }
  std::string dir_;
};

TEST_F(IncludeTest, IncludesResolveBesideTheIncludingFile) {
  write("main.kb", "set who = main\ninclude \"lib/a.kb\"\nprint $from_a\n");
  write("lib/a.kb", "set from_a = $who\ninclude \"b.kb\"\n");
  write("lib/b.kb", "print \"in b\"\n");
  RecordingTarget target;
  Evaluator ev(target);
  EXPECT_TRUE(ev.runFile(dir_ + "/main.kb"));
  EXPECT_EQ(target.calls, (Lines{"print \"in b\"", "print main"}));
}

TEST_F(IncludeTest, CyclesAreDetected) {
  write("a.kb", "print 1\ninclude \"b.kb\"\n");
  write("b.kb", "include \"a.kb\"\n");
  RecordingTarget target;
  Evaluator ev(target);
  EXPECT_FALSE(ev.runFile(dir_ + "/a.kb"));
  ASSERT_EQ(ev.diagnostics().size(), 1u);
  const Diagnostic& d = ev.diagnostics()[0];
  EXPECT_EQ(d.message, "include cycle: a.kb -> b.kb -> a.kb");
  EXPECT_EQ(d.loc.file->name, dir_ + "/b.kb");
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0].second, "included from here");
  EXPECT_EQ(d.notes[0].first.str(), dir_ + "/a.kb:2:1");
  EXPECT_EQ(ev.exitCode(), 2);
}

TEST_F(IncludeTest, ASelfIncludeAndAMissingFile) {
  write("self.kb", "include \"self.kb\"\n");
  RecordingTarget target;
  Evaluator ev(target);
  EXPECT_FALSE(ev.runFile(dir_ + "/self.kb"));
  EXPECT_EQ(ev.diagnostics()[0].message, "include cycle: self.kb -> self.kb");
  write("m.kb", "include \"nope.kb\"\n");
  Evaluator ev2(target);
  EXPECT_FALSE(ev2.runFile(dir_ + "/m.kb"));
  EXPECT_EQ(ev2.diagnostics()[0].message, "cannot include: cannot read '" + dir_ + "/nope.kb': No such file or directory");
}

TEST(Evaluator, VariablesPersistAcrossRuns) {
  Fixture f;
  runText(f.ev, "set a = 2\n");
  f.ev.clearDiagnostics();
  runText(f.ev, "print $a*3\n");
  EXPECT_EQ(f.target.calls, (Lines{"print 6"}));
}

}  // namespace
}  // namespace knot::app
