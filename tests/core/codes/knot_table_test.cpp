#include "core/codes/knot_table.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/codes/jones.hpp"
#include "test_support.hpp"

using namespace knot::core;

namespace {

std::string errorOf(const std::string& text, const KnotTableOptions& o = {}) {
  auto t = parseKnotTable(text, "mine.csv", o);
  return t.ok() ? std::string("parsed") : t.error().message;
}

std::string sharedTablePath() {
  const std::string d = knot::test::sharedDataDir();
  return d.empty() ? std::string() : d + "/knots_upto10.tsv";
}

}  // namespace

TEST(KnotTable, ReadsCsvWithQuotedAndBracketedCells) {
  const std::string csv =
      "name,dt_notation,gauss_notation,comment\n"
      "trefoil,\"[4, 6, 2]\",\"{1, -2, 3, -1, 2, -3}\",\"a \"\"quoted\"\" note, with a comma\"\n"
      "eight,[4, 6, 8, 2],{-1, 2, -3, 1, -4, 3, -2, 4},plain\n";
  auto t = parseKnotTable(csv, "mine.csv");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->columns, (std::vector<std::string>{"name", "dt_notation", "gauss_notation", "comment"}));
  // gauss_notation comes before dt_notation in the default preference.
  EXPECT_EQ(t->codeColumn, "gauss_notation");
  EXPECT_EQ(t->kind, TableCodeKind::Gauss);
  ASSERT_EQ(t->rows.size(), 2u);
  EXPECT_EQ(t->rows[0].name, "trefoil");
  EXPECT_EQ(t->rows[0].line, 2u);
  EXPECT_EQ(t->rows[0].code.open.toString(), "1+ 2- 3+ 1- 2+ 3-");
  EXPECT_EQ(t->rows[0].cells.at("comment"), "a \"quoted\" note, with a comma");
  EXPECT_EQ(t->rows[1].cells.at("dt_notation"), "[4, 6, 8, 2]");
  EXPECT_EQ(t->rows[1].code.open.toString(), "1- 2+ 3- 1+ 4- 3+ 2- 4+");
  EXPECT_FALSE(t->rows[1].diagram.has_value());
  ASSERT_NE(t->find("eight"), nullptr);
  EXPECT_EQ(t->find("eight")->line, 3u);
  EXPECT_EQ(t->find("nine"), nullptr);

  // The same table read through its DT column.
  KnotTableOptions dt;
  dt.column = "dt_notation";
  auto d = parseKnotTable(csv, "mine.csv", dt);
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(d->kind, TableCodeKind::DT);
  EXPECT_EQ(d->rows[1].code.open.toString(), "1+ 2- 3+ 1- 4+ 3- 2+ 4-");
  EXPECT_EQ(d->rows[1].code.format, CodeFormat::DT);
}

TEST(KnotTable, ReadsTsvWithPdCodes) {
  const std::string tsv =
      "name\tpd_notation\r\n"
      "\r\n"
      "3_1\t[[1,5,2,4],[3,1,4,6],[5,3,6,2]]\r\n";
  auto t = parseKnotTable(tsv, "mine.tsv");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->kind, TableCodeKind::PD);
  ASSERT_EQ(t->rows.size(), 1u);
  EXPECT_EQ(t->rows[0].line, 3u);
  ASSERT_TRUE(t->rows[0].diagram.has_value());
  EXPECT_EQ(t->rows[0].diagram->writhe(), 3);
  EXPECT_EQ(t->rows[0].code.format, CodeFormat::PD);
  EXPECT_EQ(t->rows[0].code.closed->toString(), "-1 2 -3 1 -2 3");
}

TEST(KnotTable, ColumnKinds) {
  EXPECT_EQ(codeKindOfColumn("pd_notation"), TableCodeKind::PD);
  EXPECT_EQ(codeKindOfColumn("dt_notation"), TableCodeKind::DT);
  EXPECT_EQ(codeKindOfColumn("gauss_notation"), TableCodeKind::Gauss);
  EXPECT_EQ(codeKindOfColumn("open_string_gauss"), TableCodeKind::Gauss);
}

TEST(KnotTable, GaussColumnWithEvenLabelsIsNotReadAsDT) {
  auto t = parseKnotTable("name,gauss_notation\nk,\"{2, -4, 6, -2, 4, -6}\"\n", "mine.csv");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->rows[0].code.format, CodeFormat::Signed);
  EXPECT_EQ(t->rows[0].code.open.toString(), "1+ 2- 3+ 1- 2+ 3-");
}

