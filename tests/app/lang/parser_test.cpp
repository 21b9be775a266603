#include "app/lang/parser.hpp"

#include <gtest/gtest.h>

namespace knot::app {
namespace {

Script parse(const std::string& text) { return parseScript(makeSource("t.kb", text)); }

std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const ScriptError& e) {
    return e.diagnostic().loc.str() + ": " + e.diagnostic().message;
  }
  return "";
}

// A compact rendering of an expression tree.
std::string show(const Expr& e) {
  switch (e.kind) {
    case Expr::Kind::Number:
    case Expr::Kind::Word: return e.tok.text;
    case Expr::Kind::String: return "\"" + e.tok.text + "\"";
    case Expr::Kind::Variable: return "$" + e.tok.text;
    case Expr::Kind::Unary: return "(" + e.tok.text + show(e.args[0]) + ")";
    case Expr::Kind::Binary: return "(" + show(e.args[0]) + e.tok.text + show(e.args[1]) + ")";
    case Expr::Kind::Call: {
      std::string s = e.tok.text + "(";
      for (std::size_t i = 0; i < e.args.size(); ++i) s += (i ? "," : "") + show(e.args[i]);
      return s + ")";
    }
  }
  return "?";
}

std::vector<std::string> args(const Statement& s) {
  std::vector<std::string> out;
  for (const Arg& a : s.args) out.push_back((a.named ? a.name + "=" : "") + show(a.value));
  return out;
}

TEST(Parser, CommandsWithPositionalAndNamedArguments) {
  Script s = parse("knot overhand cut=2\ncamera orbit = 30 fit\n\n# note\nrender \"a.png\"\n");
  ASSERT_EQ(s.statements.size(), 3u);
  EXPECT_EQ(s.statements[0].name, "knot");
  EXPECT_EQ(args(s.statements[0]), (std::vector<std::string>{"overhand", "cut=2"}));
  EXPECT_EQ(args(s.statements[1]), (std::vector<std::string>{"orbit=30", "fit"}));
  EXPECT_EQ(s.statements[2].loc.str(), "t.kb:5:1");
}

TEST(Parser, ArithmeticPrecedenceAndNegativeArguments) {
  Script s = parse("c a=1+2*3 b=(1+2)*3 c=-$x*2 d=$a-1 e=$a - 1\nsize 640 -480\nsize 640 - 480\n");
  EXPECT_EQ(args(s.statements[0]),
            (std::vector<std::string>{"a=(1+(2*3))", "b=((1+2)*3)", "c=((-$x)*2)", "d=($a-1)", "e=($a-1)"}));
  // A blank before '-' and none after starts a new argument.
  EXPECT_EQ(args(s.statements[1]), (std::vector<std::string>{"640", "(-480)"}));
  EXPECT_EQ(args(s.statements[2]), (std::vector<std::string>{"(640-480)"}));
}

TEST(Parser, FunctionCallsNeedNoBlankBeforeTheParenthesis) {
  Script s = parse("c x=max(1, sin($t)*2) y=\"%03d\" % $i\n");
  EXPECT_EQ(args(s.statements[0]), (std::vector<std::string>{"x=max(1,(sin($t)*2))", "y=(\"%03d\"%$i)"}));
}

TEST(Parser, SetForAndInclude) {
  Script s = parse(
      "set step = 5\n"
      "for i in 0..359 step $step {\n"
      "  camera orbit=$i\n"
      "  for k in overhand figure-eight { knot $k }\n"
      "}\n"
      "include \"common.kb\"\n");
  ASSERT_EQ(s.statements.size(), 3u);
  const Statement& set = s.statements[0];
  EXPECT_EQ(set.kind, Statement::Kind::Set);
  EXPECT_EQ(set.name, "step");
  const Statement& loop = s.statements[1];
  EXPECT_EQ(loop.kind, Statement::Kind::For);
  EXPECT_TRUE(loop.isRange);
  ASSERT_EQ(loop.items.size(), 3u);
  EXPECT_EQ(show(loop.items[2]), "$step");
  ASSERT_EQ(loop.body.size(), 2u);
  const Statement& inner = loop.body[1];
  EXPECT_FALSE(inner.isRange);
  ASSERT_EQ(inner.items.size(), 2u);
  EXPECT_EQ(show(inner.items[1]), "figure-eight");
  ASSERT_EQ(inner.body.size(), 1u);
  EXPECT_EQ(args(inner.body[0]), (std::vector<std::string>{"$k"}));
  EXPECT_EQ(s.statements[2].kind, Statement::Kind::Include);
}

TEST(Parser, BraceOnTheNextLine) {
  Script s = parse("for i in 1..2\n{\n  print $i\n}\n");
  ASSERT_EQ(s.statements.size(), 1u);
  EXPECT_EQ(s.statements[0].body.size(), 1u);
}

TEST(Parser, SyntaxErrorsAreLocated) {
  EXPECT_EQ(errorOf("knot overhand\n= 3\n"), "t.kb:2:1: expected a command at the start of a statement, found '='");
  EXPECT_EQ(errorOf("camera orbit=\n"), "t.kb:1:13: option 'orbit' needs a value after '='");
  EXPECT_EQ(errorOf("camera orbit=(1+2\n"), "t.kb:1:18: expected ')' to close '(' at t.kb:1:14");
  EXPECT_EQ(errorOf("for i in 0..3 {\n print $i\n"), "t.kb:3:1: missing '}' at the end of the file to close a block");
  EXPECT_EQ(errorOf("}\n"), "t.kb:1:1: '}' without a matching '{'");
  EXPECT_EQ(errorOf("set x 3\n"), "t.kb:1:7: expected '=' after 'set x'");
  EXPECT_EQ(errorOf("set x =\n"), "t.kb:1:7: 'set x =' needs a value");
  EXPECT_EQ(errorOf("set x = 1 2\n"), "t.kb:1:11: unexpected number 2 after the value of 'set'");
  EXPECT_EQ(errorOf("for 3 in 1..2 {}\n"), "t.kb:1:5: 'for' needs a loop variable name, found number 3");
  EXPECT_EQ(errorOf("for i 1..2 {}\n"), "t.kb:1:7: expected 'in' after 'for i'");
  EXPECT_EQ(errorOf("for i in 1..2\nprint $i\n"), "t.kb:2:1: expected '{' to open the body of the loop");
  EXPECT_EQ(errorOf("include\n"), "t.kb:1:1: 'include' needs a file name: include \"file.kb\"");
  EXPECT_EQ(errorOf("print max(1 2)\n"), "t.kb:1:13: expected ',' or ')' in the call of max()");
  EXPECT_EQ(errorOf("print 3 +\n"), "t.kb:1:10: expected a value, found end of line");
}

TEST(Parser, NeedsMoreInput) {
  EXPECT_FALSE(needsMoreInput("knot overhand"));
  EXPECT_TRUE(needsMoreInput("for i in 1..3 {"));
  EXPECT_TRUE(needsMoreInput("for i in 1..3 {\n print $i"));
  EXPECT_FALSE(needsMoreInput("for i in 1..3 {\n print $i\n}"));
  EXPECT_TRUE(needsMoreInput("camera orbit=3 \\"));
  EXPECT_FALSE(needsMoreInput("print \"{\""));
}

}  // namespace
}  // namespace knot::app
