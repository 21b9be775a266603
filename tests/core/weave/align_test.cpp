#include "core/weave/align.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/weave/align_algorithm5.hpp"
#include "core/codes/catalog.hpp"
#include "core/diagram/certificate.hpp"
#include "core/codes/gauss_parser.hpp"
#include "core/diagram/layout_balanced.hpp"
#include "core/diagram/layout_paper.hpp"
#include "support/random_knots.hpp"

using namespace knot::core;

namespace {

// Checks what ALIGN promises: certified diagram and lift of the same code, the aligned
// crossings' passes on the straight stretch, the stretch on the 3D line at z = 0.
void expectAligned(const AlignedDiagram& a, const WeaveResult& w, const std::string& what) {
  EXPECT_TRUE(a.diagram.certified) << what;
  EXPECT_TRUE(a.lift.certified) << what;
  EXPECT_EQ(a.diagram.code, w.code) << what;
  EXPECT_TRUE(a.method == "algorithm5" || a.method == "straightened") << what;
  EXPECT_EQ(a.segments, a.diagram.segmentCount()) << what;
  EXPECT_EQ(a.segmentBound, 2 * w.code.crossingCount() - 1) << what;
  const Eigen::Vector3d d = a.line[1] - a.line[0];
  ASSERT_GT(d.norm(), 0) << what;
  // Every aligned crossing: its pass point lies on the 3D line (up to rounding).
  for (int label : a.aligned) {
    const auto pos = w.code.positionsOf(label);
    const std::size_t pass = w.end == WeaveEnd::Right ? pos[1] : pos[0];
    const Eigen::Vector2d p = a.diagram.passPoint(pass);
    const Eigen::Vector3d q(p.x(), p.y(), 0);
    const double dist = (q - a.line[0]).cross(d).norm() / d.norm();
    EXPECT_LT(dist, 1e-9 * (1 + d.norm())) << what << " label " << label;
    // And it is between the stretch's ends along the string.
    const PassSite& s = a.diagram.passes[pass];
    EXPECT_GE(s.segment, a.stretchBegin) << what;
    EXPECT_LE(s.segment, a.stretchEnd) << what;
  }
  EXPECT_EQ(a.aligned.size() + a.unaligned.size(), w.sequences[static_cast<std::size_t>(a.sequence)].size());
}

// The paper layout of a code and WEAVE of it from the right end.
struct PaperCase {
  Diagram diagram;
  WeaveResult weave;
};

PaperCase paperCase(const std::string& code) {
  auto parsed = parseGaussCode(code);
  EXPECT_TRUE(parsed.ok()) << code;
  auto d = layoutPaper(parsed.value());
  EXPECT_TRUE(d.ok()) << code << ": " << (d ? "" : d.error().message);
  return {d.value(), weave(d->code, WeaveEnd::Right)};
}

// The aligned crossings' pass points lie on the line in the order of the string.
void expectInStringOrder(const AlignedDiagram& a, const WeaveResult& w) {
  std::vector<std::pair<std::size_t, double>> along;  // pass index, position along the line
  const Eigen::Vector3d d = (a.line[1] - a.line[0]).normalized();
  for (int label : a.aligned) {
    const auto pos = w.code.positionsOf(label);
    const std::size_t pass = w.end == WeaveEnd::Right ? pos[1] : pos[0];
    const Eigen::Vector2d p = a.diagram.passPoint(pass);
    along.push_back({pass, (Eigen::Vector3d(p.x(), p.y(), 0) - a.line[0]).dot(d)});
  }
  std::sort(along.begin(), along.end());
  for (std::size_t i = 1; i < along.size(); ++i) EXPECT_LT(along[i - 1].second, along[i].second);
}

// The stretch of passes of the first weaving sequence (as sequenceStretch finds it when
// the whole sequence is simple).
std::pair<std::size_t, std::size_t> stretchOf(const WeaveResult& w) {
  std::size_t lo = w.code.size(), hi = 0;
  for (int l : w.sequences[0]) {
    const auto pos = w.code.positionsOf(l);
    const std::size_t p = w.end == WeaveEnd::Right ? pos[1] : pos[0];
    lo = std::min(lo, p);
    hi = std::max(hi, p);
  }
  return {lo, hi};
}

}  // namespace

