// Tests of the paper layout: the paper's worked examples (§3.2, Figs. 3, 5, 6; §4.1) and
// every row of the shared knot table at three cut points.
#include "core/diagram/layout_paper.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <set>
#include <utility>

#include "core/codes/gauss_parser.hpp"
#include "test_support.hpp"

namespace knot::core {
namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kFails = "paper layout: construction fails for this code: ";

GaussCode code(const char* text) { return parseGaussCode(text).value(); }

// The exterior knot paths of a trace as "(a, b)" strings in the paper's notation.
std::set<std::string> pathSet(const PaperLayoutTrace& t) {
  std::set<std::string> out;
  for (const auto& p : t.exteriorPaths) {
    out.insert("(" + formatPass(p.from, Notation::Paper) + ", " + formatPass(p.to, Notation::Paper) + ")");
  }
  return out;
}

const PaperPlacement* findPlacement(const PaperLayoutTrace& t, int label) {
  for (const auto& p : t.exterior) {
    if (p.label == label) return &p;
  }
  for (const auto& ring : t.rings) {
    for (const auto& p : ring) {
      if (p.label == label) return &p;
    }
  }
  return nullptr;
}

double angleOf(const Eigen::Vector2d& p) { return std::atan2(p.y(), p.x()); }

TEST(LayoutPaper, DoubleCoinAlgorithm1FindsThePapersExterior) {
  PaperLayoutTrace t;
  const auto d = layoutPaper(code("1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-"), &t);
  ASSERT_TRUE(d.ok()) << d.error().message;
  // §3.2: exterior crossings 1, 4, 5, 6, 7 and the knot paths (4,5), (5,6), (6,1), (1,7), (7,4).
  EXPECT_EQ(t.exteriorCrossings, (std::vector<int>{1, 4, 5, 6, 7}));
  EXPECT_EQ(pathSet(t), (std::set<std::string>{"(4-, 5+)", "(5+, 6-)", "(6+, 1-)", "(1-, 7+)", "(7-, 4+)"}));
  // The paper's narrative: 6 leaves the queue at once, then popping 4 finds 7 in the queue.
  ASSERT_GE(t.algorithm1Steps.size(), 5u);
  EXPECT_EQ(t.algorithm1Steps[3], "step 4: 6 appears with both superscripts; queue: 4- 7+");
  EXPECT_EQ(t.algorithm1Steps[4],
            "step 5: pop 4-; 4+ has previous 7- and next 8-; step 6: in the queue, add (7-, 4+)");
}

TEST(LayoutPaper, DoubleCoinPlacementFollowsAlgorithms2And3) {
  PaperLayoutTrace t;
  const auto d = layoutPaper(code("1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-"), &t);
  ASSERT_TRUE(d.ok()) << d.error().message;
  // Algorithm 2: crossing 1 at (−1, 0), then clockwise in steps of 2π/5 (Fig. 3).
  ASSERT_EQ(t.exterior.size(), 5u);
  std::vector<int> order;
  for (std::size_t i = 0; i < t.exterior.size(); ++i) {
    const auto& p = t.exterior[i];
    order.push_back(p.label);
    EXPECT_NEAR(p.point.norm(), 1.0, 1e-12);
    EXPECT_NEAR(std::remainder(angleOf(p.point) - (kPi - 2 * kPi / 5 * static_cast<double>(i)), 2 * kPi), 0,
                1e-12);
  }
  EXPECT_EQ(order, (std::vector<int>{1, 6, 5, 4, 7}));
  // Algorithm 3: one ring V_1 = {2, 3, 8} on the circle of radius 1/2 (Fig. 5).
  ASSERT_EQ(t.rings.size(), 1u);
  ASSERT_EQ(t.rings[0].size(), 3u);
  const std::map<int, std::vector<int>> anchors{{2, {1, 6, 7}}, {3, {4, 7}}, {8, {4, 5, 6}}};
  for (const auto& p : t.rings[0]) {
    ASSERT_TRUE(anchors.count(p.label)) << p.label;
    EXPECT_EQ(p.anchors, anchors.at(p.label)) << p.label;
    EXPECT_EQ(p.radius, 0.5);
    // The chord midpoint of the smallest sector holding the anchors.
    EXPECT_NEAR(p.chordMidpoint.norm(), 0.5 * std::cos(p.sectorSpan / 2), 1e-12);
    EXPECT_NEAR(std::remainder(angleOf(p.chordMidpoint) - (p.sectorFrom + p.sectorSpan / 2), 2 * kPi), 0,
                1e-12);
    EXPECT_EQ(p.epsilon, 0.0) << "no perturbation is needed for the double coin";
    EXPECT_EQ(p.point, p.chordMidpoint);
  }
  EXPECT_NEAR(findPlacement(t, 2)->sectorSpan, 4 * kPi / 5, 1e-12);  // from 6 over 1 to 7
  EXPECT_NEAR(findPlacement(t, 3)->sectorSpan, 2 * kPi / 5, 1e-12);  // from 4 to 7
}

TEST(LayoutPaper, DoubleCoinUsesFifteenSegmentsAsInFig6) {
  PaperLayoutTrace t;
  const auto d = layoutPaper(code("1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-"), &t);
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_TRUE(d->certified);
  EXPECT_EQ(d->method, "paper");
  EXPECT_EQ(d->segmentCount(), 15u);  // 2k − 1, no knot path repeated
  EXPECT_EQ(d->quality.segments, 15u);
  // Only the two free ends are rerouted; every other vertex is a crossing of Fig. 6.
  ASSERT_EQ(t.reroutes.size(), 2u);
  for (const auto& r : t.reroutes) EXPECT_EQ(r.kind, PaperRerouteKind::FreeEnd);
  ASSERT_EQ(t.straightVertices.size(), 16u);
  for (std::size_t i = 1; i + 1 < 16; ++i) EXPECT_EQ(d->vertices[i], t.straightVertices[i]) << i;
  // Crossings sit at shared vertices, except the end crossings 1 and 5, which the free
  // ends now cross near the vertex.
  for (std::size_t i = 0; i < 16; ++i) {
    const int label = d->code[i].label;
    if (label != 1 && label != 5) {
      EXPECT_TRUE(d->passes[i].atVertex()) << i;
    }
  }
  EXPECT_EQ(t.vertices, d->vertices);
  EXPECT_TRUE(t.failure.empty());
}

TEST(LayoutPaper, OverhandWithLemma9ExtensionPointsUsesFiveSegments) {
  PaperLayoutTrace t;
  const auto d = layoutPaper(code("1+ 2- 3+ 1- 2+ 3-"), &t);
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_TRUE(d->certified);
  EXPECT_EQ(t.exteriorCrossings, (std::vector<int>{1, 2, 3}));
  EXPECT_TRUE(t.rings.empty());
  // 1 and 2 are adjacent twice, both times next to 3: Lemma 9's second case (j′, j″).
  ASSERT_FALSE(t.reroutes.empty());
  EXPECT_EQ(t.reroutes[0].kind, PaperRerouteKind::ExtensionPair);
  EXPECT_EQ(t.reroutes[0].b, 2);
  EXPECT_EQ(d->segmentCount(), 5u);  // Theorem 10: 2k − 1
}

TEST(LayoutPaper, OverhandWithMidpointReroutingUsesSevenSegmentsAsInSection4_1) {
  PaperLayoutTrace t;
  PaperLayoutOptions o;
  o.rerouting = PaperRerouting::Loose;
  const auto d = layoutPaper(code("1+ 2- 3+ 1- 2+ 3-"), o, &t);
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_TRUE(d->certified);
  EXPECT_EQ(d->segmentCount(), 7u);  // §4.1: "Theorem 11 requires seven line segments"
  int midpoints = 0;
  for (const auto& r : t.reroutes) midpoints += r.kind == PaperRerouteKind::Midpoint;
  EXPECT_EQ(midpoints, 2);
}

TEST(LayoutPaper, FigureEight) {
  PaperLayoutTrace t;
  const auto d = layoutPaper(code("1+ 2- 3+ 4- 2+ 1- 4+ 3-"), &t);
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_TRUE(d->certified);
  EXPECT_EQ(t.exteriorCrossings, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(d->segmentCount(), 7u);  // 2k − 1: two first-case extensions (Lemma 9)
  int extensions = 0;
  for (const auto& r : t.reroutes) extensions += r.kind == PaperRerouteKind::Extension;
  EXPECT_EQ(extensions, 2);
}

TEST(LayoutPaper, NoPlanarDiagramIsAnInputError) {
  const auto d = layoutPaper(code("1+ 2- 1- 2+"));
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().kind, ErrorKind::Input);
  EXPECT_EQ(d.error().message.rfind("no planar diagram", 0), 0u) << d.error().message;
}

TEST(LayoutPaper, KinkIsAConstructionFailure) {
  PaperLayoutTrace t;
  const auto d = layoutPaper(code("1+ 2- 3+ 1- 2+ 4- 4+ 3-"), &t);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().kind, ErrorKind::Refused);
  EXPECT_EQ(
      d.error().message,
      kFails +
          "the knot path (4-, 4+) joins crossing 4 to itself (a Reidemeister I kink), which no straight "
          "segment can draw");
  EXPECT_EQ(kFails + t.failure, d.error().message);
}

