// Every catalog knot is folded with sliding fingers and with fixed fingers, woven and
// untangled, and each motion passes the motion certificate, or fails as the documented
// list below (and docs/motions.md) says, for the reason it gives. The layout is the
// paper's, or the balanced one where the paper's fails (or does not exist), as the table
// in docs/motions.md is made (tests/scripts/motion_table.py).
#include <gtest/gtest.h>

#include <iostream>
#include <set>
#include <sstream>
#include <vector>

#include <Eigen/Geometry>

#include "core/weave/align.hpp"
#include "core/codes/catalog.hpp"
#include "core/diagram/layout_balanced.hpp"
#include "core/diagram/layout_paper.hpp"
#include "core/motion/motion_fold.hpp"
#include "core/motion/motion_plan.hpp"
#include "core/motion/motion_weave.hpp"
#include "core/weave/weaving.hpp"
#include "test_support.hpp"

using namespace knot::core;

namespace {

// A knot and motion known not to certify, why, and a phrase the failure must contain.
struct ExpectedFailure {
  const char* knot;
  const char* motion;
  const char* phrase;
  const char* reason;
};

// None at present: the seven codes whose straightened ALIGN configuration squeezed part of
// the diagram against the drag line (5_2, 7_2, 7_3, 7_4, 7_5, 7_6, 8_17: weave, untangle)
// certify on ALIGN's readable result, which planMotion tries second.
const std::vector<ExpectedFailure> kExpectedFailures = {};

const ExpectedFailure* expectedFailure(const std::string& knot, const std::string& motion) {
  for (const ExpectedFailure& e : kExpectedFailures)
    if (knot == e.knot && motion == e.motion) return &e;
  return nullptr;
}

}  // namespace

TEST(MotionCatalog, EveryKnotFoldedBothWaysWovenAndUntangledIsCertifiedOrAnExpectedFailure) {
  std::set<std::string> failedAsExpected;
  int certified = 0;
  for (const CatalogEntry& entry : builtinCatalog()) {
    auto knot = resolveKnot(entry.name);
    ASSERT_TRUE(knot.ok()) << entry.name;
    auto paper = layoutPaper(knot->code.open);
    auto balanced = layoutBalanced(knot->code.open);
    ASSERT_TRUE(paper.ok() || balanced.ok()) << entry.name << ": no layout";
    for (MotionKind kind : {MotionKind::FoldSliding, MotionKind::FoldFixed, MotionKind::Weave, MotionKind::Untangle}) {
      const std::string motion = motionKindName(kind);
      std::string errors;
      bool ok = false;
      for (const Result<Diagram>* d : {&paper, &balanced}) {
        if (!d->ok()) continue;
        auto p = planMotion(kind, d->value(), 30);
        if (!p) {
          errors += (errors.empty() ? "" : " | ") + d->value().method + ": " + p.error().message;
          continue;
        }
        EXPECT_GT(p->statesChecked, 0u);
        // The certificate passed, so the least clearance seen is at least a rope diameter.
        EXPECT_GE(p->minClearance, 1.0 - 1e-9) << entry.name << " " << motion;
        EXPECT_EQ(p->motion.kind, kind);
        // Theorem 12's proof adds at most two links per link of the arc it folds, so a
        // target of S links folds with at most 3S (6k − 3 when S = 2k − 1).
        if (kind == MotionKind::FoldFixed) {
          EXPECT_LE(p->motion.links, 3 * (static_cast<int>(p->target.vertices.size()) - 1)) << entry.name;
        }
        // Paper §5.5: a weave shows one re-grasp per weaving sequence (m of Algorithm 4);
        // §6: an untangle pulls each sequence out and re-grasps after each pull.
        if (kind == MotionKind::Weave || kind == MotionKind::Untangle) {
          EXPECT_EQ(p->motion.regrasps, p->weaveRegrasps) << entry.name;
        }
        ok = true;
        break;
      }
      const ExpectedFailure* expected = expectedFailure(entry.name, motion);
      if (ok) {
        ++certified;
        EXPECT_EQ(expected, nullptr)
            << entry.name << " " << motion
            << " now certifies: take it off the expected failures (and docs/motions.md)";
        continue;
      }
      ASSERT_NE(expected, nullptr) << entry.name << " " << motion << " fails unexpectedly: " << errors;
      EXPECT_NE(errors.find(expected->phrase), std::string::npos)
          << entry.name << " " << motion << " fails otherwise than listed (" << expected->reason
          << "): " << errors;
      failedAsExpected.insert(entry.name + std::string(" ") + motion);
    }
  }
  // Every listed failure was met (a knot leaving the catalog must leave the list too).
  for (const ExpectedFailure& e : kExpectedFailures)
    EXPECT_TRUE(failedAsExpected.count(e.knot + std::string(" ") + e.motion)) << e.knot << " " << e.motion;
  const int total = 4 * static_cast<int>(builtinCatalog().size());
  EXPECT_EQ(certified + static_cast<int>(failedAsExpected.size()), total);
  std::cout << "certified " << certified << " of " << total << " motions; " << failedAsExpected.size()
            << " expected failures\n";
}

