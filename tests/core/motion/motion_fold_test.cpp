#include "core/motion/motion_fold.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <set>

#include "core/codes/catalog.hpp"
#include "core/diagram/certificate.hpp"
#include "core/codes/gauss_parser.hpp"
#include "core/diagram/layout_compact.hpp"
#include "core/diagram/layout_paper.hpp"
#include "core/diagram/lift.hpp"

using namespace knot::core;

namespace {

// A certified lift of a hand-made diagram: every pass becomes a vertex at height ±1,
// other vertices at 0 (Theorem 11's heights), so the chain is a subdivision of the diagram.
Lift handLift(const char* code, std::vector<Eigen::Vector2d> poly) {
  auto g = parseGaussCode(code).value();
  auto d = certifyDiagram(g, poly, "hand");
  EXPECT_TRUE(d.ok()) << (d.ok() ? "" : d.error().message);
  std::vector<Eigen::Vector3d> chain;
  for (std::size_t seg = 0; seg + 1 < poly.size(); ++seg) {
    chain.emplace_back(poly[seg].x(), poly[seg].y(), 0.0);
    std::vector<std::pair<double, double>> here;  // (t, z)
    for (std::size_t i = 0; i < g.size(); ++i)
      if (d->passes[i].segment == seg) here.push_back({d->passes[i].t, g[i].over ? 1.0 : -1.0});
    std::sort(here.begin(), here.end());
    for (auto [t, z] : here) {
      if (t == 0) { chain.back().z() = z; continue; }
      Eigen::Vector2d p = (1 - t) * poly[seg] + t * poly[seg + 1];
      chain.emplace_back(p.x(), p.y(), z);
    }
  }
  chain.emplace_back(poly.back().x(), poly.back().y(), 0.0);
  auto l = certifyLift(d.value(), chain, "hand");
  EXPECT_TRUE(l.ok()) << (l.ok() ? "" : l.error().message);
  return l.value();
}

Lift overhandLift() { return handLift("1+ 2- 3+ 1- 2+ 3-", {{-2, 2}, {5, 3}, {1, 0}, {2, 4}, {2, 0}}); }

// Theorem 11's lift of the paper layout of a catalog knot.
Lift paperLift(const char* name) {
  auto knot = resolveKnot(name);
  EXPECT_TRUE(knot.ok()) << name;
  auto d = layoutPaper(knot->code.open);
  EXPECT_TRUE(d.ok()) << (d.ok() ? "" : d.error().message);
  auto l = liftPolygonal(d.value());
  EXPECT_TRUE(l.ok()) << (l.ok() ? "" : l.error().message);
  return l.value();
}

// Theorem 11's lift of the compact or the minimal layout of a catalog knot.
Lift compactLift(const char* name, bool minimal) {
  auto knot = resolveKnot(name);
  EXPECT_TRUE(knot.ok()) << name;
  auto d = minimal ? layoutMinimal(knot->code.open) : layoutCompact(knot->code.open);
  EXPECT_TRUE(d.ok()) << (d.ok() ? "" : d.error().message);
  auto l = liftPolygonal(d.value());
  EXPECT_TRUE(l.ok()) << (l.ok() ? "" : l.error().message);
  return l.value();
}

// The motion's states at `perPhase` + 1 evenly spaced instants of every phase.
std::vector<std::pair<double, MotionState>> samples(const Motion& m, int perPhase) {
  std::vector<std::pair<double, MotionState>> out;
  double start = 0;
  for (const MotionPhase& ph : m.phases) {
    for (int i = 0; i <= perPhase; ++i) {
      const double s = double(i) / perPhase;
      out.push_back({start + s * ph.duration, ph.state(s)});
    }
    start += ph.duration;
  }
  return out;
}

double planarDistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  auto flat = [](const Eigen::Vector3d& v) { return Eigen::Vector3d(v.x(), v.y(), 0); };
  const Eigen::Vector3d q = flat(p), u = flat(a), w = flat(b);
  const double t = std::clamp((q - u).dot(w - u) / (w - u).squaredNorm(), 0.0, 1.0);
  return (u + t * (w - u) - q).norm();
}

}  // namespace

