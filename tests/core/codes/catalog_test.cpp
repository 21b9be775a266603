#include "core/codes/catalog.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/codes/jones.hpp"
#include "core/diagram/planar_embedding.hpp"
#include "test_support.hpp"

using namespace knot::core;

namespace {

LaurentPolynomial poly(const std::string& s) {
  auto p = parseLaurentPolynomial(s);
  EXPECT_TRUE(p.ok()) << s;
  return p.ok() ? p.value() : LaurentPolynomial();
}

const std::map<std::string, std::string>* tableRow(const std::vector<std::map<std::string, std::string>>& t,
                                                   const std::string& name) {
  for (const auto& r : t)
    if (r.at("name") == name) return &r;
  return nullptr;
}

}  // namespace

TEST(Catalog, HasTheKnotsThePaperNames) {
  for (const char* n : {"3_1", "4_1", "6_2", "7_1", "7_7", "8_2", "8_3", "8_4", "8_5", "8_10", "8_17", "8_18",
                        "9_1", "9_30", "9_31", "9_32", "5_1", "5_2", "6_1", "6_3", "7_2", "7_3", "7_4", "7_5",
                        "7_6", "double-coin-paper", "shoelace", "granny", "square"})
    EXPECT_NE(findCatalogEntry(n), nullptr) << n;
}

TEST(Catalog, AliasesResolve) {
  const std::vector<std::pair<const char*, const char*>> aliases = {
      {"overhand", "3_1"},  {"trefoil", "3_1"},     {"figure-eight", "4_1"},      {"stevedore", "6_1"},
      {"endless", "7_4"},   {"double-coin", "8_18"}, {"carrick-mat", "8_18"},     {"miller-institute", "6_2"},
      {"Figure-Eight", "4_1"}, {"reef", "square"}};
  for (auto [alias, name] : aliases) {
    const CatalogEntry* e = findCatalogEntry(alias);
    ASSERT_NE(e, nullptr) << alias;
    EXPECT_EQ(e->name, name) << alias;
    auto r = resolveKnot(alias);
    ASSERT_TRUE(r.ok()) << alias;
    EXPECT_EQ(r->name, name);
  }
}

TEST(Catalog, NamesAreUnique) {
  std::set<std::string> seen;
  for (const CatalogEntry& e : builtinCatalog()) {
    EXPECT_TRUE(seen.insert(e.name).second) << e.name;
    for (const auto& a : e.aliases) EXPECT_TRUE(seen.insert(a).second) << a;
  }
}

TEST(Catalog, UnknownNamesGiveAClearError) {
  auto r = resolveKnot("granny-knot");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            "unknown knot 'granny-knot': not a catalog name (see 'knotbench list') nor a code");
  EXPECT_EQ(r.error().kind, ErrorKind::Input);
  // A near miss gets a suggestion.
  r = resolveKnot("trefoill");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message,
            "unknown knot 'trefoill': not a catalog name (see 'knotbench list') nor a code; did you mean "
            "'trefoil'?");
  // Names whose lengths differ by more than two are never suggested; a long word (the
  // fuzzer's slow input) gets none, and one letter too many or too few still does.
  r = resolveKnot(std::string(3000, 'x'));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message.find("did you mean"), std::string::npos) << r.error().message;
  r = resolveKnot("overhandd");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("did you mean 'overhand'?"), std::string::npos) << r.error().message;
  r = resolveKnot("ovrhnd");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("did you mean 'overhand'?"), std::string::npos) << r.error().message;
  // A code with a mistake keeps the code's own error.
  r = resolveKnot("1+ 2- 1+ 2+");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "crossing 1 is passed over twice");
}

TEST(Catalog, EveryEntryParsesAndIsRealizable) {
  for (const CatalogEntry& e : builtinCatalog()) {
    SCOPED_TRACE(e.name);
    auto r = resolveKnot(e.name);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_TRUE(r->code.open.isNormalized());
    auto emb = embedDiagram(r->code.open);
    EXPECT_TRUE(emb.ok()) << (emb.ok() ? "" : emb.error().message);
    if (!e.pd.empty()) {
      ASSERT_TRUE(r->diagram.has_value());
      // The PD code is a diagram of the entry's classical code.
      auto walk = gaussCodeFromPD(*r->diagram);
      ASSERT_TRUE(walk.ok());
      EXPECT_EQ(walk->code.cut(0), r->code.open.closure().cut(0));
    }
  }
}