namespace {

// A chain's rope radius relative to its size (the diagonal of its bounding box).
double ropeShare(double radius, const std::vector<Eigen::Vector3d>& chain) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : chain) box.extend(p);
  return radius / box.diagonal().norm();
}

}  // namespace

TEST(MotionCatalog, WeavesOnTheAlignResultWithTheThickerRope) {
  // planMotion weaves and untangles on ALIGN's readable result first when it carries a
  // rope 1.5 times as thick (relative to its size) as the plain result, else on the plain
  // one; the other if that fails.
  // - 5_2: the straightening squeezes the diagram against the drag line; the readable
  //   result gives the rope room.
  // - the catalog double coin on the balanced layout: the plain result carries a rope of
  //   0.18 % of its size, the readable one 1.25 %.
  // - the overhand: the plain result's rope is as thick as the readable one's, so the
  //   plain geometry is kept.
  struct Case {
    const char* knot;
    bool paper;
    bool readable;
  };
  for (const Case& c : {Case{"5_2", true, true}, Case{"double-coin", false, true}, Case{"3_1", true, false}}) {
    auto knot = resolveKnot(c.knot);
    ASSERT_TRUE(knot.ok()) << c.knot;
    auto d = c.paper ? layoutPaper(knot->code.open) : layoutBalanced(knot->code.open);
    ASSERT_TRUE(d.ok()) << c.knot << ": " << d.error().message;
    const WeaveResult w = weaveBest(d->code);
    auto plain = alignDiagram(d.value(), w);
    ASSERT_TRUE(plain.ok()) << c.knot;
    const double plainShare = ropeShare(suggestedRopeRadius(plain->lift.vertices), plain->lift.vertices);
    for (MotionKind kind : {MotionKind::Weave, MotionKind::Untangle}) {
      auto p = planMotion(kind, d.value(), 30);
      ASSERT_TRUE(p.ok()) << c.knot << " " << motionKindName(kind) << ": " << p.error().message;
      EXPECT_EQ(p->relaxedAlign, c.readable) << c.knot << " " << motionKindName(kind);
      EXPECT_GE(p->minClearance, 1.0 - 1e-9);
      const double share = ropeShare(p->motion.ropeRadius, p->target.vertices);
      if (std::string(c.knot) == "double-coin") {
        EXPECT_GT(share, 5 * plainShare) << motionKindName(kind);
      } else if (!c.readable) {
        EXPECT_NEAR(share, plainShare, 1e-12) << c.knot << " " << motionKindName(kind);
      }
    }
  }
}

