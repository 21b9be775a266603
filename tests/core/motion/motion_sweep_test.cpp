// Every motion for codes off the catalog: a fixed, seeded set of random realizable codes
// from 5 to 40 crossings of every family of tests/support's generator (walks and long
// segments in the disk, chains in the cube; both ends in the exterior cell), each planned
// through the pipeline as `knotbench motion` plans it, without a layout and with
// `--layout compact` and `--layout minimal` (fewer codes). Every one must certify (the
// planners change the target where a certificate fails; docs/motions.md), and the final
// frame must show the target code, checked here again in exact arithmetic. The longer
// sweep, to 100 crossings, is tests/bench/motion_sweep (docs/motions.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "core/diagram/certificate.hpp"
#include "core/motion/motion_fold.hpp"
#include "core/pipeline/pipeline.hpp"
#include "support/random_knots.hpp"

using namespace knot::core;

namespace {

std::vector<Eigen::Vector2d> projection(const std::vector<Eigen::Vector3d>& chain) {
  std::vector<Eigen::Vector2d> xy;
  for (const auto& p : chain) xy.emplace_back(p.x(), p.y());
  return xy;
}

// Whether the chain shows `code`: its projection is a diagram of it and the chain a lift
// of that diagram (exact predicates); the reason if not.
std::string shows(const GaussCode& code, const std::vector<Eigen::Vector3d>& chain) {
  auto d = certifyDiagram(code, projection(chain), "sweep");
  if (!d) return d.error().message;
  auto l = certifyLift(d.value(), chain, "sweep");
  return l ? "" : l.error().message;
}

// A motion kind, and the layout given to the pipeline (none: the pipeline's choice, as
// `knotbench motion` without --layout).
using SweepParam = std::tuple<MotionKind, std::optional<LayoutMethod>>;

class MotionSweep : public testing::TestWithParam<SweepParam> {};

// The plans of the compact and minimal layouts that are refused (exit 2), with a word of
// the reason each gives. None today: the minimal layout of the 8-crossing walk of seed 1
// put crossings 3 and 6 within 3e-4 of its size of each other, nearly on one strand, and
// fold-fixed, weave and untangle were refused ("too close for a rope of real thickness")
// until the minimal layout kept crossings clear of third strands (docs/diagrams.md). The
// test fails if a listed plan certifies, or if any other plan fails.
struct ExpectedRefusal {
  const char* label;
  LayoutMethod layout;
  MotionKind kind;
  const char* reason;
};
const std::vector<ExpectedRefusal>& expectedRefusals() {
  static const std::vector<ExpectedRefusal> list = {};
  return list;
}

TEST_P(MotionSweep, EveryRandomCodeCertifiesAndEndsAtItsCode) {
  const auto [kind, layout] = GetParam();
  // Without a layout, 5 to 40 crossings; on the compact layout to 20, on the minimal one
  // (at most kMinimalMaxCrossings) 5 and 8. Fixed fingers cost the most: one code per
  // family and size; the others two (one on the compact and minimal layouts).
  const std::vector<int> sizes = !layout                             ? std::vector<int>{5, 10, 20, 30, 40}
                                 : *layout == LayoutMethod::Compact ? std::vector<int>{5, 10, 20}
                                                                    : std::vector<int>{5, 8};
  const int perFamily = kind == MotionKind::FoldFixed || layout ? 1 : 2;
  const auto cases = knot::test::sweepCases(sizes, perFamily);
  ASSERT_EQ(cases.size(), sizes.size() * 3u * perFamily);
  std::vector<std::string> failures;
  for (const knot::test::SweepCase& c : cases) {
    const knot::test::RandomKnot knot = knot::test::randomKnot(c);
    ASSERT_EQ(knot.code.crossingCount(), c.crossings) << c.label();
    BuildSpec spec;
    spec.knot.code = knot.code;
    spec.knot.text = knot.code.toString();
    spec.layout.method = layout;
    auto m = planMotionFor(spec, MotionSpec{kind, 30});
    const auto expected = std::find_if(expectedRefusals().begin(), expectedRefusals().end(), [&](const ExpectedRefusal& e) {
      return layout && e.layout == *layout && e.kind == kind && c.label() == e.label;
    });
    if (expected != expectedRefusals().end()) {
      if (m) {
        failures.push_back(c.label() + ": certifies, but is listed as refused");
      } else if (m.error().kind != ErrorKind::Refused || m.error().message.find(expected->reason) == std::string::npos) {
        failures.push_back(c.label() + ": refused for another reason: " + m.error().message.substr(0, 300));
      }
      continue;
    }
    if (!m) {
      failures.push_back(c.label() + (m.error().kind == ErrorKind::Internal ? " (a bug): " : ": ") +
                         m.error().message.substr(0, 300));
      continue;
    }
    if (layout) {
      EXPECT_EQ(m->build.layout, *layout) << c.label();
    }
    const PlannedMotion& p = m->planned;
    const Motion& mo = p.motion;
    EXPECT_EQ(mo.kind, kind);
    EXPECT_EQ(mo.target, knot.code) << c.label();
    EXPECT_GE(p.minClearance, 1.0 - 1e-9) << c.label();
    // The try on the layout kept succeeded (a fixed fold tries several layouts and keeps
    // the fewest links, so it need not be the last try).
    EXPECT_TRUE(std::any_of(m->attempts.begin(), m->attempts.end(),
                            [&](const Attempt& a) { return a.layout == m->build.layout && a.succeeded; }))
        << c.label();
    const std::vector<Eigen::Vector3d> first = mo.at(0).chain, last = mo.at(mo.duration()).chain;
    if (kind == MotionKind::Untangle) {
      // From the target to a string without crossings.
      EXPECT_EQ(shows(knot.code, first), "") << c.label();
      EXPECT_EQ(shows(GaussCode(), last), "") << c.label();
    } else {
      EXPECT_EQ(shows(knot.code, last), "") << c.label();
    }
    if (kind == MotionKind::Weave || kind == MotionKind::Untangle) {
      EXPECT_EQ(mo.regrasps, p.weaveRegrasps) << c.label();
    }
    if (kind == MotionKind::FoldSliding) {
      EXPECT_EQ(mo.fingersUsed, static_cast<int>(p.target.vertices.size())) << c.label();
    }
  }
  EXPECT_TRUE(failures.empty()) << failures.size() << " of " << cases.size() << " do not certify:\n"
                                << [&] {
                                     std::string s;
                                     for (const std::string& f : failures) s += "  " + f + "\n";
                                     return s;
                                   }();
}

INSTANTIATE_TEST_SUITE_P(
    Motions, MotionSweep,
    testing::Combine(testing::Values(MotionKind::FoldSliding, MotionKind::FoldFixed, MotionKind::Weave,
                                     MotionKind::Untangle),
                     testing::Values(std::optional<LayoutMethod>(), std::optional(LayoutMethod::Compact),
                                     std::optional(LayoutMethod::Minimal))),
    [](const testing::TestParamInfo<SweepParam>& info) {
      std::string name = motionKindName(std::get<0>(info.param));
      const auto& layout = std::get<1>(info.param);
      name += std::string("_on_") + (layout ? layoutMethodName(*layout) : "any_layout");
      for (char& ch : name)
        if (ch == '-') ch = '_';
      return name;
    });

}  // namespace

