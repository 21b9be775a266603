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

#include "core/catalog.hpp"
#include "core/layout_balanced.hpp"
#include "core/layout_paper.hpp"
#include "core/motion_plan.hpp"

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
        // Paper §5.5: a weave shows one re-grasp per weaving sequence (m of Algorithm 4).
        if (kind == MotionKind::Weave) {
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

TEST(MotionCatalog, SqueezedAlignmentsAreWovenOnTheReadableOne) {
  // 5_2's straightened ALIGN configuration is too tight for a rope in both layouts; the
  // readable one (relaxed with the drag line pinned) certifies. The double coin certifies
  // on the plain one, which is tried first, and keeps it.
  for (const char* name : {"5_2", "double-coin-paper"}) {
    auto knot = resolveKnot(name);
    ASSERT_TRUE(knot.ok()) << name;
    auto paper = layoutPaper(knot->code.open);
    ASSERT_TRUE(paper.ok()) << name << ": " << paper.error().message;
    for (MotionKind kind : {MotionKind::Weave, MotionKind::Untangle}) {
      auto p = planMotion(kind, paper.value(), 30);
      ASSERT_TRUE(p.ok()) << name << " " << motionKindName(kind) << ": " << p.error().message;
      EXPECT_EQ(p->relaxedAlign, std::string(name) == "5_2") << name << " " << motionKindName(kind);
      EXPECT_GE(p->minClearance, 1.0 - 1e-9);
    }
  }
}