TEST(MotionFold, SlidingFingersFoldTheOverhand) {
  Lift target = overhandLift();
  auto m = foldSliding(target);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->fingersUsed, static_cast<int>(target.vertices.size()));
  // Starts straight, ends at the target exactly.
  MotionState s0 = m->at(0), s1 = m->at(m->duration());
  EXPECT_EQ(s0.chain.size(), 2u);
  ASSERT_EQ(s1.chain.size(), target.vertices.size());
  for (std::size_t i = 0; i < s1.chain.size(); ++i) EXPECT_LT((s1.chain[i] - target.vertices[i]).norm(), 1e-12);
  auto cert = certifyMotion(m.value(), 24);
  ASSERT_TRUE(cert.ok()) << cert.error().message;
  EXPECT_GT(cert->statesChecked, 100u);
}

TEST(MotionFold, FixedFingersFoldTheOverhandCertifiedWithinTheorem12sBound) {
  Lift target = paperLift("overhand");
  MotionCheckReport report;
  auto m = foldFixedCertified(target, 24, {}, &report);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->kind, MotionKind::FoldFixed);
  EXPECT_TRUE(m->linkLengthsFixed);
  EXPECT_EQ(m->fingersUsed, m->links + 1);
  EXPECT_LE(m->links, 6 * 3 - 3);  // Theorem 12: 6k − 3 links
  // Its 4 crossings inside segments (Lemma 9's rerouting) cost no joint: at most the
  // diagram's 5 segments and two links per flip, as in the proof.
  auto plan = planFixedFold(target, false);
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_LE(plan->links(), 5 + 2 * plan->flips.size());
  EXPECT_GT(report.statesChecked, 100u);
  EXPECT_GE(report.minClearance, 1.0);
  // The right knot, decided exactly on the final frame.
  const MotionState last = m->at(m->duration());
  std::vector<Eigen::Vector2d> xy;
  for (const auto& p : last.chain) xy.emplace_back(p.x(), p.y());
  auto d = certifyDiagram(target.code, xy, "final");
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_TRUE(certifyLift(d.value(), last.chain, "final").ok());
}

// What Theorem 12 promises of fixed fingers, checked on the motion itself: a finger at
// every joint holds it for the whole motion, no link changes length, the string starts
// straight, and a joint that has reached its place never moves again (placed in string
// order, folding from the start).
TEST(MotionFold, FixedFingersHoldTheirJointsAndNeverMoveOncePlaced) {
  auto plan = planFixedFold(paperLift("figure-eight"), false);
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  auto m = foldFixed(plan.value());
  ASSERT_TRUE(m.ok()) << m.error().message;
  const auto& F = plan->chain;
  const auto all = samples(m.value(), 16);
  const MotionState& first = all.front().second;
  ASSERT_EQ(first.chain.size(), F.size());
  for (const auto& p : first.chain) {  // straight: one vertical line
    EXPECT_NEAR(p.x(), first.chain[0].x(), 1e-12);
    EXPECT_NEAR(p.y(), first.chain[0].y(), 1e-12);
  }
  std::vector<double> placedAt(F.size(), -1);
  for (const auto& [t, st] : all) {
    ASSERT_EQ(st.chain.size(), F.size());
    ASSERT_EQ(st.fingers.size(), F.size());
    for (std::size_t k = 0; k < F.size(); ++k) {
      EXPECT_EQ(st.fingers[k].id, static_cast<int>(k));
      EXPECT_TRUE(st.fingers[k].holding);
      EXPECT_EQ(st.fingers[k].pos, st.chain[k]);  // on its own point of the string
      if (k > 0) {
        EXPECT_NEAR((st.chain[k] - st.chain[k - 1]).norm(), (F[k] - F[k - 1]).norm(), 1e-9);
      }
      const bool home = (st.chain[k] - F[k]).norm() < 1e-12;
      if (placedAt[k] >= 0)
        EXPECT_TRUE(home) << "joint " << k << " moved at t = " << t << " after it was placed at " << placedAt[k];
      else if (home)
        placedAt[k] = t;
    }
  }
  for (std::size_t k = 1; k < F.size(); ++k) EXPECT_LE(placedAt[k - 1], placedAt[k]) << k;
  EXPECT_EQ(placedAt.back(), all.back().first);
  auto cert = certifyMotion(m.value(), 30);
  EXPECT_TRUE(cert.ok()) << cert.error().message;
}