TEST(Catalog, TableKnotsMatchTheSharedTableByJones) {
  const auto table = knot::test::sharedKnotTable();
  if (table.empty()) GTEST_SKIP() << "shared knot table absent (../shared/data/knots_upto10.tsv)";
  int checked = 0;
  for (const CatalogEntry& e : builtinCatalog()) {
    const auto* row = tableRow(table, e.name);
    if (!row) continue;
    SCOPED_TRACE(e.name);
    auto r = resolveKnot(e.name);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(std::to_string(r->code.open.crossingCount()), row->at("crossings"));
    auto v = knotJones(r.value());
    ASSERT_TRUE(v.ok()) << v.error().message;
    // The entry carries the crossing signs of the table's chirality: exactly its polynomial.
    const LaurentPolynomial expected = poly(row->at("jones_polynomial_knotinfo"));
    EXPECT_TRUE(v->exact);
    EXPECT_EQ(v->polynomial, expected) << "catalog " << v->polynomial.toString() << " vs table " << expected.toString();
    ++checked;
  }
  EXPECT_EQ(checked, 25);
}

TEST(Catalog, PaperCodes) {
  const auto table = knot::test::sharedKnotTable();
  // The shoelace of Fig. 2a is an unknot.
  auto shoelace = resolveKnot("shoelace");
  ASSERT_TRUE(shoelace.ok());
  EXPECT_EQ(shoelace->code.open.crossingCount(), 7);
  auto vs = knotJones(shoelace.value());
  ASSERT_TRUE(vs.ok()) << vs.error().message;
  EXPECT_EQ(vs->polynomial, LaurentPolynomial::constant(1));
  // The double-coin code of §3.2 closes to the Carrick mat, 8_18.
  auto dc = resolveKnot("double-coin-paper");
  ASSERT_TRUE(dc.ok());
  EXPECT_EQ(dc->code.open.toString(), "1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-");
  auto vd = knotJones(dc.value());
  ASSERT_TRUE(vd.ok()) << vd.error().message;
  auto v818 = knotJones(resolveKnot("8_18").value());
  ASSERT_TRUE(v818.ok());
  EXPECT_TRUE(jonesUpToMirror(vd->polynomial, v818->polynomial));
  if (const auto* row = tableRow(table, "8_18")) {
    EXPECT_TRUE(jonesUpToMirror(vd->polynomial, poly(row->at("jones_polynomial_knotinfo"))));
  }
}

TEST(Catalog, GrannyAndSquare) {
  auto g = resolveKnot("granny"), s = resolveKnot("square");
  ASSERT_TRUE(g.ok() && s.ok());
  // The same classical code, with a note saying so...
  EXPECT_EQ(g->code.open, s->code.open);
  EXPECT_NE(g->entry->note.find("cannot tell the granny and square knots apart"), std::string::npos);
  EXPECT_EQ(g->entry->note, s->entry->note);
  // ...told apart by their PD codes.
  const LaurentPolynomial j = poly("t+ t^3-t^4");
  auto vg = knotJones(g.value()), vs = knotJones(s.value());
  ASSERT_TRUE(vg.ok() && vs.ok());
  EXPECT_TRUE(vg->exact);
  EXPECT_EQ(vg->polynomial, j * j);
  EXPECT_EQ(vs->polynomial, j * j.mirrored());
  // Through the classical code alone the Jones polynomial is one of the two.
  auto viaCode = jonesPolynomial(g->code.open);
  ASSERT_TRUE(viaCode.ok());
  EXPECT_TRUE(jonesUpToMirror(viaCode.value(), j * j) || viaCode.value() == j * j.mirrored());
}

TEST(Catalog, PdCodesResolveAsLiterals) {
  auto r = resolveKnot("[[1,5,2,4],[3,1,4,6],[5,3,6,2]]");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->code.format, CodeFormat::PD);
  EXPECT_TRUE(r->name.empty());
  ASSERT_TRUE(r->diagram.has_value());
  auto v = knotJones(r.value());
  ASSERT_TRUE(v.ok());
  EXPECT_TRUE(v->exact);
  EXPECT_EQ(v->polynomial, poly("t+ t^3-t^4"));
  EXPECT_EQ(resolveKnot("[[1,5,2,4],[3,1,4,6],[5,3,6,2]]", 1)->code.open.toString(), "1+ 2- 3+ 1- 2+ 3-");
  EXPECT_FALSE(resolveKnot("[[1,5,2,4],[3,1,4,6],[5,3,6,2]]", 6).ok());
  EXPECT_FALSE(resolveKnot("[[1,5,2,4],[3,1,4,6]]").ok());
}

