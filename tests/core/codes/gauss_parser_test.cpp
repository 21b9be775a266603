#include "core/codes/gauss_parser.hpp"

#include <gtest/gtest.h>

using namespace knot::core;

namespace {
std::string parsed(const char* s, std::size_t cut = 0) {
  auto r = parseKnotCode(s, cut);
  return r.ok() ? r->open.toString() : "error: " + r.error().message;
}
std::size_t errorOffset(const char* s) {
  auto r = parseKnotCode(s);
  EXPECT_FALSE(r.ok()) << s;
  return r.ok() || !r.error().offset ? std::string::npos : *r.error().offset;
}
}  // namespace

TEST(GaussParser, PaperNotation) {
  EXPECT_EQ(parsed("1+ 2- 3+ 1- 2+ 3-"), "1+ 2- 3+ 1- 2+ 3-");
  EXPECT_EQ(parsed("1^+ 2^- 3^+ 1^- 2^+ 3^-"), "1+ 2- 3+ 1- 2+ 3-");
  EXPECT_EQ(parseKnotCode("1+ 2- 3+ 1- 2+ 3-")->format, CodeFormat::Paper);
}

TEST(GaussParser, OverUnderNotation) {
  EXPECT_EQ(parsed("O1 U2 O3 U1 O2 U3"), "1+ 2- 3+ 1- 2+ 3-");
  EXPECT_EQ(parseKnotCode("O1 U2 O3 U1 O2 U3")->format, CodeFormat::OverUnder);
}

TEST(GaussParser, SignedIntegersAreClosed) {
  auto r = parseKnotCode("{1, -2, 3, -1, 2, -3}");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->format, CodeFormat::Signed);
  ASSERT_TRUE(r->closed.has_value());
  EXPECT_EQ(r->open.toString(), "1+ 2- 3+ 1- 2+ 3-");
  EXPECT_EQ(parsed("{1, -2, 3, -1, 2, -3}", 1), "1- 2+ 3- 1+ 2- 3+");
}

TEST(GaussParser, DTCodes) {
  EXPECT_EQ(parsed("4 6 2"), "1+ 2- 3+ 1- 2+ 3-");
  EXPECT_EQ(parsed("[4, 6, 2]"), "1+ 2- 3+ 1- 2+ 3-");
  EXPECT_EQ(parseKnotCode("4 6 2")->format, CodeFormat::DT);
  // Figure-eight: DT 4 6 8 2.
  EXPECT_EQ(parsed("4 6 8 2"), "1+ 2- 3+ 1- 4+ 3- 2+ 4-");
  // A negative entry flips the crossing: that pass pair is no longer alternating.
  EXPECT_EQ(parsed("4 -6 2"), "1+ 2- 3- 1- 2+ 3+");
}

TEST(GaussParser, NormalisesLabels) { EXPECT_EQ(parsed("5+ 9- 5- 9+"), "1+ 2- 1- 2+"); }

TEST(GaussParser, ErrorsPointAtTokens) {
  // A label that appears once.
  EXPECT_EQ(errorOffset("1+ 2- 3+ 1- 2+"), 6u);
  // Three times.
  EXPECT_EQ(errorOffset("1+ 1- 1+"), 6u);
  // Over twice.
  EXPECT_EQ(errorOffset("1+ 2- 1+ 2+"), 6u);
  // Unknown token.
  EXPECT_EQ(errorOffset("1+ 2x 1- 2+"), 3u);
  // Mixed notations.
  EXPECT_EQ(errorOffset("1+ U2 1- O2"), 3u);
  // DT not a permutation of the even numbers.
  EXPECT_EQ(errorOffset("4 6 6"), 4u);
  EXPECT_EQ(errorOffset("4 8 2"), 2u);
}

TEST(GaussParser, ErrorMessagesSayWhy) {
  auto r = parseKnotCode("1+ 2- 3+ 1- 2+");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "crossing 3 appears only once");
  r = parseKnotCode("1+ 2- 1+ 2+");
  EXPECT_EQ(r.error().message, "crossing 1 is passed over twice");
  r = parseKnotCode("1+ 2- 1- 2+ 1+");
  EXPECT_EQ(r.error().message, "crossing 1 appears three or more times");
  r = parseKnotCode("   ");
  EXPECT_NE(r.error().message.find("empty code"), std::string::npos);
  r = parseKnotCode("4 6 6");
  EXPECT_NE(r.error().message.find("not a permutation of the even numbers"), std::string::npos);
  EXPECT_EQ(describe(parseKnotCode("1+ 2x").error(), "1+ 2x"),
            "column 4: unknown token '2x': expected a pass such as 3+, 3^-, O3, U3 or -3\n  1+ 2x\n     ^~");
}

TEST(GaussParser, CutOutOfRange) {
  auto r = parseKnotCode("4 6 2", 6);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("out of range"), std::string::npos);
}