// A motion the planners cannot find is a refusal on the input's side (exit 2), never a
// bug: fixed fingers on a 100-crossing code, on one layout (no last resort), would need a
// rope too thin for their motion (the proof's flips swing the whole unplaced tail; more
// certified states than kFixedFoldStatesMost). The refusal names the reason and the last
// try's failure, and every try is recorded. (Without a layout the last resort certifies
// it: below.)
TEST(MotionSweepLimits, AFixedFoldOfAHundredCrossingsIsRefusedWithItsReason) {
  const knot::test::RandomKnot knot = knot::test::randomKnot({knot::test::RandomFamily::Walk, 100, 1});
  BuildSpec spec;
  spec.knot.code = knot.code;
  spec.knot.text = knot.code.toString();
  spec.layout.method = LayoutMethod::Balanced;
  auto m = planMotionFor(spec, MotionSpec{MotionKind::FoldFixed, 30});
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().kind, ErrorKind::Refused) << m.error().message;
  EXPECT_EQ(m.error().message.rfind("fold-fixed: no certified motion found in 1 try (no change of the target left "
                                    "to try: the failure names no place to make room at); the last try, [as laid out] "
                                    "fold-fixed: the rope the diagram allows (radius ",
                                    0),
            0u)
      << m.error().message;
  EXPECT_NE(m.error().message.find("certified states (more than 3e+05): too thin for its motion"), std::string::npos)
      << m.error().message;
  // The other motions of the same code certify.
  auto weave = planMotionFor(spec, MotionSpec{MotionKind::Weave, 30});
  EXPECT_TRUE(weave.ok()) << weave.error().message;
}

