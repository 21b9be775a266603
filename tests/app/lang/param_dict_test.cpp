#include "app/lang/param_dict.hpp"

#include <gtest/gtest.h>

namespace knot::app {
namespace {

SourceLoc loc(int col) {
  static SourcePtr f = makeSource("t.kb", "style radius=0.1 colour=red\n");
  SourceLoc l;
  l.file = f;
  l.line = 1;
  l.col = col;
  return l;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ScriptError& e) {
    return e.diagnostic().loc.str() + ": " + e.diagnostic().message;
  }
  return "";
}

TEST(ParamDict, TypedGettersWithDefaults) {
  ParamDict p("style", loc(1));
  p.addNamed("radius", loc(7), Value::makeNumber(0.1, loc(14)));
  p.addNamed("gradient", loc(18), Value::makeWord("off", loc(27)));
  p.addNamed("rope", loc(18), Value::makeWord("#ff8000", loc(27)));
  p.addNamed("count", loc(18), Value::makeNumber(4, loc(27)));
  EXPECT_DOUBLE_EQ(p.getNumber("radius", 1), 0.1);
  EXPECT_DOUBLE_EQ(p.getNumber("missing", 2.5), 2.5);
  EXPECT_FALSE(p.getBool("gradient", true));
  EXPECT_EQ(p.getInt("count", 0, 0, 10), 4);
  auto c = p.findColour("rope");
  ASSERT_TRUE(c.has_value());
  EXPECT_FLOAT_EQ(c->r, 1.0f);
  EXPECT_FLOAT_EQ(c->g, 128 / 255.0f);
  EXPECT_FLOAT_EQ(c->b, 0.0f);
  EXPECT_NO_THROW(p.finish());
}

TEST(ParamDict, AnOptionLeftUnreadIsAnErrorWithASuggestion) {
  ParamDict p("style", loc(1));
  p.addNamed("radus", loc(7), Value::makeNumber(0.1, loc(13)));
  p.getNumber("radius", 1);
  p.getNumber("stroke", 1);
  EXPECT_EQ(errorOf([&] { p.finish(); }), "t.kb:1:7: unknown option 'radus' for 'style' (did you mean 'radius'?)");
}

TEST(ParamDict, ACommandWithoutOptions) {
  ParamDict p("render", loc(1));
  p.addNamed("size", loc(7), Value::makeNumber(1, loc(12)));
  EXPECT_EQ(errorOf([&] { p.finish(); }), "t.kb:1:7: 'render' takes no options, but got 'size'");
}

TEST(ParamDict, UnreadPositionalsAreErrors) {
  ParamDict p("show", loc(1));
  p.addPositional(Value::makeWord("ropes", loc(6)));
  p.takeWord("rope");
  p.takeWord("grid");
  EXPECT_EQ(errorOf([&] { p.finish(); }), "t.kb:1:6: unexpected argument word 'ropes' for 'show' (did you mean 'rope'?)");
}

TEST(ParamDict, RepeatedOptionsAreErrors) {
  ParamDict p("camera", loc(1));
  p.addNamed("orbit", loc(8), Value::makeNumber(1, loc(14)));
  EXPECT_EQ(errorOf([&] { p.addNamed("orbit", loc(16), Value::makeNumber(2, loc(22))); }),
            "t.kb:1:16: option 'orbit' given twice to 'camera' (first at t.kb:1:8)");
}

TEST(ParamDict, TypeErrorsPointAtTheValue) {
  ParamDict p("style", loc(1));
  p.addNamed("radius", loc(7), Value::makeWord("big", loc(14)));
  p.addNamed("count", loc(18), Value::makeNumber(2.5, loc(24)));
  p.addNamed("n", loc(18), Value::makeNumber(12, loc(24)));
  p.addNamed("on", loc(18), Value::makeWord("maybe", loc(24)));
  p.addNamed("mode", loc(18), Value::makeWord("perp", loc(24)));
  p.addNamed("rope", loc(18), Value::makeWord("rd", loc(24)));
  EXPECT_EQ(errorOf([&] { p.getNumber("radius", 0); }),
            "t.kb:1:14: option 'radius' of 'style' takes a number, not word 'big'");
  EXPECT_EQ(errorOf([&] { p.getInt("count", 0, 0, 9); }),
            "t.kb:1:24: option 'count' of 'style' takes a whole number, not 2.5");
  EXPECT_EQ(errorOf([&] { p.getInt("n", 0, 0, 9); }), "t.kb:1:24: option 'n' of 'style' must be in 0..9, not 12");
  EXPECT_EQ(errorOf([&] { p.getBool("on", false); }), "t.kb:1:24: option 'on' of 'style' takes on or off, not word 'maybe'");
  EXPECT_EQ(errorOf([&] { p.getEnum("mode", {"ortho", "persp"}, "persp"); }),
            "t.kb:1:24: option 'mode' of 'style' must be one of ortho, persp, not 'perp' (did you mean 'persp'?)");
  EXPECT_EQ(errorOf([&] { p.findColour("rope"); }),
            "t.kb:1:24: option 'rope' of 'style' takes a colour (#rrggbb, #rgb, #rrggbbaa or a name such as red), "
            "not word 'rd' (did you mean 'red'?)");
}

TEST(ParamDict, PositionalsInOrder) {
  ParamDict p("knot", loc(1));
  p.addPositional(Value::makeWord("gauss", loc(6)));
  p.addPositional(Value::makeString("1+ 2-", loc(12)));
  EXPECT_EQ(p.takeOneOf({"gauss", "dt"}), "gauss");
  EXPECT_EQ(p.requirePositional("a code").text, "1+ 2-");
  EXPECT_EQ(p.nextPositional(), nullptr);
  EXPECT_EQ(errorOf([&] { p.requirePositional("a third thing"); }), "t.kb:1:1: 'knot' needs a third thing");
}


TEST(Values, NumbersPrintLikeTheyWereWritten) {
  EXPECT_EQ(formatNumber(3), "3");
  EXPECT_EQ(formatNumber(-0.25), "-0.25");
  EXPECT_EQ(formatNumber(0.1 + 0.2), "0.3");
  EXPECT_EQ(formatNumber(1e20), "1e+20");
  EXPECT_EQ(Value::makeWord("rope").describe(), "word 'rope'");
  EXPECT_EQ(Value::makeString("a").describe(), "string \"a\"");
}

}  // namespace
}  // namespace knot::app