// The plan: a joint at each crossing, the tail's side forced at every second pass (over a
// placed strand: above; under: below), exactly one flip between forced joints of opposite
// sides and never at a forced joint, and links after a threading shorter than its U-turn.
TEST(MotionFold, FixedFoldPlanTurnsTheTailBetweenForcedSides) {
  const Lift target = paperLift("double-coin-paper");
  for (bool fromEnd : {false, true}) {
    auto plan = planFixedFold(target, fromEnd);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    const auto& sides = plan->sides;
    ASSERT_EQ(sides.size(), plan->chain.size());
    // At most one forced joint per crossing, its second pass (a crossing the diagram has
    // inside a segment may keep no joint).
    const auto forcedJoints = std::count_if(sides.begin(), sides.end(), [](int s) { return s != 0; });
    EXPECT_GT(forcedJoints, 0);
    EXPECT_LE(static_cast<std::size_t>(forcedJoints), target.code.size() / 2);
    std::size_t flip = 0, threads = 0;
    int side = plan->firstSide, lastForced = 0;
    for (std::size_t k = 0; k < sides.size(); ++k) {
      if (flip < plan->flips.size() && plan->flips[flip].joint == k) {
        EXPECT_EQ(sides[k], 0) << "flip at a forced joint " << k;
        const auto& f = plan->flips[flip++];
        EXPECT_NEAR(f.direction.norm(), 1, 1e-12);
        EXPECT_EQ(f.direction.z(), 0);
        if (f.kind == FixedFoldFlip::Kind::Thread) {
          ++threads;
          EXPECT_GE(f.reach, f.width);
          const Eigen::Vector3d c = plan->chain[k + 1] - plan->chain[k];
          EXPECT_LE(std::hypot(c.x(), c.y()), f.width * (1 + 1e-12));  // the chord ends on the U-turn's far leg at most
          EXPECT_NEAR((plan->chain[k + 1] - plan->chain[k]).norm(), f.chord, 1e-12);
        }
        side = -side;
      }
      if (sides[k] != 0) {
        EXPECT_EQ(sides[k], side) << "joint " << k;
        if (lastForced != 0 && lastForced != sides[k]) {
          EXPECT_GT(flip, 0u);
        }
        lastForced = sides[k];
      }
    }
    EXPECT_EQ(flip, plan->flips.size());
    EXPECT_GT(threads, 0u);
    // Every link after a threading (but the threading chords) is shorter than its U-turn
    // is wide, so it can round it; the last cap is linkCap.
    double cap = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < plan->chain.size(); ++k) {
      bool chord = false;
      for (const auto& f : plan->flips)
        if (f.kind == FixedFoldFlip::Kind::Thread && f.joint == k) {
          EXPECT_LE(f.chord, cap * (1 + 1e-12)) << k;
          cap = std::min(cap, f.width);
          chord = true;
        }
      if (!chord) {
        EXPECT_LT((plan->chain[k + 1] - plan->chain[k]).norm(), cap) << k;
      }
    }
    EXPECT_LT(plan->linkCap, cap);
  }
}