// The paper's Fig. 16: the double coin from the right end, sequence 5 8 3 7 1. Its stretch
// 1 7 3 8 5 has exterior crossings 1, 7 and 5 on the paper layout: two extreme segments
// (3 and 8 projected onto the chord 7–5), one joint at 7 turned straight, its connections
// rerouted along the mid-line.
TEST(AlignAlgorithm5, DoubleCoinFig16FromTheRight) {
  const PaperCase c = paperCase("1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-");
  ASSERT_EQ(c.weave.sequences, (std::vector<std::vector<int>>{{5, 8, 3, 7, 1}}));
  auto a = alignDiagram(c.diagram, c.weave);
  ASSERT_TRUE(a.ok()) << a.error().message;
  expectAligned(a.value(), c.weave, "double coin");
  EXPECT_EQ(a->method, "algorithm5") << a->algorithm5Error;
  EXPECT_TRUE(a->algorithm5Error.empty());
  EXPECT_EQ(a->aligned, (std::vector<int>{5, 8, 3, 7, 1}));
  EXPECT_EQ(a->extremeSegments, 2);
  EXPECT_EQ(a->joints, 1);
  EXPECT_GT(a->connections, 0);
  EXPECT_LE(a->segments, static_cast<std::size_t>(a->segmentBound));  // Lemma 18: 2k − 1 = 15
  expectInStringOrder(a.value(), c.weave);

  // Step 4 before bend deletion: the connections cross the mid-line x = x_7 (the normal to
  // the line at the joint crossing 7) at vertices of their own, off the line.
  const auto [lo, hi] = stretchOf(c.weave);
  auto l = algorithm5Layout(c.diagram, lo, hi);
  ASSERT_TRUE(l.ok()) << l.error().message;
  EXPECT_EQ(l->joints, 1);
  const auto seven = c.weave.code.positionsOf(7);
  const Eigen::Vector2d x7 = l->diagram.passPoint(seven[1]);
  const double y0 = l->diagram.vertices[l->begin].y();
  EXPECT_EQ(x7.y(), y0);
  int onMidLine = 0;
  for (const auto& v : l->diagram.vertices) onMidLine += v.x() == x7.x() && v.y() != y0 ? 1 : 0;
  EXPECT_EQ(onMidLine, l->connections);
  for (std::size_t i = l->begin; i <= l->end; ++i) EXPECT_EQ(l->diagram.vertices[i].y(), y0) << i;
}

// The overhand from the right end: its sequence 3 2 already lies on one segment of the
// paper layout, one extreme segment and no joint.
TEST(AlignAlgorithm5, OverhandIsOneExtremeSegment) {
  const PaperCase c = paperCase("1+ 2- 3+ 1- 2+ 3-");
  ASSERT_EQ(c.weave.sequences, (std::vector<std::vector<int>>{{3, 2}}));
  auto a = alignDiagram(c.diagram, c.weave);
  ASSERT_TRUE(a.ok()) << a.error().message;
  expectAligned(a.value(), c.weave, "overhand");
  EXPECT_EQ(a->method, "algorithm5") << a->algorithm5Error;
  EXPECT_EQ(a->extremeSegments, 1);
  EXPECT_EQ(a->joints, 0);
  expectInStringOrder(a.value(), c.weave);
  // 2k − 1 = 5, and one more: the paper layout puts crossing 1 within rounding of a vertex
  // of one strand, inside a segment of the other; ALIGN makes it a vertex of both.
  EXPECT_LE(a->segments, static_cast<std::size_t>(a->segmentBound) + 1);
}

// The figure-eight in the paper's code, from the right end: sequence 3 4 1 (its last
// three crossings) with a joint at crossing 4 on the paper layout.
TEST(AlignAlgorithm5, FigureEightFromTheRight) {
  const PaperCase c = paperCase("1+ 2- 3+ 4- 2+ 1- 4+ 3-");
  ASSERT_EQ(c.weave.sequences, (std::vector<std::vector<int>>{{3, 4, 1}}));
  auto a = alignDiagram(c.diagram, c.weave);
  ASSERT_TRUE(a.ok()) << a.error().message;
  expectAligned(a.value(), c.weave, "figure-eight");
  EXPECT_EQ(a->method, "algorithm5") << a->algorithm5Error;
  EXPECT_EQ(a->extremeSegments, 2);
  EXPECT_EQ(a->joints, 1);
  EXPECT_GE(a->connections, 1);
  expectInStringOrder(a.value(), c.weave);
}

