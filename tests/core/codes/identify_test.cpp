#include "core/codes/identify.hpp"

#include <gtest/gtest.h>

#include <set>

#include "core/codes/builtin_knots.hpp"
#include "support/random_moves.hpp"
#include "test_support.hpp"

using namespace knot::core;

namespace {

Identification identified(const ResolvedKnot& k, const IdentifyOptions& o = {}) {
  auto id = identifyKnot(k, o);
  EXPECT_TRUE(id.ok()) << (id.ok() ? "" : id.error().message);
  return id.ok() ? id.value() : Identification();
}

Identification identified(const std::string& knot, std::size_t cut = 0) {
  auto r = resolveKnot(knot, cut);
  EXPECT_TRUE(r.ok()) << knot << ": " << (r.ok() ? "" : r.error().message);
  return r.ok() ? identified(r.value()) : Identification();
}

Identification identifiedCode(const SignedCode& c, bool signsKnown, const IdentifyOptions& o = {}) {
  auto id = identifyCode(c, signsKnown, o);
  EXPECT_TRUE(id.ok()) << (id.ok() ? "" : id.error().message);
  return id.ok() ? id.value() : Identification();
}

// True if the table's invariants tell the knot from its mirror image.
bool chiralByInvariants(const TableKnot& k) { return k.jones != k.jones.mirrored() || k.signature != 0; }

// The same passes without their signs: a classical code, through its own embedding.
SignedCode classical(const SignedCode& c) {
  auto open = GaussCode::fromPasses(c.passes);
  EXPECT_TRUE(open.ok());
  return signedCodeOfOpen(open.value()).value();
}

std::vector<std::size_t> cuts(int crossings) {
  const std::size_t m = 2 * static_cast<std::size_t>(crossings);
  return {0, 1, m / 3, m / 2, m - 1};
}

}  // namespace

// Every table knot, from its PD code at several cut points: named, the diagram matched,
// the chirality the table's; its mirror image named m…; its Gauss and DT codes named with
// the chirality undetermined.
TEST(Identify, EveryTableKnotAtSeveralCuts) {
  const auto table = knot::test::sharedKnotTable();
  if (table.empty()) GTEST_SKIP() << "shared knot table absent";
  for (const auto& row : table) {
    const std::string name = row.at("name");
    const TableKnot* k = findBuiltinKnot(name);
    ASSERT_NE(k, nullptr) << name;
    for (std::size_t cut : cuts(k->crossings)) {
      SCOPED_TRACE(name + " cut " + std::to_string(cut));
      const Identification pd = identified(row.at("pd_notation"), cut);
      EXPECT_EQ(pd.name, name);
      ASSERT_EQ(pd.factors.size(), 1u);
      EXPECT_TRUE(pd.factors[0].byDiagram);
      EXPECT_TRUE(pd.signsKnown);
      const Chirality c = pd.factors[0].chirality;
      EXPECT_TRUE(c == Chirality::Table || c == Chirality::Amphichiral) << chiralityName(c);
      const Identification gauss = identified(row.at("gauss_over_plus"), cut);
      EXPECT_EQ(gauss.name, name);
      EXPECT_FALSE(gauss.signsKnown);
      ASSERT_EQ(gauss.factors.size(), 1u);
      // Undetermined, unless the table's diagram is its own mirror image.
      EXPECT_EQ(gauss.factors[0].chirality,
                k->signedKey == k->mirrorKey ? Chirality::Amphichiral : Chirality::Undetermined);
    }
    const Identification dt = identified(row.at("dt_notation"));
    EXPECT_EQ(dt.name, name);
    // The mirror image, as a PD code with every crossing switched.
    const Identification m = identified(resolveKnot(k->pd.mirrored().toString()).value());
    ASSERT_EQ(m.factors.size(), 1u) << name;
    const std::string expected = m.factors[0].chirality == Chirality::Amphichiral ? name : "m" + name;
    EXPECT_EQ(m.name, expected);
  }
}

// The table knots whose invariants are those of `k` or of its mirror image (8_16 and
// 10_156 share the Jones and Alexander polynomials and the signature).
std::set<std::string> twins(const TableKnot& k) {
  std::set<std::string> out;
  for (const TableKnot& t : *builtinKnots())
    if (t.alexander == k.alexander && ((t.jones == k.jones && t.signature == k.signature) ||
                                       (t.jones == k.jones.mirrored() && t.signature == -k.signature)))
      out.insert(t.name);
  return out;
}

