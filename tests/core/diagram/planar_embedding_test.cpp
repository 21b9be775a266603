#include "core/diagram/planar_embedding.hpp"

#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "core/codes/gauss_parser.hpp"
#include "test_support.hpp"

using namespace knot::core;

namespace {

GaussCode code(const std::string& s) {
  auto r = parseGaussCode(s);
  EXPECT_TRUE(r.ok()) << s << ": " << (r.ok() ? "" : r.error().message);
  return r.ok() ? r.value() : GaussCode();
}

DiagramEmbedding embed(const std::string& s) {
  auto r = embedDiagram(code(s));
  EXPECT_TRUE(r.ok()) << s << ": " << (r.ok() ? "" : r.error().message);
  return r.ok() ? r.value() : DiagramEmbedding();
}

// Checks the map's invariants independently of how it was built: each rotation holds the
// four half-edges of its crossing with the strands alternating, cells partition the
// half-edges, there are k + 1 cells (Lemma 2), and the exterior cell holds both ends.
void expectConsistent(const DiagramEmbedding& e) {
  const int k = e.code.crossingCount();
  ASSERT_EQ(e.crossingCount(), k);
  ASSERT_EQ(e.sign.size(), static_cast<std::size_t>(k));
  for (int c = 0; c < k; ++c) {
    auto pos = e.code.positionsOf(c + 1);
    std::multiset<int> want{2 * int(pos[0]) + 1, 2 * int(pos[0]) + 2, 2 * int(pos[1]) + 1,
                            2 * int(pos[1]) + 2};
    const auto& r = e.rotation[c];
    EXPECT_EQ(std::multiset<int>(r.begin(), r.end()), want) << "crossing " << c + 1;
    // Opposite half-edges belong to the same pass: {2i+1, 2i+2}.
    EXPECT_EQ((r[0] - 1) / 2, (r[2] - 1) / 2) << "crossing " << c + 1;
    EXPECT_EQ((r[1] - 1) / 2, (r[3] - 1) / 2) << "crossing " << c + 1;
    EXPECT_TRUE(e.sign[c] == 1 || e.sign[c] == -1);
  }
  EXPECT_EQ(e.faces.size(), static_cast<std::size_t>(k + 1));  // Lemma 2
  std::vector<int> seen(4 * k + 2, 0);
  for (std::size_t f = 0; f < e.faces.size(); ++f) {
    const auto& face = e.faces[f];
    for (std::size_t q = 0; q < face.size(); ++q) {
      ++seen[face[q]];
      EXPECT_EQ(e.faceOf[face[q]], static_cast<int>(f));
      EXPECT_EQ(e.nextInFace(face[q]), face[(q + 1) % face.size()]);
    }
  }
  for (int h = 0; h < 4 * k + 2; ++h) EXPECT_EQ(seen[h], 1) << "half-edge " << h;
  EXPECT_EQ(e.faceOf[0], e.outerFace);
  EXPECT_EQ(e.faceOf[4 * k + 1], e.outerFace);
}

// Crossings (labels) on the boundary of a cell.
std::set<int> crossingsOn(const DiagramEmbedding& e, int face) {
  std::set<int> out;
  for (int h : e.faces[face])
    if (e.crossingAt(h) >= 0) out.insert(e.crossingAt(h) + 1);
  return out;
}

std::vector<int> parseSigns(const std::string& s) {
  std::istringstream in(s);
  std::vector<int> v;
  int x;
  while (in >> x) v.push_back(x);
  return v;
}

// Signs agree with `want` up to one global mirror.
bool signsMatchUpToMirror(const std::vector<int>& got, const std::vector<int>& want) {
  if (got.size() != want.size()) return false;
  bool same = true, opposite = true;
  for (std::size_t i = 0; i < got.size(); ++i) {
    same = same && got[i] == want[i];
    opposite = opposite && got[i] == -want[i];
  }
  return same || opposite;
}

void expectRejected(const std::string& s, const std::string& fragment) {
  auto r = embedDiagram(code(s));
  ASSERT_FALSE(r.ok()) << s << " was accepted";
  EXPECT_EQ(r.error().kind, ErrorKind::Input);
  EXPECT_EQ(r.error().message.rfind("no planar diagram: ", 0), 0u) << r.error().message;
  EXPECT_NE(r.error().message.find(fragment), std::string::npos) << r.error().message;
}

}  // namespace

