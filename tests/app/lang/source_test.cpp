#include "app/lang/source.hpp"

#include <gtest/gtest.h>

namespace knot::app {
namespace {

SourceLoc at(const SourcePtr& f, int line, int col, std::size_t length) {
  SourceLoc l;
  l.file = f;
  l.line = line;
  l.col = col;
  l.length = length;
  return l;
}

TEST(Diagnostics, FileLineColumnSourceLineAndCaret) {
  auto f = makeSource("scene.kb", "knot overhand\nstyle radus=0.1\n");
  Diagnostic d{DiagnosticKind::Script, at(f, 2, 7, 5), "unknown option 'radus' for 'style' (did you mean 'radius'?)", {}};
  EXPECT_EQ(formatDiagnostic(d),
            "scene.kb:2:7: error: unknown option 'radus' for 'style' (did you mean 'radius'?)\n"
            "  style radus=0.1\n"
            "        ^~~~~\n");
  EXPECT_EQ(d.exitCode(), 2);
}

TEST(Diagnostics, TabsKeepTheCaretAligned) {
  auto f = makeSource("t.kb", "\tshow ropes\n");
  Diagnostic d{DiagnosticKind::Script, at(f, 1, 7, 5), "bad part", {}};
  EXPECT_EQ(formatDiagnostic(d), "t.kb:1:7: error: bad part\n  \tshow ropes\n  \t     ^~~~~\n");
}

TEST(Diagnostics, NotesAndKinds) {
  auto f = makeSource("a.kb", "include \"b.kb\"\n");
  Diagnostic d{DiagnosticKind::Runtime, at(f, 1, 9, 6), "boom", {{at(f, 1, 1, 7), "included from here"}}};
  EXPECT_EQ(formatDiagnostic(d),
            "a.kb:1:9: error: boom\n  include \"b.kb\"\n          ^~~~~~\na.kb:1:1: note: included from here\n");
  EXPECT_EQ(d.exitCode(), 3);
  d.kind = DiagnosticKind::Mismatch;
  EXPECT_EQ(d.exitCode(), 1);
}

TEST(Diagnostics, UnderlineStopsAtTheEndOfTheLine) {
  auto f = makeSource("t.kb", "ab\ncd\n");
  Diagnostic d{DiagnosticKind::Script, at(f, 1, 2, 40), "x", {}};
  EXPECT_EQ(formatDiagnostic(d), "t.kb:1:2: error: x\n  ab\n   ^\n");
}

TEST(Diagnostics, SourceLines) {
  auto f = makeSource("t.kb", "one\r\ntwo\nthree");
  EXPECT_EQ(f->line(1), "one");
  EXPECT_EQ(f->line(2), "two");
  EXPECT_EQ(f->line(3), "three");
  EXPECT_EQ(f->line(4), "");
  EXPECT_EQ(f->line(0), "");
}

}  // namespace
}  // namespace knot::app