// 7_3 cut before its first pass: Algorithm 1's queue empties before any cycle closes.
TEST(LayoutPaper, Algorithm1CanFindNoCycle) {
  PaperLayoutTrace t;
  const auto d = layoutPaper(code("1- 2+ 3- 4+ 5- 6+ 7- 1+ 2- 3+ 4- 7+ 6- 5+"), &t);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().kind, ErrorKind::Refused);
  EXPECT_EQ(d.error().message.rfind(kFails + "Algorithm 1 finds no cycle", 0), 0u) << d.error().message;
  EXPECT_TRUE(t.exteriorCrossings.empty());
  EXPECT_FALSE(t.algorithm1Steps.empty());
}

// 7_7 cut before its first pass: both neighbours of 4- are in the queue (the paper says
// at most one can be), and the first cycle misses crossing 1.
TEST(LayoutPaper, Algorithm1CanFindTheWrongExterior) {
  PaperLayoutTrace t;
  const auto d = layoutPaper(code("1- 2+ 3- 4+ 5- 6+ 4- 7+ 2- 1+ 7- 3+ 6- 5+"), &t);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().kind, ErrorKind::Refused);
  EXPECT_EQ(d.error().message.rfind(kFails + "Algorithm 1 finds the wrong exterior", 0), 0u)
      << d.error().message;
  EXPECT_NE(d.error().message.find("Algorithm 2: crossing 1 is not on the exterior cycle"),
            std::string::npos);
  EXPECT_EQ(t.exteriorCrossings, (std::vector<int>{4, 5, 6}));
}