// Without the projection ALIGN straightens, and says why Algorithm 5 was not used only
// when it was tried.
TEST(AlignAlgorithm5, FallbackIsReported) {
  const PaperCase c = paperCase("1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-");
  AlignOptions o;
  o.tryAlgorithm5 = false;
  auto a = alignDiagram(c.diagram, c.weave, o);
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(a->method, "straightened");
  EXPECT_EQ(a->joints, 0);
  EXPECT_TRUE(a->algorithm5Error.empty());
  // 7_2 on the paper layout: no reading of Algorithm 5 turns its joints without a new
  // crossing, so it is straightened and says why.
  auto k = resolveKnot("7_2");
  ASSERT_TRUE(k.ok());
  auto d = layoutPaper(k->code.open);
  ASSERT_TRUE(d.ok()) << d.error().message;
  auto s = alignDiagram(d.value(), weaveBest(d->code));
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->method, "straightened");
  EXPECT_NE(s->algorithm5Error.find("algorithm 5"), std::string::npos) << s->algorithm5Error;
}

TEST(Align, RejectsBadInput) {
  const auto rp = knot::test::randomKnot(5, 7);
  auto d = certifyDiagram(rp.code, rp.projection(), "random");
  ASSERT_TRUE(d.ok()) << d.error().message;
  const WeaveResult w = weave(rp.code, WeaveEnd::Right);
  AlignOptions o;
  o.sequence = w.regrasps();
  EXPECT_FALSE(alignDiagram(d.value(), w, o).ok());
  Diagram uncertified = d.value();
  uncertified.certified = false;
  EXPECT_FALSE(alignDiagram(uncertified, w).ok());
  const WeaveResult other = weave(parseGaussCode("1+ 2- 3+ 1- 2+ 3-").value(), WeaveEnd::Right);
  if (other.code != rp.code) {
    EXPECT_FALSE(alignDiagram(d.value(), other).ok());
  }
}

TEST(AlignProperty, RandomDiagramsBothMethods) {
  int straightened = 0, projected = 0, cases = 0;
  for (std::uint32_t seed = 1; seed <= 100; ++seed) {
    const auto rp = knot::test::randomKnot(2 + static_cast<int>(seed % 12), seed);
    auto d = certifyDiagram(rp.code, rp.projection(), "random");
    ASSERT_TRUE(d.ok()) << d.error().message;
    for (WeaveEnd end : {WeaveEnd::Right, WeaveEnd::Left}) {
      const WeaveResult w = weave(rp.code, end);
      if (w.regrasps() == 0) continue;
      for (bool tryProjection : {true, false}) {
        AlignOptions o;
        o.tryAlgorithm5 = tryProjection;
        const std::string what = rp.code.toString() + " from the " + weaveEndName(end);
        auto a = alignDiagram(d.value(), w, o);
        ASSERT_TRUE(a.ok()) << what << ": " << a.error().message;
        expectAligned(a.value(), w, what);
        if (a->method == "algorithm5") {
          EXPECT_EQ(a->joints, a->extremeSegments - 1) << what;
          EXPECT_TRUE(a->algorithm5Error.empty()) << what;
        } else if (tryProjection) {
          EXPECT_FALSE(a->algorithm5Error.empty()) << what;
        }
        ++cases;
        (a->method == "straightened" ? straightened : projected)++;
        if (!tryProjection) {
          EXPECT_EQ(a->method, "straightened");
        }
      }
    }
  }
  EXPECT_GT(cases, 150);
  EXPECT_GT(straightened, 0);
}