TEST(PlanarEmbedding, Overhand) {
  DiagramEmbedding e = embed("1+ 2- 3+ 1- 2+ 3-");
  expectConsistent(e);
  EXPECT_EQ(e.faces.size(), 4u);
  // The trefoil's reduced diagram has all three crossings of one sign.
  EXPECT_EQ(e.sign[0], e.sign[1]);
  EXPECT_EQ(e.sign[1], e.sign[2]);
  // Every crossing of the overhand touches the exterior cell.
  EXPECT_EQ(crossingsOn(e, e.outerFace), (std::set<int>{1, 2, 3}));
}

TEST(PlanarEmbedding, FigureEightSigns) {
  DiagramEmbedding e = embed("1+ 2- 3+ 1- 4+ 3- 2+ 4-");
  expectConsistent(e);
  // Writhe 0: two positive and two negative crossings, 1 and 4 against 2 and 3.
  EXPECT_EQ(e.sign[0], e.sign[3]);
  EXPECT_EQ(e.sign[1], e.sign[2]);
  EXPECT_EQ(e.sign[0], -e.sign[1]);
}

TEST(PlanarEmbedding, DoubleCoinExteriorCrossings) {
  // The paper's worked example (§3.2): exterior crossings {1, 4, 5, 6, 7}.
  DiagramEmbedding e = embed("1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-");
  expectConsistent(e);
  EXPECT_EQ(e.faces.size(), 9u);
  EXPECT_EQ(crossingsOn(e, e.outerFace), (std::set<int>{1, 4, 5, 6, 7}));
}

TEST(PlanarEmbedding, HalfEdgeConventions) {
  DiagramEmbedding e = embed("1+ 2- 3+ 1- 2+ 3-");
  EXPECT_EQ(e.crossingAt(0), -1);
  EXPECT_EQ(e.crossingAt(13), -1);
  EXPECT_EQ(e.crossingAt(1), 0);   // arc 0 arrives at pass 0, crossing 1
  EXPECT_EQ(e.crossingAt(2), 0);   // arc 1 leaves pass 0
  EXPECT_EQ(e.crossingAt(12), 2);  // arc 6 leaves pass 5, crossing 3
  // A free end turns back onto itself.
  EXPECT_EQ(e.nextInFace(1), 0);
  EXPECT_EQ(e.nextInFace(12), 13);
}

TEST(PlanarEmbedding, Kinks) {
  for (const char* s : {"1+ 1-", "1- 1+", "1+ 1- 2+ 2-", "1+ 2- 3+ 1- 2+ 4+ 4- 3-", "1+ 1- 2+ 3- 4+ 2- 3+ 4-",
                        "1+ 2+ 2- 1-", "1+ 2- 3+ 1- 2+ 3- 4- 4+"}) {
    SCOPED_TRACE(s);
    DiagramEmbedding e = embed(s);
    expectConsistent(e);
  }
  // A single kink: a loop cell and the exterior.
  DiagramEmbedding e = embed("1+ 1-");
  ASSERT_EQ(e.faces.size(), 2u);
  const int loop = 1 - e.outerFace;
  ASSERT_EQ(e.faces[loop].size(), 1u);  // arc 1 alone bounds the loop, walked one way or the other
  EXPECT_EQ(e.faces[loop][0] / 2, 1);
}

TEST(PlanarEmbedding, Bigons) {
  // A Reidemeister II bigon (the string passes over a later part twice in a row, an
  // unknot), the same shadow with other over/under, and the overhand's bigons.
  for (const char* s : {"1+ 2+ 3+ 1- 2- 3-", "1- 2- 3+ 1+ 2+ 3-", "1+ 2- 3+ 1- 2+ 3-"}) {
    SCOPED_TRACE(s);
    auto r = embedDiagram(code(s));
    if (!r.ok()) {
      ADD_FAILURE() << r.error().message;
      continue;
    }
    expectConsistent(r.value());
    bool bigon = false;
    for (int f = 0; f < int(r->faces.size()); ++f)
      if (f != r->outerFace && r->faces[f].size() == 2) bigon = true;
    EXPECT_TRUE(bigon);
  }
}

