// The pipeline: one BuildSpec to certified diagrams, lifts and motions, its errors and
// which input they are about, and its fallback policy; on the catalog, the shared table
// and random realizable codes of two families.
#include "core/pipeline/pipeline.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <iostream>

#include "core/codes/gauss_parser.hpp"
#include "core/diagram/bounds.hpp"
#include "core/diagram/certificate.hpp"
#include "core/diagram/lift.hpp"
#include "support/random_knots.hpp"
#include "test_support.hpp"

namespace knot::core {
namespace {

BuildSpec specOf(const std::string& knot, std::optional<LayoutMethod> layout = std::nullopt) {
  BuildSpec s;
  s.knot.text = knot;
  s.layout.method = layout;
  return s;
}

BuildSpec specOf(const GaussCode& code, std::optional<LayoutMethod> layout = std::nullopt) {
  BuildSpec s;
  s.knot.code = code;
  s.knot.text = code.toString();
  s.layout.method = layout;
  return s;
}

TEST(Pipeline, BuildsTheDefaultLayoutWithCertifiedLifts) {
  auto b = build(specOf("overhand"));
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(b->layout, LayoutMethod::Balanced);
  EXPECT_EQ(b->diagram.method, "balanced");
  EXPECT_TRUE(b->diagram.certified);
  EXPECT_TRUE(b->lift.certified);
  EXPECT_TRUE(b->grasp.certified);
  EXPECT_EQ(b->lift.method, "polygonal");
  EXPECT_EQ(b->grasp.vertices, b->lift.vertices);
  EXPECT_FALSE(b->aligned);
  EXPECT_FALSE(b->trace);
  ASSERT_EQ(b->attempts.size(), 1u);
  EXPECT_TRUE(b->attempts[0].succeeded);
  EXPECT_EQ(b->knot.name, "3_1");
}

TEST(Pipeline, PaperLayoutKeepsItsTraceWhenAsked) {
  BuildSpec s = specOf("double-coin-paper", LayoutMethod::Paper);
  s.layout.keepTrace = true;
  auto b = build(s);
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(b->diagram.method, "paper");
  EXPECT_EQ(b->diagram.segmentCount(), 15u);  // Theorem 10: 2k - 1
  ASSERT_TRUE(b->trace);
  EXPECT_EQ(b->trace->exteriorCrossings, (std::vector<int>{1, 4, 5, 6, 7}));
}

TEST(Pipeline, SmoothLiftKeepsTheTheorem11GraspVertices) {
  BuildSpec s = specOf("figure-eight");
  s.lift.kind = LiftKind::Smooth;
  auto b = build(s);
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(b->lift.method, "smooth");
  EXPECT_EQ(b->grasp.method, "polygonal");
  EXPECT_GT(b->lift.vertices.size(), b->grasp.vertices.size());
  EXPECT_TRUE(b->lift.certified && b->grasp.certified);
}

TEST(Pipeline, APaperConstructionThatFailsIsARefusalAboutTheLayout) {
  auto b = build(specOf("granny", LayoutMethod::Paper));
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(b.error().kind, ErrorKind::Refused);
  EXPECT_EQ(b.error().subject, ErrorSubject::Layout);
  EXPECT_EQ(b.error().message.rfind("paper layout: construction fails for this code", 0), 0u) << b.error().message;
  EXPECT_TRUE(b.error().userSide());
}

TEST(Pipeline, KnotErrorsSayWhichInputTheyAreAbout) {
  BuildSpec cut = specOf("overhand");
  cut.knot.cut = 99;
  auto c = build(cut);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().subject, ErrorSubject::Cut);
  EXPECT_EQ(c.error().message.rfind("cut point 99 is out of range", 0), 0u) << c.error().message;

  auto bad = build(specOf("1+ 2- 3x"));
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().subject, ErrorSubject::UnknownToken);
  ASSERT_TRUE(bad.error().offset);
  EXPECT_EQ(*bad.error().offset, 6u);

  // 1+ 2- 1- 2+ can only be drawn with an end trapped inside a loop.
  auto trapped = build(specOf("1+ 2- 1- 2+"));
  ASSERT_FALSE(trapped.ok());
  EXPECT_EQ(trapped.error().subject, ErrorSubject::Code);
  EXPECT_EQ(trapped.error().kind, ErrorKind::Input);
  EXPECT_EQ(trapped.error().message.rfind("no planar diagram", 0), 0u) << trapped.error().message;