TEST(AlignProperty, ReadableResultsAreCertifiedOnRandomDiagrams) {
  // The relaxation of the readable form moves every vertex off the line; whatever it
  // does, the result must be a certified diagram of the same code with the sequence on
  // its straight stretch (or the unrelaxed result, if the relaxed one fails that).
  int cases = 0, relaxed = 0;  // relaxed: readable and plain results differ
  for (std::uint32_t seed = 1; seed <= 60; ++seed) {
    const auto rp = knot::test::randomKnot(2 + static_cast<int>(seed % 12), seed);
    auto d = certifyDiagram(rp.code, rp.projection(), "random");
    ASSERT_TRUE(d.ok()) << d.error().message;
    const WeaveResult w = weaveBest(rp.code);
    if (w.regrasps() == 0) continue;
    AlignOptions plain, readable;
    readable.readable = true;
    const std::string what = rp.code.toString();
    auto p = alignDiagram(d.value(), w, plain);
    auto a = alignDiagram(d.value(), w, readable);
    ASSERT_TRUE(p.ok() && a.ok()) << what;
    expectAligned(a.value(), w, what + " (readable)");
    ++cases;
    relaxed += a->diagram.vertices != p->diagram.vertices;
  }
  EXPECT_GT(cases, 40);
  EXPECT_GT(relaxed, cases / 2) << "the readable form hardly ever differs from the plain one";
}

TEST(Align, RelaxationSpreadsTheDoubleCoinAndKeepsItsLine) {
  // The paper's double coin (Figs. 13, 16) from the balanced layout: the straightening
  // squeezes the diagram against the drag line; the relaxation with the line pinned gives
  // the strands room again, and the sequence 5, 8, 3, 7, 1 stays on the line.
  const GaussCode code = parseGaussCode("1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-").value();
  auto layout = layoutBalanced(code);
  ASSERT_TRUE(layout.ok()) << layout.error().message;
  const WeaveResult w = weaveBest(code);
  AlignOptions readable;
  readable.readable = true;
  auto squeezed = alignDiagram(layout.value(), w);
  auto spread = alignDiagram(layout.value(), w, readable);
  ASSERT_TRUE(squeezed.ok()) << squeezed.error().message;
  ASSERT_TRUE(spread.ok()) << spread.error().message;
  expectAligned(squeezed.value(), w, "without relaxation");
  expectAligned(spread.value(), w, "relaxed");
  EXPECT_EQ(spread->aligned, (std::vector<int>{5, 8, 3, 7, 1}));
  EXPECT_GT(spread->diagram.quality.minClearance, 1.5 * squeezed->diagram.quality.minClearance);
}

TEST(RelaxDiagram, PinnedVerticesStayAndTheResultIsCertified) {
  const GaussCode code = parseGaussCode("1+ 2- 3+ 1- 2+ 3-").value();
  BalancedOptions raw;
  raw.relaxIterations = 0;
  raw.removeBends = false;
  auto d = layoutBalanced(code, raw);  // the Tutte placement: crossings at vertices
  ASSERT_TRUE(d.ok()) << d.error().message;
  std::vector<char> pinned(d->vertices.size(), 0);
  pinned[1] = pinned[2] = 1;
  auto r = relaxDiagram(d.value(), pinned);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->certified);
  EXPECT_EQ(r->code, d->code);
  ASSERT_EQ(r->vertices.size(), d->vertices.size());
  EXPECT_EQ(r->vertices[1], d->vertices[1]);
  EXPECT_EQ(r->vertices[2], d->vertices[2]);
  EXPECT_NE(r->vertices[4], d->vertices[4]);
  // The strands now run (nearly) straight through their crossings.
  EXPECT_LT(r->quality.maxStrandTurnDeg, d->quality.maxStrandTurnDeg);
  // Bad input is refused.
  EXPECT_FALSE(relaxDiagram(d.value(), std::vector<char>(2, 0)).ok());
  Diagram uncertified = d.value();
  uncertified.certified = false;
  EXPECT_FALSE(relaxDiagram(uncertified, pinned).ok());
}