// The same after random kinks, pokes and III moves: the diagram may differ from the
// table's, and the invariants then decide; with crossing signs, the chirality wherever they
// fix it. Where another table knot has the same invariants and the diagram did not
// simplify below its crossing number, both are candidates.
TEST(Identify, TableKnotsAfterRandomKinksAndPokes) {
  const auto& knots = builtinKnots();
  ASSERT_TRUE(knots.ok());
  int byInvariants = 0, named = 0, total = 0;
  for (const TableKnot& k : *knots) {
    const std::set<std::string> same = twins(k);
    for (std::uint64_t seed : {11u, 12u}) {
      SCOPED_TRACE(k.name + " seed " + std::to_string(seed));
      const SignedCode big =
          knot::test::addRandomMoves(k.code, 3, 3, seed * 1000 + k.crossings, seed == 12 ? 2 : 0);
      const Identification id = identifiedCode(big, true);
      ASSERT_EQ(id.factors.size(), 1u);
      const FactorIdentification& f = id.factors[0];
      ++total;
      byInvariants += !f.byDiagram;
      ASSERT_NE(std::find(f.candidates.begin(), f.candidates.end(), k.name), f.candidates.end());
      for (const std::string& c : f.candidates) EXPECT_TRUE(same.count(c)) << c;
      // Without the signs: the same candidates, chirality undetermined.
      const Identification plain = identifiedCode(classical(big), false);
      ASSERT_EQ(plain.factors.size(), 1u);
      EXPECT_EQ(plain.factors[0].candidates, f.candidates);
      if (f.candidates.size() > 1) continue;
      ++named;
      if (plain.factors[0].chirality != Chirality::Undetermined) {
        EXPECT_EQ(plain.factors[0].chirality, Chirality::Amphichiral);
        EXPECT_EQ(k.signedKey, k.mirrorKey);
        EXPECT_TRUE(plain.factors[0].byDiagram);
      }
      if (chiralByInvariants(k)) {
        EXPECT_EQ(id.name, k.name);
        EXPECT_EQ(f.chirality, Chirality::Table);
        const Identification mirror = identifiedCode(mirrored(big), true);
        EXPECT_EQ(mirror.name, "m" + k.name);
        EXPECT_EQ(mirror.factors[0].chirality, Chirality::Mirror);
      } else {
        EXPECT_NE(f.chirality, Chirality::Mirror);
      }
    }
  }
  EXPECT_GT(byInvariants, 0);          // the III moves hide some diagrams: the invariants named those
  EXPECT_GT(named, total * 95 / 100);  // and all but a few twins are named outright
}

TEST(Identify, RandomKinkedCodesAreTheUnknot) {
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const SignedCode u = knot::test::addRandomMoves(SignedCode{}, 1 + seed % 3, seed % 6, seed);
    const Identification id = identifiedCode(classical(u), false);
    EXPECT_TRUE(id.unknot) << u.toString();
    EXPECT_EQ(id.name, "unknot");
  }
  // The paper's shoelace (Fig. 2a) is an unknot.
  const Identification shoelace = identified("shoelace");
  EXPECT_TRUE(shoelace.unknot);
  EXPECT_GT(shoelace.simplified.moves(), 0);
}

TEST(Identify, CompositesAreNamedFactorByFactor) {
  const Identification granny = identified("granny"), square = identified("square");
  EXPECT_EQ(granny.name, "3_1#3_1");
  EXPECT_EQ(square.name, "3_1#m3_1");
  ASSERT_EQ(granny.units.size(), 2u);
  EXPECT_EQ(granny.unitNames, (std::vector<std::string>{"3_1", "3_1"}));
  // The classical code of both: two trefoils, each of undetermined chirality.
  const Identification code = identified("1+ 2- 3+ 1- 2+ 3- 4+ 5- 6+ 4- 5+ 6-");
  EXPECT_EQ(code.name, "3_1#3_1");
  EXPECT_EQ(code.factors.size(), 2u);
  // A sum cut inside a summand is one knot unit; its closure still splits.
  const ResolvedKnot sum = resolveKnot("3_1#4_1#8_19", 4).value();
  EXPECT_EQ(sum.code.open.knotUnits().size(), 1u);
  const Identification inside = identified(sum);
  std::multiset<std::string> names;
  for (const FactorIdentification& f : inside.factors) names.insert(f.name());
  EXPECT_EQ(names, (std::multiset<std::string>{"3_1", "4_1", "8_19"}));
  EXPECT_TRUE(inside.units.empty());
  // The invariants of the sum: the polynomials multiply, the signatures add.
  EXPECT_EQ(*inside.invariants.signature, -2 + 0 - 6);
  EXPECT_EQ(*inside.invariants.determinant, 3 * 5 * 3);
}