  BuildSpec dt;
  dt.knot.text = "4 6 2";
  dt.knot.notation = KnotNotation::DT;
  auto d = build(dt);
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(d->knot.code.open.crossingCount(), 3);
}

TEST(Pipeline, AlignedBuildsAreAlgorithm5sWithTheirOwnLift) {
  BuildSpec s = specOf("double-coin-paper");
  s.align = AlignSpec{0, true};
  auto b = build(s);
  ASSERT_TRUE(b.ok()) << b.error().message;
  ASSERT_TRUE(b->aligned);
  EXPECT_EQ(b->aligned->aligned, (std::vector<int>{5, 8, 3, 7, 1}));  // paper §5.1
  EXPECT_EQ(b->diagram.vertices, b->aligned->diagram.vertices);
  EXPECT_EQ(b->lift.vertices, b->aligned->lift.vertices);
  EXPECT_EQ(b->grasp.vertices, b->lift.vertices);

  s.lift.kind = LiftKind::Smooth;
  auto smooth = build(s);
  ASSERT_FALSE(smooth.ok());
  EXPECT_EQ(smooth.error().subject, ErrorSubject::Lift);

  BuildSpec second = specOf("overhand");
  second.align = AlignSpec{1, true};
  auto none = build(second);
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().subject, ErrorSubject::Layout);
  EXPECT_EQ(none.error().message, "sequence=2 but the better end has 1 weaving sequence(s)");

  BuildSpec flat = specOf("1+ 2+ 2- 1-");
  flat.align = AlignSpec{0, true};
  auto m0 = build(flat);
  ASSERT_FALSE(m0.ok());
  EXPECT_EQ(m0.error().message, "no weaving sequence to align (m = 0)");
}

TEST(Pipeline, AlignBuiltAlignsAnExistingBuildWithoutLayingItOutAgain) {
  auto b = build(specOf("double-coin-paper"));
  ASSERT_TRUE(b.ok()) << b.error().message;
  auto a = alignBuilt(*b, AlignSpec{0, false});
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_TRUE(a->diagram.certified && a->lift.certified);
  BuildSpec s = specOf("double-coin-paper");
  s.align = AlignSpec{0, false};
  auto same = build(s);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same->aligned->lift.vertices, a->lift.vertices);
  EXPECT_FALSE(alignBuilt(*same, AlignSpec{0, false}).ok());  // aligned already
}

TEST(Pipeline, MotionsAreCertifiedWithEveryTryRecorded) {
  auto m = planMotionFor(specOf("overhand"), MotionSpec{MotionKind::FoldSliding, 30});
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->build.layout, LayoutMethod::Balanced);
  EXPECT_EQ(m->planned.motion.target, m->build.knot.code.open.normalized());
  ASSERT_FALSE(m->attempts.empty());
  EXPECT_TRUE(m->attempts.back().succeeded);
  EXPECT_EQ(m->attempts.size(), m->planned.attempts.size());
  for (std::size_t i = 0; i + 1 < m->attempts.size(); ++i) EXPECT_FALSE(m->attempts[i].failure.empty());

  auto paper = planMotionFor(specOf("overhand", LayoutMethod::Paper), MotionSpec{MotionKind::Weave, 30});
  ASSERT_TRUE(paper.ok()) << paper.error().message;
  EXPECT_EQ(paper->build.layout, LayoutMethod::Paper);
  ASSERT_TRUE(paper->attempts.back().motion);
  EXPECT_FALSE(paper->attempts.back().motion->align.empty());
}

TEST(Pipeline, AMotionCarriesTheCertifiedDiagramOfItsKnottedState) {
  for (MotionKind kind : {MotionKind::FoldSliding, MotionKind::FoldFixed, MotionKind::Weave, MotionKind::Untangle}) {
    auto m = planMotionFor(specOf("overhand"), MotionSpec{kind, 30});
    ASSERT_TRUE(m.ok()) << m.error().message;
    const Motion& motion = m->planned.motion;
    ASSERT_TRUE(m->planned.knotted.has_value()) << motionKindName(kind);
    const Diagram& d = *m->planned.knotted;
    EXPECT_TRUE(d.certified);
    EXPECT_EQ(d.code, motion.target);
    // Its polyline is the knotted state's string seen from above (untangling: the first).
    const MotionState knotted = motion.at(motion.finalIsUnknot ? 0.0 : motion.duration());
    ASSERT_EQ(d.vertices.size(), knotted.chain.size()) << motionKindName(kind);
    for (std::size_t i = 0; i < d.vertices.size(); ++i)
      EXPECT_EQ(d.vertices[i], Eigen::Vector2d(knotted.chain[i].head<2>())) << motionKindName(kind) << " " << i;
  }
}