TEST(Align, DoesNotDependOnWhatTheProcessDidBefore) {
  // CGAL's constraint hierarchy orders vertex handles; by address, ALIGN's straightening
  // came out differently once the heap had been used (seen on 8_18 after a layout of
  // deeply nested loops). Time-stamped handles order by creation.
  auto knot = resolveKnot("8_18");
  ASSERT_TRUE(knot.ok());
  auto layout = layoutPaper(knot->code.open);
  ASSERT_TRUE(layout.ok()) << layout.error().message;
  const WeaveResult w = weaveBest(knot->code.open);
  const AlignOptions o;
  std::vector<std::vector<Eigen::Vector2d>> results;
  for (int round = 0; round < 3; ++round) {
    auto a = alignDiagram(layout.value(), w, o);
    ASSERT_TRUE(a.ok()) << a.error().message;
    results.push_back(a->diagram.vertices);
    // Churn the heap between rounds: a layout of deeply nested loops.
    std::string s;
    for (int i = 1; i <= 24; ++i) s += std::to_string(i) + "+ ";
    for (int i = 24; i >= 1; --i) s += std::to_string(i) + "- ";
    ASSERT_TRUE(layoutBalanced(parseGaussCode(s).value()).ok());
  }
  EXPECT_EQ(results[0], results[1]);
  EXPECT_EQ(results[0], results[2]);
}

TEST(Align, ReadableBendDeletionKeepsTheCrossingsWhereTheRelaxationPutThem) {
  // Deleting the bend at a crossing slides the crossing along the other strand; unchecked,
  // 7_1's crossing 7 slid halfway towards 6 on the drag line, and 2 towards 3.
  for (const char* name : {"7_1", "8_10", "double-coin-paper"}) {
    auto knot = resolveKnot(name);
    ASSERT_TRUE(knot.ok()) << name;
    auto layout = layoutBalanced(knot->code.open);
    ASSERT_TRUE(layout.ok()) << layout.error().message;
    const WeaveResult w = weaveBest(knot->code.open);
    AlignOptions relaxedOnly;
    relaxedOnly.readable = true;
    relaxedOnly.simplify = false;
    AlignOptions readable = relaxedOnly;
    readable.simplify = true;
    auto before = alignDiagram(layout.value(), w, relaxedOnly);
    auto after = alignDiagram(layout.value(), w, readable);
    ASSERT_TRUE(before.ok() && after.ok()) << name;
    expectAligned(after.value(), w, name);
    EXPECT_LT(after->segments, before->segments) << name << ": no bend was deleted";
    Eigen::AlignedBox2d box;
    for (const auto& v : before->diagram.vertices) box.extend(v);
    const double diameter = box.diagonal().norm();
    for (int label = 1; label <= w.code.crossingCount(); ++label) {
      const Eigen::Vector2d p = before->diagram.passPoint(before->diagram.code.overPosition(label));
      const Eigen::Vector2d q = after->diagram.passPoint(after->diagram.code.overPosition(label));
      EXPECT_LE((p - q).norm(), 0.02 * diameter * (1 + 1e-9)) << name << " crossing " << label;
    }
  }
}

// The limit on the line (docs/cli.md): T(2,1003)'s one weaving sequence puts 1 002
// crossings on it, which ALIGN declines before any work; T(2,1001)'s 1 000 are allowed
// (its ALIGN runs, so it is not run here). The limit is read before the geometry, so the
// diagram below is only marked certified.
TEST(Align, DeclinesMoreCrossingsOnTheLineThanTheLimit) {
  auto torus = [](int n) {
    std::string dt;
    for (int i = n + 1; i <= 2 * n; i += 2) dt += std::to_string(i) + " ";
    for (int i = 2; i < n; i += 2) dt += std::to_string(i) + " ";
    return parseKnotCode(dt).value().open;
  };
  const WeaveResult small = weaveBest(torus(1001));
  ASSERT_EQ(small.regrasps(), 1);
  EXPECT_EQ(small.sequences[0].size(), 1000u);
  const WeaveResult w = weaveBest(torus(1003));
  ASSERT_EQ(w.regrasps(), 1);
  ASSERT_GT(w.sequences[0].size(), 1000u);
  Diagram d;
  d.code = w.code;
  d.certified = true;
  auto r = alignDiagram(d, w);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Refused);
  EXPECT_NE(r.error().message.find("ALIGN aligns at most 1000"), std::string::npos) << r.error().message;
}