// Where the invariants computed do not separate knots, the candidates are listed.
TEST(Identify, CandidatesWhenTheInvariantsDoNotSeparate) {
  // 6_1 and 9_46 share Δ and σ; without the Jones polynomial, a 9-crossing diagram of
  // 6_1 that is not the table's is either.
  const TableKnot* k = findBuiltinKnot("6_1");
  ASSERT_NE(k, nullptr);
  IdentifyOptions o;
  o.invariants.jones = InvariantMode::Skip;
  o.simplify.moveIII = false;
  SignedCode c;
  for (std::uint64_t seed = 1; seed < 200 && c.empty(); ++seed) {
    // A poke over two edges of a face that simplification undoes only with a III move.
    SignedCode big = knot::test::addRandomMoves(k->code, 0, 2, seed, 3);
    if (simplify(big, o.simplify).code.crossingCount() >= 9) c = big;
  }
  ASSERT_FALSE(c.empty()) << "no seed left a diagram of 9 or more crossings";
  const Identification id = identifiedCode(c, true, o);
  ASSERT_EQ(id.factors.size(), 1u);
  const std::vector<std::string>& cand = id.factors[0].candidates;
  EXPECT_NE(std::find(cand.begin(), cand.end(), "6_1"), cand.end());
  EXPECT_NE(std::find(cand.begin(), cand.end(), "9_46"), cand.end());
  EXPECT_EQ(id.name, "");
  EXPECT_NE(id.factors[0].note.find("do not tell these apart"), std::string::npos);
  // With the Jones polynomial they are told apart.
  o.invariants.jones = InvariantMode::Auto;
  EXPECT_EQ(identifiedCode(c, true, o).name, "6_1");
}

// A user table's knots are named when the built-in table has none: T(2, 11), 11 crossings.
TEST(Identify, UserTablesAfterTheBuiltInOne) {
  auto table =
      parseKnotTable("name,dt_notation\nT(2;11),12 14 16 18 20 22 2 4 6 8 10\nfig8,4 6 8 2\n", "mine.csv");
  ASSERT_TRUE(table.ok()) << table.error().message;
  IdentifyOptions o;
  o.table = &table.value();
  const ResolvedKnot t211 = resolveKnot("12 14 16 18 20 22 2 4 6 8 10", 5).value();
  auto id = identifyKnot(t211, o);
  ASSERT_TRUE(id.ok());
  EXPECT_EQ(id->name, "T(2;11)");
  EXPECT_EQ(id->factors[0].source, "mine.csv");
  EXPECT_TRUE(id->factors[0].byDiagram);
  // Without the table: no knot to 10 crossings has its invariants.
  auto none = identifyKnot(t211);
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(none->name, "");
  EXPECT_TRUE(none->factors[0].candidates.empty());
  // The figure-eight is the built-in table's 4_1, the same knot as the user's fig8: by
  // diagram, and by invariants (a diagram with pokes) the built-in name comes first.
  auto eight = identifyKnot(resolveKnot("4 6 8 2").value(), o);
  ASSERT_TRUE(eight.ok());
  EXPECT_EQ(eight->name, "4_1");
  IdentifyOptions noIII = o;
  noIII.simplify.moveIII = false;
  int byInvariants = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const SignedCode poked = knot::test::addRandomMoves(findBuiltinKnot("4_1")->code, 0, 2, seed, 3);
    auto id = identifyCode(poked, true, noIII);
    ASSERT_TRUE(id.ok());
    EXPECT_EQ(id->factors[0].candidates, std::vector<std::string>{"4_1"}) << seed;
    byInvariants += !id->factors[0].byDiagram;
  }
  EXPECT_GT(byInvariants, 0);
  // And the user table's T(2, 11) by invariants, after kinks and pokes.
  auto walk = signedCodeOfOpen(t211.code.open);
  ASSERT_TRUE(walk.ok());
  auto poked211 = identifyCode(knot::test::addRandomMoves(walk.value(), 2, 2, 9, 2), false, o);
  ASSERT_TRUE(poked211.ok());
  EXPECT_EQ(poked211->name, "T(2;11)");
}

TEST(Identify, CodesWithoutAPlanarDiagram) {
  auto id = identifyKnot(resolveKnot("1+ 2- 1- 2+").value());
  ASSERT_FALSE(id.ok());
  EXPECT_NE(id.error().message.find("no planar diagram"), std::string::npos);
  EXPECT_TRUE(id.error().userSide());
}