// Why the construction is collision-free: whatever moves projects onto the link being
// placed (its line, within the link's length of the pivot: a link that ends lower than it
// starts passes the horizontal on its way down), onto the clear ray a tail turns through,
// or onto the slot a tail is threaded through — so it can meet a placed strand only where
// the plan has put the tail on the other side of it.
TEST(MotionFold, FixedFoldMovesOnlyOverTheLinkTheRayOrTheSlot) {
  auto plan = planFixedFold(overhandLift(), false);
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  auto m = foldFixed(plan.value());
  ASSERT_TRUE(m.ok()) << m.error().message;
  const auto& F = plan->chain;
  std::size_t flip = 0;
  std::set<std::string> kinds;
  for (const MotionPhase& ph : m->phases) {
    std::size_t pivot = 0;
    Eigen::Vector3d a, b;  // the planar segment every moving joint stays over
    const std::string c = ph.caption;
    if (c.rfind("place link ", 0) == 0) {
      pivot = std::stoul(c.substr(11)) - 1;
      a = F[pivot];
      Eigen::Vector3d d = F[pivot + 1] - F[pivot];
      const double len = d.norm();
      d.z() = 0;
      b = a + len * d.normalized();
      kinds.insert("place");
    } else {
      const bool closing = c.rfind("close the thread", 0) == 0;
      const FixedFoldFlip& f = plan->flips[closing ? flip - 1 : flip++];
      pivot = f.joint;
      a = F[pivot];
      b = a + (f.kind == FixedFoldFlip::Kind::Rotate ? 100.0 : f.reach) * f.direction;
      kinds.insert(c.substr(0, c.find(" at ")));
    }
    for (int i = 0; i <= 20; ++i) {
      const MotionState st = ph.state(i / 20.0);
      for (std::size_t k = 0; k <= pivot; ++k) EXPECT_EQ(st.chain[k], F[k]) << c;
      for (std::size_t k = pivot + 1; k < F.size(); ++k)
        EXPECT_LT(planarDistanceToSegment(st.chain[k], a, b), 1e-9) << c << ", joint " << k << ", s = " << i / 20.0;
    }
  }
  EXPECT_EQ(flip, plan->flips.size());
  EXPECT_TRUE(kinds.count("place"));
  EXPECT_TRUE(kinds.count("turn the tail below") || kinds.count("turn the tail above"));
  EXPECT_TRUE(kinds.count("thread the tail below") || kinds.count("thread the tail above"));
}

// The last resort (lastResortWork) certifies only the plans the bounds left out: on the
// overhand every plan is within them (and one certifies), so it has nothing to certify.
TEST(MotionFold, AFixedFoldsLastResortLeavesThePlansWithinTheBoundsAlone) {
  const Lift target = paperLift("overhand");
  const FixedFoldPlans plans = planFixedFolds(target, false);
  ASSERT_FALSE(plans.plans.empty());
  for (const FixedFoldPlan& p : plans.plans) EXPECT_LE(p.travel / (0.5 * p.ropeRadius) * p.links(), kFixedFoldWork);
  MotionCheckReport report;
  MotionCheckFailure failure;
  failure.kind = MotionCheckFailure::Kind::SelfContact;
  double workLeft = kFixedFoldWorkLast;
  auto m = foldFixedCertified(target, 30, {}, &report, &failure, std::numeric_limits<int>::max(), nullptr, &workLeft);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message, "fold-fixed: no plan within the larger bounds (1e+06 states, 6e+08 link-states)");
  EXPECT_EQ(failure.kind, MotionCheckFailure::Kind::None);  // no certificate ran
  EXPECT_EQ(report.statesChecked, 0u);
  EXPECT_EQ(workLeft, kFixedFoldWorkLast);  // none of the budget spent
  EXPECT_TRUE(foldFixedCertified(target, 30).ok());
}