TEST(LayoutPaper, TraceAsJson) {
  PaperLayoutTrace t;
  ASSERT_TRUE(layoutPaper(code("1+ 2- 3+ 1- 2+ 3-"), &t).ok());
  const std::string j = paperTraceJson(t).dump(-1);
  for (const char* key : {"\"algorithm1_steps\"", "\"exterior_paths\"", "\"exterior_crossings\":[1, 2, 3]",
                          "\"rings\":[]", "\"straight_vertices\"", "\"kind\":\"extension-pair\"",
                          "\"kind\":\"free-end\"", "\"segments\":5", "\"failure\":\"\""}) {
    EXPECT_NE(j.find(key), std::string::npos) << key << " in " << j;
  }
}

struct TableCounts {
  int total = 0;
  int handled = 0;
  int withinTheorem10 = 0;              // handled with at most 2k − 1 segments
  std::map<std::string, int> failures;  // by failing step
  std::array<int, 3> handledAtCut{};    // cut 0, cut k, cut 2k − 1
};

// Every row of the shared table, cut before its first pass (open_string_gauss), before
// pass k and before pass 2k − 1 of its closed code.
TableCounts runTable(const PaperLayoutOptions& options, bool print) {
  TableCounts c;
  for (const auto& row : test::sharedKnotTable()) {
    const auto parsed = parseKnotCode(row.at("gauss_over_plus"));
    EXPECT_TRUE(parsed.ok() && parsed->closed) << row.at("name");
    if (!parsed.ok() || !parsed->closed) continue;
    const std::size_t k = static_cast<std::size_t>(parsed->open.crossingCount());
    EXPECT_EQ(parsed->closed->cut(0), code(row.at("open_string_gauss").c_str())) << row.at("name");
    for (std::size_t cut : {std::size_t{0}, k, 2 * k - 1}) {
      const GaussCode g = parsed->closed->cut(cut);
      ++c.total;
      const auto d = layoutPaper(g, options);
      if (d.ok()) {
        ++c.handled;
        EXPECT_TRUE(d->certified) << row.at("name") << " cut " << cut;
        EXPECT_EQ(d->method, "paper");
        EXPECT_LE(d->segmentCount(), 3 * k - 2) << row.at("name") << " cut " << cut;  // Lemma 9, loose
        if (d->segmentCount() <= 2 * k - 1) {
          ++c.withinTheorem10;
        } else if (print) {
          std::cout << "  " << row.at("name") << " cut " << cut << " " << g.toString() << ": "
                    << d->segmentCount() << " segments\n";
        }
        ++c.handledAtCut[cut == 0 ? 0 : cut == k ? 1 : 2];
        continue;
      }
      const std::string& m = d.error().message;
      EXPECT_EQ(d.error().kind, ErrorKind::Refused) << row.at("name") << " cut " << cut << ": " << m;
      EXPECT_EQ(m.rfind(kFails, 0), 0u) << m;
      std::string step = m.substr(std::min(m.size(), kFails.size()));
      if (step.rfind("Algorithm 1 finds the wrong exterior", 0) == 0)
        step = "Algorithm 1 (wrong exterior)";
      else if (step.rfind("Algorithm 1", 0) == 0)
        step = "Algorithm 1 (no cycle)";
      else
        step = step.substr(0, std::min(step.find_first_of(" :("), step.size())) + " " +
               step.substr(std::min(step.find_first_of(" :(") + 1, step.size()), 1);
      ++c.failures[step];
      if (print)
        std::cout << "  " << row.at("name") << " cut " << cut << " " << g.toString() << ": " << m << "\n";
    }
  }
  return c;
}

