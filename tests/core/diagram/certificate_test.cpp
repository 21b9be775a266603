// Tests of the exact certificate: hand-made polylines, accepted and rejected.
#include "core/diagram/certificate.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/codes/gauss_parser.hpp"
#include "support/random_knots.hpp"

namespace knot::core {
namespace {

using Poly = std::vector<Eigen::Vector2d>;

GaussCode code(const char* text) { return parseGaussCode(text).value(); }

Poly poly(std::initializer_list<std::pair<double, double>> pts) {
  Poly p;
  for (const auto& [x, y] : pts) p.emplace_back(x, y);
  return p;
}

// An overhand knot (1+ 2- 3+ 1- 2+ 3-) drawn with 4 segments, both ends on the hull.
Poly overhand() { return poly({{-2, 2}, {5, 3}, {1, 0}, {2, 4}, {2, 0}}); }

// Expects a rejection whose message contains `part`.
void expectRejected(const Result<Diagram>& r, const std::string& part) {
  ASSERT_FALSE(r.ok()) << "accepted, expected: " << part;
  EXPECT_EQ(r.error().kind, ErrorKind::Internal);
  EXPECT_EQ(r.error().message.rfind("certificate: ", 0), 0u) << r.error().message;
  EXPECT_NE(r.error().message.find(part), std::string::npos) << r.error().message;
}

TEST(Certificate, AcceptsHandMadeOverhand) {
  auto d = certifyDiagram(code("1+ 2- 3+ 1- 2+ 3-"), overhand(), "hand");
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_TRUE(d->certified);
  EXPECT_EQ(d->method, "hand");
  EXPECT_EQ(d->quality.segments, 4u);
  ASSERT_EQ(d->passes.size(), 6u);
  // Passes in string order: along the string, segments never decrease, and t grows
  // within a segment.
  for (std::size_t i = 1; i < d->passes.size(); ++i) {
    const auto &a = d->passes[i - 1], &b = d->passes[i];
    EXPECT_TRUE(a.segment < b.segment || (a.segment == b.segment && a.t < b.t)) << i;
  }
  // The two passes of each label are the same point.
  const GaussCode& c = d->code;
  for (int label = 1; label <= 3; ++label) {
    auto pos = c.positionsOf(label);
    EXPECT_LT((d->passPoint(pos[0]) - d->passPoint(pos[1])).norm(), 1e-12) << label;
  }
  EXPECT_GT(d->quality.minCrossingAngleDeg, 5.0);
  EXPECT_LE(d->quality.minCrossingAngleDeg, 90.0);
  EXPECT_GT(d->quality.minClearance, 0.0);
}

TEST(Certificate, OverUnderIsNotPartOfTheDiagram) {
  // The planar certificate checks the pairing; over/under is the lift's business.
  EXPECT_TRUE(certifyDiagram(code("1- 2+ 3- 1+ 2- 3+"), overhand(), "hand").ok());
}

TEST(Certificate, RejectsWrongOrder) {
  expectRejected(certifyDiagram(code("1+ 2- 3+ 2+ 1- 3-"), overhand(), "hand"),
                 "pass 1 (1+) at segment 0 at t≈0.518519 crosses pass 4 (2+) at segment 2");
  expectRejected(certifyDiagram(code("1+ 2- 3+ 2+ 1- 3-"), overhand(), "hand"),
                 "but the code pairs it with pass 5 (1-)");
}

TEST(Certificate, RejectsMissingCrossing) {
  expectRejected(certifyDiagram(code("1+ 2- 3+ 1- 4+ 2+ 3- 4-"), overhand(), "hand"),
                 "the polyline has 3 crossings (6 passes), the code has 4 (8 passes)");
}

TEST(Certificate, RejectsExtraCrossing) {
  expectRejected(certifyDiagram(code("1+ 2- 1- 2+"), overhand(), "hand"),
                 "the polyline has 3 crossings (6 passes), the code has 2 (4 passes)");
}

TEST(Certificate, AcceptsCrossingAtAVertex) {
  // Vertex 3 lies on segment 0, the strand passing from above to below.
  auto d = certifyDiagram(code("1+ 1-"), poly({{0, 0}, {4, 0}, {4, 2}, {2, 0}, {1, -2}}), "hand");
  ASSERT_TRUE(d.ok()) << d.error().message;
  ASSERT_EQ(d->passes.size(), 2u);
  EXPECT_EQ(d->passes[0].segment, 0u);
  EXPECT_DOUBLE_EQ(d->passes[0].t, 0.5);
  EXPECT_TRUE(d->passes[1].atVertex());
  EXPECT_EQ(d->passes[1].segment, 3u);
}

TEST(Certificate, AcceptsCrossingAtASharedVertex) {
  // Vertices 1 and 4 coincide; the strands interleave around the point.
  auto d = certifyDiagram(code("1+ 1-"), poly({{-2, 0}, {0, 0}, {2, 1}, {1, -2}, {0, 0}, {-1, 2}}), "hand");
  ASSERT_TRUE(d.ok()) << d.error().message;
  ASSERT_EQ(d->passes.size(), 2u);
  EXPECT_TRUE(d->passes[0].atVertex());
  EXPECT_EQ(d->passes[0].segment, 1u);
  EXPECT_TRUE(d->passes[1].atVertex());
  EXPECT_EQ(d->passes[1].segment, 4u);
}

TEST(Certificate, RejectsTouchingAtASharedVertex) {
  expectRejected(certifyDiagram(code("1+ 1-"), poly({{-2, 0}, {0, 0}, {2, 1}, {1, -2}, {0, 0}, {-1, -2}}), "hand"),
                 "vertices 1 and 4 coincide but the strands do not cross there (not transversal)");
}

TEST(Certificate, RejectsTouchingVertex) {
  expectRejected(certifyDiagram(code("1+ 1-"), poly({{0, 0}, {4, 0}, {4, 2}, {2, 0}, {0, 2}}), "hand"),
                 "vertex 3 touches segment 0 without crossing it (not transversal)");
}

TEST(Certificate, RejectsVertexOnASegmentCollinearWithOneSide) {
  // Vertex 3 on segment 0 with segment 3 running along segment 0: an overlap.
  expectRejected(certifyDiagram(code("1+ 1-"), poly({{0, 0}, {4, 0}, {4, 2}, {2, 0}, {1, 0}}), "hand"),
                 "segments 0 and 3 overlap");
}

TEST(Certificate, RejectsOverlappingSegments) {
  expectRejected(certifyDiagram(code("1+ 1-"), poly({{0, 0}, {4, 0}, {4, 1}, {2, 1}, {2, 0}, {3, 0}}), "hand"),
                 "segments 0 and 4 overlap");
}

TEST(Certificate, RejectsCollinearSegmentsMeetingEndToEnd) {
  // Segment 2 starts where segment 0 ends, continuing its line: a touching, not a crossing.
  expectRejected(certifyDiagram(code("1+ 1-"), poly({{0, 0}, {2, 0}, {2, 2}, {2, 0}, {4, 0}}), "hand"),
                 "overlap");
}

TEST(Certificate, RejectsFoldBack) {
  expectRejected(certifyDiagram(GaussCode(), poly({{0, 0}, {2, 0}, {1, 0}}), "hand"),
                 "segments 0 and 1 overlap (the string folds back at vertex 1)");
}

TEST(Certificate, RejectsZeroLengthSegment) {
  expectRejected(certifyDiagram(GaussCode(), poly({{0, 0}, {1, 0}, {1, 0}, {2, 1}}), "hand"),
                 "segment 1 has zero length");
}

TEST(Certificate, RejectsStringEndOnTheString) {
  expectRejected(certifyDiagram(code("1+ 1-"), poly({{0, 0}, {4, 0}, {4, 2}, {2, 0}}), "hand"),
                 "the end of the string (vertex 3) lies on the string (segment 0 at t≈0.5)");
}

TEST(Certificate, RejectsTriplePoint) {
  expectRejected(certifyDiagram(code("1+ 2- 3+ 1- 2+ 3-"),
                                poly({{-2, 0}, {2, 0}, {2, 2}, {-2, -2}, {-2, 2}, {2, -2}}), "hand"),
                 "three or more strands meet at one point");
}

TEST(Certificate, AcceptsASimpleStringAsTheEmptyCode) {
  auto d = certifyDiagram(GaussCode(), poly({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), "hand");
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_TRUE(d->passes.empty());
  EXPECT_DOUBLE_EQ(d->quality.minClearance, 1.0 / std::sqrt(2.0));
}

TEST(Certificate, RejectsACrossingTheEmptyCodeDoesNotHave) {
  expectRejected(certifyDiagram(GaussCode(), poly({{0, 0}, {4, 0}, {4, 2}, {2, -2}}), "hand"),
                 "the polyline has 1 crossings (2 passes), the code has 0 (0 passes)");
}

TEST(Certificate, DecidesByExactSignsNotTolerances) {
  // Vertex 3 is one ulp above, exactly on, or one ulp below the line of segment 0 (from
  // (0,0) to (3,1)), with both its neighbours above: no contact, a touching, or two
  // crossings. Any tolerance-based test would call the three cases the same.
  auto at = [](double y) { return poly({{0, 0}, {3, 1}, {3, 3}, {1.5, y}, {0, 3}}); };
  EXPECT_TRUE(certifyDiagram(GaussCode(), at(std::nextafter(0.5, 1.0)), "hand").ok());
  expectRejected(certifyDiagram(GaussCode(), at(0.5), "hand"), "vertex 3 touches segment 0");
  expectRejected(certifyDiagram(GaussCode(), at(std::nextafter(0.5, 0.0)), "hand"),
                 "the polyline has 2 crossings (4 passes), the code has 0 (0 passes)");
  // The two crossings are about 1e-16 apart along segment 0; the exact order is 1 2 2 1.
  EXPECT_TRUE(certifyDiagram(code("1+ 2- 2+ 1-"), at(std::nextafter(0.5, 0.0)), "hand").ok());
  expectRejected(certifyDiagram(code("1+ 2- 1- 2+"), at(std::nextafter(0.5, 0.0)), "hand"),
                 "but the code pairs it with");
}

Diagram vertexCrossing(const char* c) {
  return certifyDiagram(code(c), poly({{0, 0}, {4, 0}, {4, 2}, {2, 0}, {1, -2}}), "hand").value();
}

std::vector<Eigen::Vector3d> withHeights(const Diagram& d, std::initializer_list<double> z) {
  std::vector<Eigen::Vector3d> out;
  auto it = z.begin();
  for (const auto& p : d.vertices) out.emplace_back(p.x(), p.y(), *it++);
  return out;
}

TEST(CertificateLift, AcceptsOverAboveUnder) {
  Diagram d = vertexCrossing("1+ 1-");
  auto l = certifyLift(d, withHeights(d, {1, 1, 0, -1, 0}), "test");
  ASSERT_TRUE(l.ok()) << l.error().message;
  EXPECT_TRUE(l->certified);
  EXPECT_EQ(l->passes.size(), 2u);
}

TEST(CertificateLift, InterpolatesInsideSegments) {
  // Pass 0 is at t = 1/2 of segment 0: heights -1 and 3 interpolate to exactly 1 there.
  Diagram d = vertexCrossing("1+ 1-");
  EXPECT_TRUE(certifyLift(d, withHeights(d, {-1, 3, 0, 0.999, 0}), "test").ok());
  auto l = certifyLift(d, withHeights(d, {-1, 3, 0, 1, 0}), "test");
  ASSERT_FALSE(l.ok());
  EXPECT_EQ(l.error().message,
            "certificate: at crossing 1 the over pass 1 (1+) (z=1) is not above the under pass 2 (1-) (z=1)");
}

TEST(CertificateLift, RejectsWrongOverUnder) {
  Diagram d = vertexCrossing("1- 1+");
  auto l = certifyLift(d, withHeights(d, {1, 1, 0, -1, 0}), "test");
  ASSERT_FALSE(l.ok());
  EXPECT_NE(l.error().message.find("is not above the under"), std::string::npos) << l.error().message;
}

TEST(CertificateLift, RejectsAProjectionThatIsNotTheDiagram) {
  Diagram d = vertexCrossing("1+ 1-");
  auto v = withHeights(d, {1, 1, 0, -1, 0});
  v[2].x() += 0.25;
  auto l = certifyLift(d, v, "test");
  ASSERT_FALSE(l.ok());
  EXPECT_NE(l.error().message.find("lift vertex 2 does not project to diagram vertex 2"), std::string::npos)
      << l.error().message;
}

TEST(CertificateLift, AcceptsASubdivision) {
  Diagram d = vertexCrossing("1+ 1-");
  std::vector<Eigen::Vector3d> v = {{0, 0, 0.5}, {2, 0, 1}, {4, 0, 0.5}, {4, 1, 0},
                                    {4, 2, 0},   {2, 0, -1}, {1.5, -1, -0.5}, {1, -2, 0}};
  auto l = certifyLift(d, v, "test");
  ASSERT_TRUE(l.ok()) << l.error().message;
  // Passes are located on the lift's own segments: pass 0 is now its vertex 1.
  EXPECT_TRUE(l->passes[0].atVertex());
  EXPECT_EQ(l->passes[0].segment, 1u);
  EXPECT_EQ(l->passes[1].segment, 5u);
  // A subdivision point moving backwards along the segment is rejected.
  std::swap(v[1], v[2]);
  EXPECT_FALSE(certifyLift(d, v, "test").ok());
}

TEST(CertificateLift, RejectsAnUncertifiedDiagram) {
  Diagram d = vertexCrossing("1+ 1-");
  d.certified = false;
  EXPECT_FALSE(certifyLift(d, withHeights(d, {1, 1, 0, -1, 0}), "test").ok());
}

// The generator's own projection is a diagram of its code, and its polygon a lift: a
// strong test on big inputs, since the generator reads the code by brute force.
TEST(CertificateRandom, AcceptsTheGeneratorsProjectionsAndLifts) {
  for (test::RandomFamily family : test::randomFamilies()) {
    test::RandomKnotOptions o;
    o.family = family;
    for (int k : {0, 1, 2, 5, 20, 60, 120, 250}) {
      for (std::uint64_t seed : {1u, 2u, 3u}) {
        const test::RandomKnot knot = test::randomKnot(k, seed, o);
        ASSERT_EQ(knot.code.crossingCount(), k);
        auto d = certifyDiagram(knot.code, knot.projection(), "random");
        ASSERT_TRUE(d.ok()) << test::randomFamilyName(family) << " k=" << k << " seed=" << seed << ": "
                            << d.error().message;
        EXPECT_EQ(d->passes.size(), 2u * k);
        auto l = certifyLift(*d, knot.polygon, "random");
        ASSERT_TRUE(l.ok()) << "k=" << k << " seed=" << seed << ": " << l.error().message;
        if (k == 0) continue;
        // Mirrored heights lift the mirrored code, not this one.
        auto flipped = knot.polygon;
        for (auto& v : flipped) v.z() = -v.z();
        auto bad = certifyLift(*d, flipped, "random");
        ASSERT_FALSE(bad.ok());
        EXPECT_NE(bad.error().message.find("is not above the under"), std::string::npos)
            << bad.error().message;
        auto dm = certifyDiagram(knot.code.mirrored(), knot.projection(), "random");
        ASSERT_TRUE(dm.ok());
        EXPECT_TRUE(certifyLift(*dm, flipped, "random").ok());
      }
    }
  }
}

TEST(CertificateRandom, AcceptsCrossingsMovedToSharedVertices) {
  // As in the paper's construction, every crossing at a vertex of both strands: the
  // interleaving test decides each one.
  for (int k : {10, 100, 300}) {
    const test::RandomKnot knot = test::randomKnot(k, 3);
    const auto p = knot.crossingsAtVertices();
    ASSERT_EQ(p.size(), knot.polygon.size() + 2u * k);
    auto d = certifyDiagram(knot.code, p, "random");
    ASSERT_TRUE(d.ok()) << "k=" << k << ": " << d.error().message;
    for (const PassSite& s : d->passes) EXPECT_TRUE(s.atVertex());
  }
}

TEST(CertificateRandom, RejectsTheGeneratorsProjectionWithOneVertexMoved) {
  // Pulling one vertex far out of the disk changes the crossings; the certificate notices.
  const test::RandomKnot knot = test::randomKnot(80, 7);
  auto p = knot.projection();
  p[p.size() / 2] = Eigen::Vector2d(0.0, 2.5);
  auto d = certifyDiagram(knot.code, p, "random");
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().message.rfind("certificate: ", 0), 0u);
}

// The families differ where they say: the walk and the long segments stay in the unit
// disk, the box family fills the square (corners outside the disk); every family starts
// at (-3, 0) and leaves to radius 3, outside everything else, so both ends lie in the
// exterior cell.
TEST(CertificateRandom, FamiliesKeepTheirRegionAndBothEndsOutside) {
  for (test::RandomFamily family : test::randomFamilies()) {
    test::RandomKnotOptions o;
    o.family = family;
    bool outsideDisk = false;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const test::RandomKnot knot = test::randomKnot(60, seed, o);
      const auto& p = knot.polygon;
      ASSERT_GE(p.size(), 3u);
      EXPECT_EQ(p.front(), Eigen::Vector3d(-3, 0, 0));
      EXPECT_NEAR(p.back().head<2>().norm(), 3.0, 1e-12);
      for (std::size_t i = 1; i + 1 < p.size(); ++i) {
        EXPECT_LE(p[i].cwiseAbs().maxCoeff(), 1.0) << test::randomFamilyName(family) << " vertex " << i;
        if (family != test::RandomFamily::Box) {
          EXPECT_LT(p[i].head<2>().norm(), 1.0) << test::randomFamilyName(family) << " vertex " << i;
        }
        outsideDisk = outsideDisk || p[i].head<2>().norm() >= 1.0;
      }
    }
    EXPECT_EQ(outsideDisk, family == test::RandomFamily::Box) << test::randomFamilyName(family);
  }
  // Same size and seed, another family: another code.
  test::RandomKnotOptions box;
  box.family = test::RandomFamily::Box;
  test::RandomKnotOptions longSegments;
  longSegments.family = test::RandomFamily::LongSegments;
  EXPECT_NE(test::randomKnot(30, 5, box).code, test::randomKnot(30, 5, longSegments).code);
  EXPECT_NE(test::randomKnot(30, 5, box).code, test::randomKnot(30, 5).code);
}

// The sweep's cases: every size, every family, seeds 1 … perFamily, in that order.
TEST(CertificateRandom, SweepCasesCoverEverySizeAndFamily) {
  const auto cases = test::sweepCases({5, 40}, 2);
  ASSERT_EQ(cases.size(), 2u * 3u * 2u);
  EXPECT_EQ(cases.front().label(), "walk k=5 seed 1");
  EXPECT_EQ(cases[3].label(), "long k=5 seed 2");
  EXPECT_EQ(cases.back().label(), "box k=40 seed 2");
  EXPECT_EQ(test::randomKnot(cases.back()).code.crossingCount(), 40);
}

TEST(CertificateRandom, GeneratorIsDeterministic) {
  EXPECT_EQ(test::randomKnot(40, 11).code, test::randomKnot(40, 11).code);
  EXPECT_NE(test::randomKnot(40, 11).code, test::randomKnot(40, 12).code);
  EXPECT_EQ(test::randomKnot(40, 11).polygon, test::randomKnot(40, 11).polygon);
}

}  // namespace
// The crossing signs of a lift, read from its projection: at a vertex, inside segments,
// and mirrored by a reflection of the plane or by swapping over and under.
TEST(Certificate, CrossingSignsOfALift) {
  auto lifted = [](const char* text, const Poly& xy, const std::vector<double>& z) {
    auto d = certifyDiagram(code(text), xy, "hand");
    EXPECT_TRUE(d.ok()) << d.error().message;
    std::vector<Eigen::Vector3d> v;
    for (std::size_t i = 0; i < xy.size(); ++i) v.emplace_back(xy[i].x(), xy[i].y(), z[i]);
    auto l = certifyLift(d.value(), v, "hand");
    EXPECT_TRUE(l.ok()) << l.error().message;
    auto s = crossingSigns(l.value());
    EXPECT_TRUE(s.ok()) << s.error().message;
    return s.value();
  };
  // Segment 0 runs east over the strand that comes down from (4, 2) through vertex 3 at
  // (2, 0) and leaves to the south-west: over × under < 0, a negative crossing.
  const Poly atVertex = poly({{0, 0}, {4, 0}, {4, 2}, {2, 0}, {1, -2}});
  EXPECT_EQ(lifted("1+ 1-", atVertex, {1, 1, 0, -1, 0}), std::vector<int>{-1});
  EXPECT_EQ(lifted("1- 1+", atVertex, {-1, -1, 0, 1, 0}), std::vector<int>{1});
  Poly reflected = atVertex;
  for (auto& p : reflected) p.x() = -p.x();
  EXPECT_EQ(lifted("1+ 1-", reflected, {1, 1, 0, -1, 0}), std::vector<int>{1});
  // Random knots, every crossing inside two segments: the sign of over × under, and the
  // opposite for the knot reflected in a plane through the z axis.
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const knot::test::RandomKnot k = knot::test::randomKnot(12, seed);
    for (bool reflect : {false, true}) {
      std::vector<Eigen::Vector3d> chain = k.polygon;
      if (reflect)
        for (auto& p : chain) p.x() = -p.x();
      Poly xy;
      for (const auto& p : chain) xy.emplace_back(p.x(), p.y());
      auto d = certifyDiagram(k.code, xy, "random");
      ASSERT_TRUE(d.ok()) << d.error().message;
      auto l = certifyLift(d.value(), chain, "random");
      ASSERT_TRUE(l.ok()) << l.error().message;
      auto s = crossingSigns(l.value());
      ASSERT_TRUE(s.ok()) << s.error().message;
      for (int label = 1; label <= k.code.crossingCount(); ++label) {
        const std::size_t o = k.code.overPosition(label), u = k.code.underPosition(label);
        const Eigen::Vector2d od = xy[k.passes[o].segment + 1] - xy[k.passes[o].segment];
        const Eigen::Vector2d ud = xy[k.passes[u].segment + 1] - xy[k.passes[u].segment];
        const int expected = od.x() * ud.y() - od.y() * ud.x() > 0 ? 1 : -1;
        EXPECT_EQ((*s)[label - 1], expected) << "seed " << seed << " label " << label;
      }
    }
  }
}

}  // namespace knot::core