TEST(Catalog, EveryTableKnotResolvesByName) {
  const auto table = knot::test::sharedKnotTable();
  if (table.empty()) GTEST_SKIP() << "shared knot table absent";
  for (const auto& row : table) {
    const std::string name = row.at("name");
    SCOPED_TRACE(name);
    auto r = resolveKnot(name);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->name, name);
    ASSERT_TRUE(r->diagram.has_value());
    EXPECT_EQ(std::to_string(r->code.open.crossingCount()), row.at("crossings"));
    auto v = knotJones(r.value());
    ASSERT_TRUE(v.ok());
    EXPECT_TRUE(v->exact);
    EXPECT_EQ(v->polynomial, poly(row.at("jones_polynomial_knotinfo")));
    if (!findCatalogEntry(name)) {
      // Not one of the catalog's own codes: the table's PD code, cut where asked.
      EXPECT_EQ(r->code.format, CodeFormat::PD);
      EXPECT_EQ(r->diagram->toString(), row.at("pd_notation"));
      EXPECT_EQ(r->code.open.toString(), row.at("open_string_gauss"));
      EXPECT_EQ(resolveKnot(name, 3)->code.open, r->code.closed->cut(3));
    }
  }
}

TEST(Catalog, MirrorNamesReverseEverySign) {
  for (const char* name : {"3_1", "8_19", "10_165", "overhand"}) {
    SCOPED_TRACE(name);
    auto k = resolveKnot(name), m = resolveKnot(std::string("m") + name);
    ASSERT_TRUE(k.ok() && m.ok());
    EXPECT_EQ(m->name, "m" + k->name);
    EXPECT_EQ(m->code.open, k->code.open);  // the same classical code
    auto vk = knotJones(k.value()), vm = knotJones(m.value());
    ASSERT_TRUE(vk.ok() && vm.ok());
    EXPECT_EQ(vm->polynomial, vk->polynomial.mirrored());
  }
  // Only names with crossing signs have a mirror name; "mshoelace" is nothing.
  EXPECT_FALSE(resolveKnot("mshoelace").ok());
}

TEST(Catalog, ConnectedSumsOfNames) {
  const LaurentPolynomial j = poly("t+ t^3-t^4");
  auto granny = resolveKnot("3_1#3_1"), square = resolveKnot("3_1 # m3_1");
  ASSERT_TRUE(granny.ok()) << granny.error().message;
  ASSERT_TRUE(square.ok()) << square.error().message;
  EXPECT_EQ(granny->name, "3_1#3_1");
  EXPECT_EQ(square->name, "3_1#m3_1");
  EXPECT_EQ(granny->code.open.crossingCount(), 6);
  EXPECT_EQ(granny->code.open.knotUnits().size(), 2u);
  EXPECT_EQ(knotJones(granny.value())->polynomial, j * j);
  EXPECT_EQ(knotJones(square.value())->polynomial, j * j.mirrored());
  auto sum = resolveKnot("overhand#figure-eight#8_19", 5);
  ASSERT_TRUE(sum.ok());
  EXPECT_EQ(sum->name, "3_1#4_1#8_19");
  EXPECT_EQ(sum->code.open.crossingCount(), 15);
  EXPECT_EQ(knotJones(sum.value())->polynomial,
            j * poly("t^(-2)-t^(-1)+ 1-t+ t^2") * knotJones(resolveKnot("8_19").value())->polynomial);
  // A factor without crossing signs makes a classical sum.
  auto classical = resolveKnot("shoelace#3_1");
  ASSERT_TRUE(classical.ok());
  EXPECT_FALSE(classical->diagram.has_value());
  EXPECT_EQ(classical->code.open.crossingCount(), 10);
  // A misspelt factor is named, with a suggestion.
  auto bad = resolveKnot("3_1#8_199");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message,
            "unknown knot '8_199' in the connected sum '3_1#8_199': not a catalog name (see 'knotbench list'); did "
            "you mean '8_19'?");
  EXPECT_FALSE(resolveKnot("3_1#").ok());
  // Table names are suggested too.
  auto near = resolveKnot("10-165");
  ASSERT_FALSE(near.ok());
  EXPECT_NE(near.error().message.find("did you mean '10_165'?"), std::string::npos) << near.error().message;
}