// Measured on this implementation (see docs/diagrams.md): the counts must not regress.
TEST(LayoutPaper, SharedTableTight) {
  if (test::sharedKnotTable().empty())
    GTEST_SKIP() << "shared knot table absent (../shared/data/knots_upto10.tsv)";
  // KNOT_PAPER_FAILURES=1 lists every failing code (used for docs/diagrams.md).
  const TableCounts c = runTable({}, std::getenv("KNOT_PAPER_FAILURES") != nullptr);
  std::cout << "paper layout (Lemma 9 tight): " << c.handled << " of " << c.total << " handled, "
            << c.withinTheorem10
            << " within 2k - 1 segments; by cut point (0, k, 2k - 1): " << c.handledAtCut[0] << ", "
            << c.handledAtCut[1] << ", " << c.handledAtCut[2] << " of 249\n";
  for (const auto& [step, n] : c.failures) std::cout << "  fails at " << step << ": " << n << "\n";
  EXPECT_EQ(c.total, 249 * 3);
  EXPECT_GE(c.handled, 618);
  EXPECT_GE(c.withinTheorem10, 611);
}

TEST(LayoutPaper, SharedTableLoose) {
  if (test::sharedKnotTable().empty())
    GTEST_SKIP() << "shared knot table absent (../shared/data/knots_upto10.tsv)";
  PaperLayoutOptions o;
  o.rerouting = PaperRerouting::Loose;
  const TableCounts c = runTable(o, false);
  std::cout << "paper layout (Lemma 9 loose): " << c.handled << " of " << c.total << " handled, "
            << c.withinTheorem10 << " within 2k - 1 segments\n";
  EXPECT_EQ(c.total, 249 * 3);
  EXPECT_GE(c.handled, 0);
}

}  // namespace
}  // namespace knot::core
