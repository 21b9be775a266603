#include "app/lang/tokenizer.hpp"

#include <gtest/gtest.h>

namespace knot::app {
namespace {

std::vector<Token> lex(const std::string& text) { return tokenize(makeSource("t.kb", text)); }

// Kinds and texts, without the final End token.
std::vector<std::string> shapes(const std::string& text) {
  std::vector<std::string> out;
  for (const Token& t : lex(text)) {
    switch (t.kind) {
      case TokenKind::Word: out.push_back("W:" + t.text); break;
      case TokenKind::Number: out.push_back("N:" + t.text); break;
      case TokenKind::String: out.push_back("S:" + t.text); break;
      case TokenKind::Variable: out.push_back("V:" + t.text); break;
      case TokenKind::Punct: out.push_back("P:" + t.text); break;
      case TokenKind::Newline: out.push_back("NL"); break;
      case TokenKind::End: break;
    }
  }
  return out;
}

std::string errorOf(const std::string& text) {
  try {
    lex(text);
  } catch (const ScriptError& e) {
    return e.diagnostic().loc.str() + ": " + e.diagnostic().message;
  }
  return "";
}

TEST(Tokenizer, CommandWithOptions) {
  EXPECT_EQ(shapes("camera orbit=30 elevation=-12.5 fit\n"),
            (std::vector<std::string>{"W:camera", "W:orbit", "P:=", "N:30", "W:elevation", "P:=", "P:-", "N:12.5",
                                      "W:fit", "NL"}));
}

TEST(Tokenizer, EveryTokenCarriesFileLineAndColumn) {
  auto t = lex("knot overhand\n  render \"a.png\"\n");
  ASSERT_GE(t.size(), 5u);
  EXPECT_EQ(t[0].loc.str(), "t.kb:1:1");
  EXPECT_EQ(t[1].loc.str(), "t.kb:1:6");
  EXPECT_EQ(t[1].loc.length, 8u);
  EXPECT_EQ(t[3].loc.str(), "t.kb:2:3");
  EXPECT_EQ(t[4].loc.str(), "t.kb:2:10");
  EXPECT_EQ(t[4].loc.length, 7u);  // the quotes included
}

TEST(Tokenizer, ColumnsCountCharactersNotBytes) {
  auto t = lex("print \"é\" x\n");
  EXPECT_EQ(t[2].loc.col, 11);
}

TEST(Tokenizer, CommentsAndBlankLines) {
  EXPECT_EQ(shapes("# heading\n\nknot overhand  # trailing\n"),
            (std::vector<std::string>{"NL", "NL", "W:knot", "W:overhand", "NL"}));
}

TEST(Tokenizer, HashGluedToEqualsIsAColour) {
  EXPECT_EQ(shapes("style rope=#c8553d\n"),
            (std::vector<std::string>{"W:style", "W:rope", "P:=", "W:#c8553d", "NL"}));
  // After a blank it starts a comment, so the option has no value (the parser says so).
  EXPECT_EQ(shapes("style rope= #c8553d\n"), (std::vector<std::string>{"W:style", "W:rope", "P:=", "NL"}));
}

TEST(Tokenizer, RangesAreNotDecimals) {
  EXPECT_EQ(shapes("for i in 0..359 step 5 {"),
            (std::vector<std::string>{"W:for", "W:i", "W:in", "N:0", "P:..", "N:359", "W:step", "N:5", "P:{"}));
  EXPECT_EQ(shapes("0.5..1.5"), (std::vector<std::string>{"N:0.5", "P:..", "N:1.5"}));
}

TEST(Tokenizer, NumbersAndDigitWords) {
  auto t = lex("1e-3 2.5E2 8_18 1280x720 figure-eight ease-in-out a-1");
  EXPECT_EQ(t[0].kind, TokenKind::Number);
  EXPECT_DOUBLE_EQ(t[0].number, 0.001);
  EXPECT_DOUBLE_EQ(t[1].number, 250);
  EXPECT_EQ(t[2].kind, TokenKind::Word);
  EXPECT_EQ(t[2].text, "8_18");
  EXPECT_EQ(t[3].text, "1280x720");
  EXPECT_EQ(t[4].text, "figure-eight");
  EXPECT_EQ(t[5].text, "ease-in-out");
  // A hyphen before a digit is subtraction.
  EXPECT_EQ(t[6].text, "a");
  EXPECT_TRUE(t[7].isPunct("-"));
}

TEST(Tokenizer, StringEscapesAndInterpolation) {
  auto t = lex(R"(print "a\tb \"q\" \$5 ${name}/$i.png")");
  ASSERT_EQ(t[1].kind, TokenKind::String);
  EXPECT_EQ(t[1].text, "a\tb \"q\" $5 ${name}/${i}.png");
  ASSERT_EQ(t[1].parts.size(), 5u);
  EXPECT_FALSE(t[1].parts[0].isVariable);
  EXPECT_EQ(t[1].parts[0].text, "a\tb \"q\" $5 ");
  EXPECT_TRUE(t[1].parts[1].isVariable);
  EXPECT_EQ(t[1].parts[1].text, "name");
  EXPECT_EQ(t[1].parts[1].loc.col, 23);
  EXPECT_EQ(t[1].parts[2].text, "/");
  EXPECT_TRUE(t[1].parts[3].isVariable);
  EXPECT_EQ(t[1].parts[3].text, "i");
  EXPECT_EQ(t[1].parts[4].text, ".png");
}

TEST(Tokenizer, SingleQuotesAreRaw) {
  auto t = lex(R"(knot gauss '1+ 2- $x \n')");
  EXPECT_TRUE(t[2].raw);
  EXPECT_EQ(t[2].text, "1+ 2- $x \\n");
  ASSERT_EQ(t[2].parts.size(), 1u);
  EXPECT_FALSE(t[2].parts[0].isVariable);
}

TEST(Tokenizer, Variables) {
  EXPECT_EQ(shapes("$a ${b_2}*3"), (std::vector<std::string>{"V:a", "V:b_2", "P:*", "N:3"}));
}

TEST(Tokenizer, LineContinuationAndSemicolons) {
  EXPECT_EQ(shapes("camera orbit=1 \\\n  elevation=2; fit\n"),
            (std::vector<std::string>{"W:camera", "W:orbit", "P:=", "N:1", "W:elevation", "P:=", "N:2", "NL",
                                      "W:fit", "NL"}));
  // Lines still count across the continuation.
  auto t = lex("a \\\n b");
  EXPECT_EQ(t[1].loc.str(), "t.kb:2:2");
}

TEST(Tokenizer, SpaceBeforeIsRecorded) {
  auto t = lex("size 640 -480 a-b");
  EXPECT_TRUE(t[2].spaceBefore);   // -
  EXPECT_FALSE(t[3].spaceBefore);  // 480
}

TEST(Tokenizer, ErrorsAreLocated) {
  EXPECT_EQ(errorOf("print \"open\n"), "t.kb:1:7: unterminated string (a string ends on its line)");
  EXPECT_EQ(errorOf("print \"bad \\q\""), "t.kb:1:12: unknown escape '\\q' (use \\n \\t \\r \\\\ \\\" \\' or \\$)");
  EXPECT_EQ(errorOf("print @"), "t.kb:1:7: unexpected character '@'");
  EXPECT_EQ(errorOf("x\n  print $ 3"),
            "t.kb:2:9: '$' must be followed by a variable name ($name or ${name}); write \\$ for a dollar sign");
  EXPECT_EQ(errorOf("print ${abc"), "t.kb:1:12: expected '}' to close '${abc'");
  EXPECT_EQ(errorOf("print 'raw"), "t.kb:1:7: unterminated string (a string ends on its line)");
}

TEST(Tokenizer, DescribeToken) {
  auto t = lex("w 3 \"s\" $v = \n");
  EXPECT_EQ(describeToken(t[0]), "word 'w'");
  EXPECT_EQ(describeToken(t[1]), "number 3");
  EXPECT_EQ(describeToken(t[2]), "string \"s\"");
  EXPECT_EQ(describeToken(t[3]), "variable $v");
  EXPECT_EQ(describeToken(t[4]), "'='");
  EXPECT_EQ(describeToken(t[5]), "end of line");
  EXPECT_EQ(describeToken(t[6]), "end of file");
}

}  // namespace
}  // namespace knot::app