// A fixed-finger fold without a layout is the fewest links of every layout's fold (the
// first layout on a tie), as if each were certified alone, though a layout whose next
// plan could not beat the best found is certified no further (the try says so); the
// tries stay in the layouts' order.
TEST(Pipeline, AFixedFoldWithoutALayoutIsTheFewestLinksOfAllLayoutsCertifyingOnlyWhatCouldBeatThem) {
  const std::vector<LayoutMethod> order = {LayoutMethod::Minimal, LayoutMethod::Compact, LayoutMethod::Balanced,
                                           LayoutMethod::Paper};
  for (const char* knot : {"overhand", "figure-eight"}) {
    std::optional<std::pair<int, LayoutMethod>> expected;
    for (LayoutMethod layout : order) {
      auto alone = planMotionFor(specOf(knot, layout), MotionSpec{MotionKind::FoldFixed, 30});
      ASSERT_TRUE(alone.ok()) << knot << " " << layoutMethodName(layout) << ": " << alone.error().message;
      if (!expected || alone->planned.motion.links < expected->first) expected = {alone->planned.motion.links, layout};
    }
    auto m = planMotionFor(specOf(knot), MotionSpec{MotionKind::FoldFixed, 30});
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->planned.motion.links, expected->first) << knot;
    EXPECT_EQ(m->build.layout, expected->second) << knot;
    int bounded = 0;
    std::size_t last = 0;
    for (const Attempt& a : m->attempts) {
      bounded += a.failure.rfind("fold-fixed: the next plan to certify has ", 0) == 0;
      const auto at = static_cast<std::size_t>(std::find(order.begin(), order.end(), a.layout) - order.begin());
      EXPECT_GE(at, last) << knot << ": the tries are out of the layouts' order";
      last = at;
    }
    EXPECT_GE(bounded, 1) << knot << ": every layout was certified";
  }
}

TEST(Pipeline, AMotionOnALayoutThatDeclinesTheCodeIsThatRefusal) {
  auto m = planMotionFor(specOf("granny", LayoutMethod::Paper), MotionSpec{MotionKind::Weave, 30});
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().kind, ErrorKind::Refused);
  // Without a layout, the default one weaves the granny.
  auto any = planMotionFor(specOf("granny"), MotionSpec{MotionKind::Weave, 30});
  ASSERT_TRUE(any.ok()) << any.error().message;
  EXPECT_EQ(any->build.layout, kDefaultLayout);
  EXPECT_EQ(any->planned.motion.regrasps, 2);
}

// The fallback policy, with the paper's layout tried first: a code it declines is woven
// on the next layout, and the report says why.
TEST(Pipeline, AMotionFallsBackToTheNextLayoutWhereTheFirstDeclinesTheCode) {
  BuildSpec s = specOf("granny");
  s.layout.motionOrder = {LayoutMethod::Paper, LayoutMethod::Balanced};
  auto m = planMotionFor(s, MotionSpec{MotionKind::Weave, 30});
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->build.layout, LayoutMethod::Balanced);
  ASSERT_GE(m->attempts.size(), 2u);
  EXPECT_EQ(m->attempts.front().layout, LayoutMethod::Paper);
  EXPECT_FALSE(m->attempts.front().motion);  // it failed at the layout
  EXPECT_EQ(m->attempts.front().failure.rfind("paper layout: construction fails", 0), 0u);
  EXPECT_EQ(m->attempts.back().layout, LayoutMethod::Balanced);
}