namespace knot::core {
namespace {

Poly without(const Poly& p, std::size_t i) {
  Poly q = p;
  q.erase(q.begin() + static_cast<long>(i));
  return q;
}

// Every trial deletion decides as certifying the polyline without the vertex does, and a
// local decision reports the passes that moved as that certificate places them.
void checkDeletions(const GaussCode& c, const Poly& start, int commits) {
  auto d = certifyDiagram(c, start, "test");
  ASSERT_TRUE(d.ok()) << d.error().message;
  VertexDeletion del(*d);
  std::vector<std::size_t> names(start.size());
  for (std::size_t i = 0; i < names.size(); ++i) names[i] = i;
  Poly cur = start;
  int done = 0;
  for (std::size_t i = del.before(del.last()); i != del.first();) {
    const std::size_t prev = del.before(i);
    const std::size_t at = del.indexOf(i);
    ASSERT_EQ(names[at], i);
    auto full = certifyDiagram(c, without(cur, at), "test");
    const auto t = del.tryDelete(i, 1e-3);
    ASSERT_EQ(t.certified, full.ok()) << "vertex " << i << ": " << (full.ok() ? "" : full.error().message);
    if (t.certified && !t.whole) {
      for (const auto& m : t.moved) {
        const PassSite& s = full->passes[m.index];
        const std::size_t vertex = names[s.segment < at ? s.segment : s.segment + 1];
        EXPECT_EQ(m.vertex, vertex);
        EXPECT_EQ(m.t, s.t);
        EXPECT_EQ(m.point, full->passPoint(m.index));
      }
      EXPECT_GE(t.minCrossingAngleDeg, full->quality.minCrossingAngleDeg);
      if (t.minDistance < 1e300) {
        EXPECT_GE(t.minDistance / t.diameter, full->quality.minClearance);
      }
    }
    if (t.certified && done < commits) {
      del.commit();
      ++done;
      cur = without(cur, at);
      names.erase(names.begin() + static_cast<long>(at));
      EXPECT_EQ(del.vertices(), cur);
    }
    i = prev;
  }
  EXPECT_TRUE(certifyDiagram(c, del.vertices(), "test").ok());
}

TEST(VertexDeletion, DecidesAsTheWholeCertificate) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    for (auto family : {knot::test::RandomFamily::Walk, knot::test::RandomFamily::LongSegments}) {
      knot::test::RandomKnotOptions o;
      o.family = family;
      const auto k = knot::test::randomKnot(4 + static_cast<int>(seed % 9), seed, o);
      checkDeletions(k.code, k.crossingsAtVertices(), 1000);  // crossings at shared vertices
      checkDeletions(k.code, k.projection(), 1000);           // crossings inside segments
    }
  }
  checkDeletions(code("1+ 2- 3+ 1- 2+ 3-"), overhand(), 0);
}

}  // namespace
}  // namespace knot::core