// 10_121 of the shared table (cut 0) on the paper's layout: its weave as laid out fails
// the certificate (the arm meets the warp while laying it). The planner does not give up:
// it changes the target where the certificate failed (flattened, then spread around the
// failing pair), every try recorded with what it changed and why the one before failed,
// until the weave certifies; the untangle, §6's pulls, likewise.
TEST(MotionCatalog, ChangesTheTargetWhereTheCertificateFailedUntilTheMotionCertifies) {
  const std::string code = knot::test::sharedOpenCode("10_121");
  if (code.empty()) GTEST_SKIP() << "no shared knot table";
  auto knot = resolveKnot(code);
  ASSERT_TRUE(knot.ok()) << knot.error().message;
  auto d = layoutPaper(knot->code.open);
  ASSERT_TRUE(d.ok()) << d.error().message;
  for (MotionKind kind : {MotionKind::Weave, MotionKind::Untangle}) {
    std::vector<MotionAttempt> log;
    auto p = planMotion(kind, d.value(), 30, &log);
    ASSERT_TRUE(p.ok()) << motionKindName(kind) << ": " << p.error().message;
    ASSERT_GE(log.size(), 2u) << motionKindName(kind);
    EXPECT_EQ(p->attempts.size(), log.size());
    EXPECT_FALSE(log.front().succeeded);
    EXPECT_EQ(log.front().change, "as laid out");
    EXPECT_NE(log.front().failure.find("motion certificate (" + std::string(motionKindName(kind)) + "): at t = "),
              std::string::npos)
        << log.front().failure;
    for (std::size_t i = 0; i + 1 < log.size(); ++i) {
      EXPECT_FALSE(log[i].succeeded);
      EXPECT_FALSE(log[i].failure.empty());
      EXPECT_NE(log[i + 1].change, "as laid out") << i;  // every later try changed something
    }
    EXPECT_TRUE(log.back().succeeded);
    EXPECT_TRUE(log.back().failure.empty());
    // The certified try was spread around the place an earlier one failed.
    EXPECT_GT(p->localSpreads, 0) << motionKindName(kind);
    EXPECT_EQ(p->localSpreads, log.back().localSpreads);
    bool spreadAround = false;
    for (const MotionAttempt& a : log) spreadAround = spreadAround || a.change.rfind("spread around target segment", 0) == 0;
    EXPECT_TRUE(spreadAround);
    EXPECT_GE(p->minClearance, 1.0 - 1e-9);
    EXPECT_EQ(p->motion.regrasps, p->weaveRegrasps);
    if (kind == MotionKind::Untangle) {
      EXPECT_EQ(p->untangleMethod, "reverse-weave");
    }
  }
  // The pull-through (the string pulled out along its own path) certifies on its own on
  // the same code's readable ALIGN configuration: the planner's last resort for an
  // untangle whose pulls fail.
  const WeaveResult w = weaveBest(d->code);
  AlignOptions readable;
  readable.readable = true;
  auto a = alignDiagram(d.value(), w, readable);
  ASSERT_TRUE(a.ok()) << a.error().message;
  auto through = untanglePullThrough(a.value(), w);
  ASSERT_TRUE(through.ok()) << through.error().message;
  EXPECT_TRUE(through->finalIsUnknot);
  EXPECT_EQ(through->regrasps, 1);
  auto cert = certifyMotion(through.value(), 30);
  ASSERT_TRUE(cert.ok()) << cert.error().message;
  EXPECT_GE(cert->minClearance, 1.0 - 1e-9);
}

// The weave's default feed line (behind the first link, rising) passes within a rope
// diameter of 10_26's loop; the feed then turns to the clearest direction and the weave
// certifies on the balanced layout (the paper's fails for this code).
TEST(MotionCatalog, WeaveFeedTurnsAwayFromTheLoopItFeeds) {
  const std::string code = knot::test::sharedOpenCode("10_26");
  if (code.empty()) GTEST_SKIP() << "no shared knot table";
  auto knot = resolveKnot(code);
  ASSERT_TRUE(knot.ok()) << knot.error().message;
  EXPECT_FALSE(layoutPaper(knot->code.open).ok());
  auto d = layoutBalanced(knot->code.open);
  ASSERT_TRUE(d.ok()) << d.error().message;
  auto p = planMotion(MotionKind::Weave, d.value(), 30);
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(p->motion.regrasps, p->weaveRegrasps);
  EXPECT_GE(p->minClearance, 1.0 - 1e-9);
  // The string waits straight on the feed line: its start is not on the default line.
  const MotionState start = p->motion.at(0);
  const std::vector<Eigen::Vector3d>& A = p->target.vertices;
  const bool fromEnd = weaveBest(d->code).end == WeaveEnd::Left;
  const Eigen::Vector3d a0 = fromEnd ? A.back() : A.front(), a1 = fromEnd ? A[A.size() - 2] : A[1];
  const Eigen::Vector3d tail = fromEnd ? start.chain.back() : start.chain.front();
  const Eigen::Vector3d fallback = ((a0 - a1).normalized() + Eigen::Vector3d(0, 0, 0.5)).normalized();
  EXPECT_LT((tail - a0).normalized().dot(fallback), 1 - 1e-6);
}