TEST(KnotTable, ErrorsNameLineAndColumn) {
  EXPECT_EQ(errorOf("knot,dt_notation\na,4 6 2\n"),
            "mine.csv:1:1: no 'name' column (the header has: knot, dt_notation)");
  EXPECT_EQ(errorOf("name,comment\na,x\n"),
            "mine.csv:1:1: no code column: expected one of pd_notation, gauss_notation, dt_notation "
            "(the header has: name, comment)");
  KnotTableOptions o;
  o.column = "braid";
  EXPECT_EQ(errorOf("name,dt_notation\na,4 6 2\n", o),
            "mine.csv:1:1: no column 'braid' (the header has: name, dt_notation)");
  EXPECT_EQ(errorOf("name,dt_notation\na,4 6 2,extra\n"), "mine.csv:2:9: the row has 3 cells, the header 2");
  EXPECT_EQ(errorOf("name,dt_notation,x\na,4 6 2\n"), "mine.csv:2:3: the row has 2 cells, the header 3");
  // The repeated DT entry 6 is at column 8 of line 3 (the quote is at column 3).
  EXPECT_EQ(errorOf("name,dt_notation\na,4 6 2\nb,\"4 6 6\"\n"),
            "mine.csv:3:8: column 'dt_notation' of 'b': DT entry 6 repeats: not a permutation of the even "
            "numbers 2..6");
  EXPECT_EQ(errorOf("name,dt_notation\na,  4 6 x\n"),
            "mine.csv:2:9: column 'dt_notation' of 'a': unknown token 'x': expected a pass such as 3+, 3^-, O3, "
            "U3 or -3");
  EXPECT_EQ(errorOf("name,pd_notation\na,\"[[1,5,2,4],[3,1,4]]\"\n"),
            "mine.csv:2:15: column 'pd_notation' of 'a': a crossing lists 4 edge labels, this one has 3");
  EXPECT_EQ(errorOf("name,dt_notation\na,\"4 6 2\n"), "mine.csv:2:3: quoted cell not closed");
  EXPECT_EQ(errorOf("name,dt_notation\na,\"4 6 2\" x\n"), "mine.csv:2:11: text after a quoted cell");
  EXPECT_EQ(errorOf("name,dt_notation\na,4 6 2\na,4 6 8 2\n"), "mine.csv:3:1: name 'a' already used on line 2");
  EXPECT_EQ(errorOf("name,dt_notation\n,4 6 2\n"), "mine.csv:2:1: empty name");
  EXPECT_EQ(errorOf(""), "mine.csv:1:1: empty table: expected a header line with a 'name' column");
}

TEST(KnotTable, AMissingFileIsAnInputError) {
  auto t = loadKnotTable(knot::test::tempDir("table") + "/absent.csv");
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().kind, ErrorKind::Input);
  EXPECT_EQ(t.error().message.rfind("the knot table: cannot read '", 0), 0u) << t.error().message;
}

TEST(KnotTable, LoadsAFileFromDisk) {
  const std::string path = knot::test::tempDir("table") + "/two.csv";
  std::ofstream(path) << "name,dt_notation\n3_1,\"[4, 6, 2]\"\n4_1,\"[4, 6, 8, 2]\"\n";
  auto t = loadKnotTable(path);
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->source, path);
  ASSERT_EQ(t->rows.size(), 2u);
  EXPECT_EQ(t->rows[1].code.open.crossingCount(), 4);
}

TEST(KnotTable, SharedTableThroughPdCodesHasKnotInfosJonesPolynomials) {
  const std::string path = sharedTablePath();
  if (path.empty()) GTEST_SKIP() << "shared knot table absent (../shared/data/knots_upto10.tsv)";
  auto t = loadKnotTable(path);
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->codeColumn, "pd_notation");
  ASSERT_EQ(t->rows.size(), 249u);
  for (const KnotTableRow& row : t->rows) {
    SCOPED_TRACE(row.name);
    ASSERT_TRUE(row.diagram.has_value());
    EXPECT_EQ(std::to_string(row.code.open.crossingCount()), row.cells.at("crossings"));
    auto v = jonesPolynomial(*row.diagram);
    ASSERT_TRUE(v.ok()) << v.error().message;
    auto expected = parseLaurentPolynomial(row.cells.at("jones_polynomial_knotinfo"));
    ASSERT_TRUE(expected.ok()) << expected.error().message;
    // PD codes fix chirality: the polynomial matches exactly.
    EXPECT_EQ(v.value(), expected.value());
    EXPECT_EQ(parseLaurentPolynomial(v->toString()).value(), v.value());
  }
}

TEST(KnotTable, SharedTableThroughDtAndGaussColumnsUpToMirror) {
  const std::string path = sharedTablePath();
  if (path.empty()) GTEST_SKIP() << "shared knot table absent (../shared/data/knots_upto10.tsv)";
  for (const char* column : {"dt_notation", "gauss_over_plus", "open_string_gauss"}) {
    SCOPED_TRACE(column);
    KnotTableOptions o;
    o.column = column;
    auto t = loadKnotTable(path, o);
    ASSERT_TRUE(t.ok()) << t.error().message;
    ASSERT_EQ(t->rows.size(), 249u);
    for (const KnotTableRow& row : t->rows) {
      SCOPED_TRACE(row.name);
      EXPECT_FALSE(row.diagram.has_value());
      EXPECT_EQ(std::to_string(row.code.open.crossingCount()), row.cells.at("crossings"));
      // Gauss and DT codes fix the knot only up to mirror image.
      auto v = jonesPolynomial(row.code.open);
      ASSERT_TRUE(v.ok()) << v.error().message;
      auto expected = parseLaurentPolynomial(row.cells.at("jones_polynomial_knotinfo"));
      ASSERT_TRUE(expected.ok());
      EXPECT_TRUE(jonesUpToMirror(v.value(), expected.value())) << v->toString();
    }
  }
}