namespace {

// The fixed-finger fold of seed 1 of `family` at 100 crossings as `knotbench motion CODE
// --motion fold-fixed` plans it (no layout), expected from the last resort: certified,
// ending at the code, and the one certified try the last resort's (", larger bounds").
std::optional<MotionBuild> lastResortFoldOfAHundred(knot::test::RandomFamily family) {
  const knot::test::RandomKnot knot = knot::test::randomKnot({family, 100, 1});
  BuildSpec spec;
  spec.knot.code = knot.code;
  spec.knot.text = knot.code.toString();
  auto m = planMotionFor(spec, MotionSpec{MotionKind::FoldFixed, 30});
  EXPECT_TRUE(m.ok()) << m.error().message;
  if (!m.ok()) return std::nullopt;
  const Motion& motion = m->planned.motion;
  EXPECT_EQ(shows(knot.code, motion.at(motion.duration()).chain), "");
  for (const Attempt& a : m->attempts)
    if (a.succeeded) {
      EXPECT_TRUE(a.motion.has_value());
      if (a.motion) {
        EXPECT_NE(a.motion->change.find(", larger bounds"), std::string::npos) << a.motion->change;
      }
    }
  EXPECT_EQ(std::count_if(m->attempts.begin(), m->attempts.end(), [](const Attempt& a) { return a.succeeded; }), 1);
  return std::move(m).value();
}

}  // namespace

// Where no layout certifies a fixed fold within the bounds, the last resort certifies a
// plan they left out (within kFixedFoldWorkLast): the box code of 100 crossings, refused
// before it ("too many links to certify"), folds with its 616 links (about 20 s of CPU).
TEST(MotionSweepLimits, AFixedFoldOfAHundredCrossingsOverTheBoundsCertifiesAsALastResort) {
  const auto m = lastResortFoldOfAHundred(knot::test::RandomFamily::Box);
  ASSERT_TRUE(m);
  const Motion& motion = m->planned.motion;
  EXPECT_EQ(motion.links, 616);
  EXPECT_GT(m->planned.statesChecked * static_cast<double>(motion.links), kFixedFoldWork);
  // The first pass's refusals are kept among the tries, and the last resort's, which say
  // so: one of them certified, and no try of the first pass did.
  EXPECT_TRUE(std::any_of(m->attempts.begin(), m->attempts.end(), [](const Attempt& a) {
    return !a.succeeded && a.failure.find("too many links to certify") != std::string::npos;
  }));
}

// A fixed fold's plan of many links is not certified (kFixedFoldWork): on this
// 10-crossing walk the minimal layout's first plan has 963 links and about 1.7e5 states
// (its certificate ran for minutes); the plan from the other end certifies instead, and
// without a layout the pipeline keeps the fewest links of the layouts that certify.
TEST(MotionSweepLimits, AFixedFoldLeavesOutAPlanOfTooManyLinksAndCertifiesAnother) {
  const knot::test::RandomKnot knot = knot::test::randomKnot({knot::test::RandomFamily::Walk, 10, 1});
  ASSERT_EQ(knot.code.toString(), "1- 1+ 2- 3- 4- 5- 6- 2+ 7+ 8+ 9+ 10+ 5+ 4+ 8- 7- 3+ 6+ 10- 9-");
  BuildSpec spec;
  spec.knot.code = knot.code;
  spec.knot.text = knot.code.toString();
  spec.layout.method = LayoutMethod::Minimal;
  auto minimal = planMotionFor(spec, MotionSpec{MotionKind::FoldFixed, 30});
  ASSERT_TRUE(minimal.ok()) << minimal.error().message;
  const int minimalLinks = minimal->planned.motion.links;
  EXPECT_LT(minimalLinks, 100);
  EXPECT_LE(minimal->planned.statesChecked * static_cast<double>(minimalLinks), 2 * kFixedFoldWork);
  spec.layout.method.reset();
  auto any = planMotionFor(spec, MotionSpec{MotionKind::FoldFixed, 30});
  ASSERT_TRUE(any.ok()) << any.error().message;
  EXPECT_LE(any->planned.motion.links, minimalLinks);
  EXPECT_EQ(shows(knot.code, any->planned.motion.at(any->planned.motion.duration()).chain), "");
  // The minimal layout was tried with the other layouts: certified, or stopped because
  // its next plan could not beat the fold found first (planning comes before certifying).
  EXPECT_TRUE(std::any_of(any->attempts.begin(), any->attempts.end(), [](const Attempt& a) {
    return a.layout == LayoutMethod::Minimal &&
           (a.succeeded || a.failure.rfind("fold-fixed: the next plan to certify has ", 0) == 0);
  }));
}

// The walk of 100 crossings, too thin for the bounds of the first pass, is certified by the
// last resort within its budget (kFixedFoldWorkLast): its plan of least work, 734 links and
// about 10^6 states (about 45 s of CPU, the benchmark's BM_PlanMotion/1/100/0).
TEST(MotionSweepLimits, TheWalkOfAHundredCrossingsFoldsWithFixedFingersAsALastResort) {
  const auto m = lastResortFoldOfAHundred(knot::test::RandomFamily::Walk);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->planned.motion.links, 734);
  EXPECT_EQ(m->planned.statesChecked, 1020592u);
}