// The knots the chord-following fold could not tie (docs/motions.md): Theorem 12's
// placement certifies them within 6k − 3 links.
TEST(MotionFold, FixedFingersFoldTheFigureEightAndTheDoubleCoin) {
  for (const char* name : {"figure-eight", "double-coin-paper"}) {
    const Lift target = paperLift(name);
    auto m = foldFixedCertified(target, 30);
    ASSERT_TRUE(m.ok()) << name << ": " << m.error().message;
    const int k = static_cast<int>(target.code.size() / 2);
    EXPECT_LE(m->links, 6 * k - 3) << name;
    EXPECT_EQ(m->fingersUsed, m->links + 1) << name;
  }
}

// The fixed-finger planner cuts corners too sharp for a rope laid flat, a few rounds. The
// paper layout of 10_78 leaves, after one round, a corner at the limit to rounding (the
// cut's chords turn by exactly the most they may), which the cutter leaves as it is: it
// handed back the
// uncertified lift it was given, without passes, and reading its joints ran past their end
// (a crash, exit 139, found by running every catalog knot through the four motions). The
// rounds now stop there.
TEST(MotionFold, AFixedFoldStopsCuttingCornersWhenNothingIsLeftToCut) {
  const Lift target = paperLift("10_78");
  for (bool fromEnd : {false, true}) {
    auto plan = planFixedFold(target, fromEnd);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    EXPECT_GT(plan->links(), 0u);
  }
}

// Closing a threading narrows its U-turn until the far end of the half circle is where the
// chord's joint belongs: the joint ends exactly at that end, where its distance from the
// pivot has its maximum over the U-turn (the far leg, starting higher, comes back nearer).
// Found by steps, that joint stepped over the last stretch of the half circle near the end
// of the closing and landed far down the far leg: 5_1 on the compact and minimal layouts
// jumped by 0.22 (25 rope radii) within 1e-9 s, and every plan of its fold was refused as
// not continuous. Every threading's phases of those folds now come to their end
// continuously, and the folds certify.
TEST(MotionFold, ClosingAThreadingEndsContinuously) {
  for (bool minimal : {false, true}) {
    const Lift target = compactLift("5_1", minimal);
    const char* layout = minimal ? "minimal" : "compact";
    int closings = 0;
    for (bool fromEnd : {false, true}) {
      auto plan = planFixedFold(target, fromEnd);
      ASSERT_TRUE(plan.ok()) << layout << ": " << plan.error().message;
      auto m = foldFixed(plan.value());
      ASSERT_TRUE(m.ok()) << m.error().message;
      for (const MotionPhase& ph : m->phases) {
        if (ph.caption.rfind("thread the tail", 0) != 0 && ph.caption.rfind("close the thread", 0) != 0) continue;
        closings += ph.caption.rfind("close", 0) == 0;
        const MotionState end = ph.state(1);
        // Approaching the end, every joint comes to its place: within a rope radius at
        // 1e-8 of the phase before it, and at 1e-10.
        for (double before : {1e-8, 1e-10}) {
          const MotionState st = ph.state(1 - before);
          double most = 0;
          for (std::size_t k = 0; k < end.chain.size(); ++k) most = std::max(most, (st.chain[k] - end.chain[k]).norm());
          EXPECT_LT(most, plan->ropeRadius) << layout << ", " << ph.caption << " at 1 - " << before;
        }
        // And nothing jumps within the phase: consecutive states of 2000 are close.
        MotionState prev = ph.state(0);
        double step = 0;
        for (int i = 1; i <= 2000; ++i) {
          const MotionState st = ph.state(i / 2000.0);
          for (std::size_t k = 0; k < st.chain.size(); ++k) step = std::max(step, (st.chain[k] - prev.chain[k]).norm());
          prev = st;
        }
        EXPECT_LT(step, 2 * plan->ropeRadius) << layout << ", " << ph.caption;
      }
      auto cert = certifyMotion(m.value(), 30);
      EXPECT_TRUE(cert.ok()) << layout << (fromEnd ? ", from the end: " : ": ") << cert.error().message;
    }
    EXPECT_GE(closings, 2) << layout;  // the case the test is about
  }
}
