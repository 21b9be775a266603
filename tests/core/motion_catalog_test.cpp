// The demo knots are folded with sliding fingers, woven and untangled, and each motion
// passes the motion certificate. (The whole catalog takes minutes with the O(n²)-per-state
// collision check; see docs/motions.md.)
#include <gtest/gtest.h>

#include <iostream>

#include "core/catalog.hpp"
#include "core/layout_paper.hpp"
#include "core/motion_plan.hpp"

using namespace knot::core;

TEST(MotionCatalog, SlidingFoldWeaveAndUntangleAreCertified) {
  int planned = 0, noLayout = 0;
  for (const char* name : {"overhand", "figure-eight", "8_18", "7_1", "6_2"}) {
    auto knot = resolveKnot(name);
    ASSERT_TRUE(knot.ok()) << name;
    auto d = layoutPaper(knot->code.open);
    if (!d) {
      ++noLayout;
      continue;
    }
    for (MotionKind kind : {MotionKind::FoldSliding, MotionKind::Weave, MotionKind::Untangle}) {
      auto p = planMotion(kind, d.value(), 24);
      if (!p && p.error().message.find("no weaving sequence") != std::string::npos) continue;
      ASSERT_TRUE(p.ok()) << name << " " << motionKindName(kind) << ": " << p.error().message;
      EXPECT_GT(p->statesChecked, 0u);
      // The certificate passed, so the least clearance seen is at least a rope diameter.
      EXPECT_GE(p->minClearance, 1.0 - 1e-9) << name << " " << motionKindName(kind);
      ++planned;
    }
  }
  EXPECT_GE(planned, 15);
  std::cout << "certified " << planned << " motions; " << noLayout << " demo knots without a paper layout\n";
}