// 10_121 of the shared table (cut 0) with the paper's layout first: its weave as laid
// out there fails the certificate, and the planner changes the target until it certifies
// on that layout, each try recorded in the pipeline's list under the layout it was made on.
TEST(Pipeline, RecordsEveryTryOfThePlannerUnderItsLayout) {
  const std::string code = knot::test::sharedOpenCode("10_121");
  if (code.empty()) GTEST_SKIP() << "no shared knot table";
  BuildSpec s = specOf(code);
  s.layout.motionOrder = {LayoutMethod::Paper, LayoutMethod::Balanced};
  auto weave = planMotionFor(s, MotionSpec{MotionKind::Weave, 30});
  ASSERT_TRUE(weave.ok()) << weave.error().message;
  EXPECT_EQ(weave->build.layout, LayoutMethod::Paper);
  ASSERT_EQ(weave->attempts.size(), weave->planned.attempts.size());
  ASSERT_GE(weave->attempts.size(), 2u);
  for (std::size_t i = 0; i < weave->attempts.size(); ++i) {
    const Attempt& a = weave->attempts[i];
    EXPECT_EQ(a.layout, LayoutMethod::Paper);
    ASSERT_TRUE(a.motion);
    EXPECT_EQ(a.motion->change, weave->planned.attempts[i].change);
    EXPECT_EQ(a.succeeded, i + 1 == weave->attempts.size());
    EXPECT_EQ(a.failure, a.motion->failure);
  }
  EXPECT_NE(describeAttempt(weave->attempts.front()).find("paper layout, "), std::string::npos);
}

// A code whose weft is empty (every crossing a warp crossing; by the proof of Lemma 16
// an unknot) weaves by laying the warp alone, with no re-grasp, and untangles by taking
// it up, with nothing to pull; the code without crossings too, and it folds both ways.
TEST(Pipeline, AnEmptyWeftWeavesByLayingTheWarpAlone) {
  for (const GaussCode& code : {parseGaussCode("1+ 2+ 2- 1-").value(), parseGaussCode("1+ 1-").value(), GaussCode()}) {
    BuildSpec spec = specOf(code);
    for (MotionKind kind : {MotionKind::FoldSliding, MotionKind::FoldFixed, MotionKind::Weave, MotionKind::Untangle}) {
      auto m = planMotionFor(spec, MotionSpec{kind, 30});
      ASSERT_TRUE(m.ok()) << "'" << code.toString() << "' " << motionKindName(kind) << ": " << m.error().message;
      const Motion& mo = m->planned.motion;
      EXPECT_EQ(mo.target, code);
      EXPECT_EQ(mo.regrasps, 0);
      EXPECT_EQ(m->planned.weaveRegrasps, 0);
      // (A straight string of one link has no parts far enough apart to count.)
      if (code.crossingCount() > 0) {
        EXPECT_GE(m->planned.minClearance, 1.0 - 1e-9);
      }
      if (kind != MotionKind::Weave && kind != MotionKind::Untangle) continue;
      EXPECT_EQ(mo.fingersUsed, 1);  // the arm alone
      EXPECT_TRUE(m->planned.alignMethod.empty());  // nothing to align
      for (const MotionPhase& ph : mo.phases) EXPECT_EQ(ph.caption.rfind("warp: ", 0), 0u) << ph.caption;
      // The weave ends as the target, the untangle starts there; the other end is a
      // straight string.
      const bool weave = kind == MotionKind::Weave;
      EXPECT_EQ((weave ? mo.at(mo.duration()) : mo.at(0)).chain, m->planned.target.vertices);
      const auto straight = (weave ? mo.at(0) : mo.at(mo.duration())).chain;
      const Eigen::Vector3d d = (straight.back() - straight.front()).normalized();
      for (const auto& p : straight) EXPECT_LT((p - straight.front()).cross(d).norm(), 1e-9);
      EXPECT_EQ(mo.finalIsUnknot, !weave);
      if (!weave) {
        EXPECT_EQ(m->planned.untangleMethod, "reverse-weave");
      }
    }
  }
}