TEST(PlanarEmbedding, GrannyComposite) {
  // Two overhand knot units joined by a bridge.
  GaussCode g = code("1+ 2- 3+ 1- 2+ 3- 4+ 5- 6+ 4- 5+ 6-");
  ASSERT_EQ(g.knotUnits().size(), 2u);
  auto r = embedDiagram(g);
  ASSERT_TRUE(r.ok()) << r.error().message;
  expectConsistent(r.value());
  EXPECT_EQ(r->faces.size(), 7u);
  // Each unit is alternating: one sign within a unit.
  EXPECT_EQ(r->sign[0], r->sign[1]);
  EXPECT_EQ(r->sign[0], r->sign[2]);
  EXPECT_EQ(r->sign[3], r->sign[4]);
  EXPECT_EQ(r->sign[3], r->sign[5]);
  // The bridge (arc 6) lies on the exterior cell on both sides.
  EXPECT_EQ(r->faceOf[12], r->outerFace);
  EXPECT_EQ(r->faceOf[13], r->outerFace);
}

TEST(PlanarEmbedding, ThreeOverhandsAndFigureEightComposite) {
  for (const char* s : {"1+ 2- 3+ 1- 2+ 3- 4+ 5- 6+ 4- 5+ 6- 7+ 8- 9+ 7- 8+ 9-",
                        "1+ 2- 3+ 1- 4+ 3- 2+ 4- 5+ 5- 6+ 7- 8+ 6- 7+ 8-"}) {
    SCOPED_TRACE(s);
    expectConsistent(embed(s));
  }
}

TEST(PlanarEmbedding, NormalisesLabels) {
  DiagramEmbedding e = embed("7+ 3- 9+ 7- 3+ 9-");
  EXPECT_EQ(e.code.toString(), "1+ 2- 3+ 1- 2+ 3-");
}

TEST(PlanarEmbedding, EndTrappedInALoopIsRejected) {
  expectRejected("1+ 2- 1- 2+", "trapped");
  expectRejected("1+ 2- 1- 2+", "crossing 1");
  expectRejected("1+ 2- 3+ 4- 1- 2+ 5+ 3- 4+ 5-", "parity");
}

TEST(PlanarEmbedding, EvenButNonPlanarIsRejected) {
  // Every loop is crossed an even number of times, yet no planar curve has this code
  // (the closure's crossing graph contains a Kuratowski subgraph).
  expectRejected("1+ 2+ 3+ 4+ 5+ 3- 4- 1- 2- 5-", "Boyer–Myrvold");
}

TEST(PlanarEmbedding, EveryTableRowIsRealizableWithTheTableSigns) {
  auto rows = knot::test::sharedKnotTable();
  if (rows.empty()) GTEST_SKIP() << "shared knot table absent";
  int checked = 0;
  for (const auto& row : rows) {
    SCOPED_TRACE(row.at("name"));
    GaussCode g = code(row.at("open_string_gauss"));
    auto r = embedDiagram(g);
    ASSERT_TRUE(r.ok()) << r.error().message;
    expectConsistent(r.value());
    ASSERT_EQ(r->code, g);  // the table's codes are normalised
    EXPECT_TRUE(signsMatchUpToMirror(r->sign, parseSigns(row.at("crossing_signs"))))
        << "got signs differing from " << row.at("crossing_signs");
    ++checked;
  }
  EXPECT_GT(checked, 200);
}

TEST(PlanarEmbedding, EveryCutOfEveryTableRowIsRealizable) {
  auto rows = knot::test::sharedKnotTable();
  if (rows.empty()) GTEST_SKIP() << "shared knot table absent";
  for (const auto& row : rows) {
    SCOPED_TRACE(row.at("name"));
    GaussCode g = code(row.at("open_string_gauss"));
    ClosedGaussCode closed = g.closure();
    for (std::size_t cut = 0; cut < closed.size(); ++cut) {
      auto r = embedDiagram(closed.cut(cut));
      ASSERT_TRUE(r.ok()) << "cut " << cut << ": " << r.error().message;
      expectConsistent(r.value());
    }
  }
}