// Random realizable codes of every family through the whole build, on both layouts: every
// result certified, or the paper construction's refusal.
TEST(PipelineRandom, BuildsRandomCodesOfEveryFamily) {
  for (test::RandomFamily family : test::randomFamilies()) {
    test::RandomKnotOptions o;
    o.family = family;
    for (int k : {4, 9, 25, 60}) {
      for (std::uint64_t seed : {3u, 4u}) {
        const auto knot = test::randomKnot(k, seed, o);
        for (LayoutMethod layout : {LayoutMethod::Balanced, LayoutMethod::Paper}) {
          auto b = build(specOf(knot.code, layout));
          if (!b) {
            EXPECT_EQ(layout, LayoutMethod::Paper) << "k=" << k << ": " << b.error().message;
            EXPECT_EQ(b.error().kind, ErrorKind::Refused) << b.error().message;
            continue;
          }
          EXPECT_TRUE(b->diagram.certified && b->lift.certified) << "k=" << k;
          EXPECT_EQ(b->diagram.code, knot.code);
        }
      }
    }
  }
}

TEST(PipelineRandom, FoldsRandomCodesOfEveryFamily) {
  for (test::RandomFamily family : test::randomFamilies()) {
    test::RandomKnotOptions o;
    o.family = family;
    for (int k : {3, 6}) {
      const auto knot = test::randomKnot(k, 11, o);
      auto m = planMotionFor(specOf(knot.code), MotionSpec{MotionKind::FoldSliding, 30});
      ASSERT_TRUE(m.ok()) << "k=" << k << ": " << m.error().message;
      EXPECT_EQ(m->planned.motion.target, knot.code);
    }
  }
}

// Every row of the shared table, cut at its first pass and two other cut points: the
// paper layout either succeeds, with a certified layout and Theorem 11 lift, or refuses
// the code (the construction fails for it); a certificate or lift failure (an internal
// error) is a bug. The smooth lift (for rendering) is refused by its certificate on a few
// paper-layout diagrams whose margins are of rounding size (docs/certificate.md); their
// number must not grow.
TEST(PipelineTable, PaperLayoutOnEveryRow) {
  const auto rows = knot::test::sharedKnotTable();
  if (rows.empty()) GTEST_SKIP() << "shared knot table not found (../shared/data/knots_upto10.tsv)";
  int total = 0, laidOut = 0, smoothRefused = 0;
  for (const auto& row : rows) {
    const std::string closed = row.at("gauss_over_plus");
    const std::size_t passes = 2 * static_cast<std::size_t>(std::stoi(row.at("crossings")));
    for (std::size_t cut : {std::size_t(0), passes / 3, 2 * passes / 3}) {
      auto parsed = parseKnotCode(closed, cut);
      ASSERT_TRUE(parsed.ok()) << row.at("name");
      ++total;
      auto r = build(specOf(parsed->open, LayoutMethod::Paper));
      if (!r.ok()) {
        EXPECT_EQ(r.error().kind, ErrorKind::Refused) << row.at("name") << " cut " << cut << ": " << r.error().message;
        EXPECT_EQ(r.error().message.rfind("paper layout:", 0), 0u) << r.error().message;
        continue;
      }
      ++laidOut;
      EXPECT_TRUE(r->diagram.certified && r->grasp.certified);
      auto smooth = liftSmooth(r->diagram, 8);
      if (!smooth) {
        // Refused, never wrong: the certificate names what it saw.
        EXPECT_EQ(smooth.error().kind, ErrorKind::Internal);
        EXPECT_EQ(smooth.error().message.rfind("certificate:", 0), 0u) << smooth.error().message;
        ++smoothRefused;
      }
      EXPECT_GE(graspUse(r->diagram).segments, graspBounds(parsed->open.crossingCount()).segmentsLower) << row.at("name");
    }
  }
  EXPECT_EQ(total, 747);
  // 14 when this was written (8_16, 9_4 twice, 9_7, 9_29, 10_2, 10_13, 10_41, 10_72,
  // 10_75, 10_81, 10_96, 10_123, 10_128).
  EXPECT_LE(smoothRefused, 14);
  std::cout << "[ info ] smooth lift refused on " << smoothRefused << " paper-layout diagrams\n";
  // 581 when this test was written (cuts 0, N/3, 2N/3); a drop is a regression.
  EXPECT_GE(laidOut, 581) << laidOut << " of " << total;
  std::cout << "[ info ] paper layout: " << laidOut << " of " << total << " cut codes\n";
}

// The balanced layout draws every row at every tested cut; each layout and lift
// certified, and the smooth lift too.
TEST(PipelineTable, BalancedLayoutOnEveryRow) {
  const auto rows = knot::test::sharedKnotTable();
  if (rows.empty()) GTEST_SKIP() << "shared knot table not found (../shared/data/knots_upto10.tsv)";
  int total = 0;
  for (const auto& row : rows) {
    const std::size_t passes = 2 * static_cast<std::size_t>(std::stoi(row.at("crossings")));
    for (std::size_t cut : {std::size_t(0), passes / 3, 2 * passes / 3}) {
      auto parsed = parseKnotCode(row.at("gauss_over_plus"), cut);
      ASSERT_TRUE(parsed.ok()) << row.at("name");
      BuildSpec s = specOf(parsed->open, LayoutMethod::Balanced);
      s.lift.kind = LiftKind::Smooth;
      auto r = build(s);
      ASSERT_TRUE(r.ok()) << row.at("name") << " cut " << cut << ": " << r.error().message;
      ++total;
      EXPECT_TRUE(r->diagram.certified && r->grasp.certified && r->lift.certified);
      EXPECT_EQ(r->grasp.vertices.size(), r->diagram.vertices.size());
      EXPECT_GE(graspUse(r->diagram).segments, graspBounds(parsed->open.crossingCount()).segmentsLower)
          << row.at("name");
      EXPECT_GT(r->diagram.quality.minCrossingAngleDeg, 0.0);
      EXPECT_GT(r->diagram.quality.minClearance, 0.0);
    }
  }
  EXPECT_EQ(total, 747);
}

// Random realizable codes from projected 3D polygons, through the whole build, larger.
TEST(PipelineRandom, BalancedLayoutOfLargerRandomCodes) {
  for (int k : {5, 30, 120, 220}) {
    const auto knot = knot::test::randomKnot(k, 21);
    auto r = build(specOf(knot.code, LayoutMethod::Balanced));
    ASSERT_TRUE(r.ok()) << "k=" << k << ": " << r.error().message;
    EXPECT_EQ(r->knot.code.open.crossingCount(), k);
    EXPECT_TRUE(r->grasp.certified);
  }
}

}  // namespace
// The knot a motion's final frame ties, named from that frame's projection with its
// crossing signs: the knot asked for, of a definite chirality (the one the target lift
// draws), and the unknot after an untangling.
TEST(Pipeline, TheFinalFrameOfAMotionIsNamed) {
  for (const char* knot : {"overhand", "figure-eight", "8_19", "3_1#4_1"}) {
    SCOPED_TRACE(knot);
    auto m = planMotionFor(specOf(knot), MotionSpec{MotionKind::FoldSliding, 30});
    ASSERT_TRUE(m.ok()) << m.error().message;
    auto tied = identifyFinalFrame(m->planned);
    ASSERT_TRUE(tied.ok()) << tied.error().message;
    EXPECT_TRUE(tied->signsKnown);
    const std::string expected = m->build.knot.name;
    std::string plain;  // the name with no mirror marks
    for (std::size_t at = 0; at <= tied->name.size();) {
      std::size_t hash = std::min(tied->name.find('#', at), tied->name.size());
      std::string part = tied->name.substr(at, hash - at);
      if (!part.empty() && part[0] == 'm') part.erase(0, 1);
      plain += (plain.empty() ? "" : "#") + part;
      at = hash + 1;
    }
    EXPECT_EQ(plain, expected) << tied->name;
    for (const FactorIdentification& f : tied->factors) EXPECT_NE(f.chirality, Chirality::Undetermined);
    // The target lift's own signs name the same knot.
    auto signs = crossingSigns(m->planned.target);
    ASSERT_TRUE(signs.ok());
    std::vector<int> byLabel(signs->size() + 1);
    for (std::size_t l = 0; l < signs->size(); ++l) byLabel[l + 1] = (*signs)[l];
    auto target = identifyCode(normalizedSignedCode(m->planned.target.code.passes(), byLabel), true);
    ASSERT_TRUE(target.ok());
    EXPECT_EQ(target->name, tied->name);
  }
  auto untangle = planMotionFor(specOf("overhand"), MotionSpec{MotionKind::Untangle, 30});
  ASSERT_TRUE(untangle.ok()) << untangle.error().message;
  auto tied = identifyFinalFrame(untangle->planned);
  ASSERT_TRUE(tied.ok()) << tied.error().message;
  EXPECT_TRUE(tied->unknot);
  EXPECT_EQ(tied->name, "unknot");
}

}  // namespace knot::core
