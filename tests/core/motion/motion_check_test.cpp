#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <functional>
#include <map>

#include "core/diagram/certificate.hpp"
#include "core/codes/gauss_parser.hpp"
#include "core/motion/motion.hpp"
#include "core/motion/motion_fold.hpp"
#include "core/diagram/polyline_geometry.hpp"

using namespace knot::core;

namespace {

// A hand-made overhand diagram: the string 1+ 2- 3+ 1- 2+ 3- with crossings inside
// segments (a star-like trefoil polyline, opened at one edge).

// A motion of one phase of a second (its states `state`), with rope radius r and
// fingers half as thick, ending untangled.
Motion onePhase(MotionKind kind, double r, std::function<MotionState(double)> state) {
  Motion m;
  m.kind = kind;
  m.ropeRadius = r;
  m.fingerRadius = 0.5 * r;
  m.finalIsUnknot = true;
  MotionPhase ph;
  ph.duration = 1;
  ph.state = std::move(state);
  m.phases.push_back(ph);
  return m;
}

Motion straightLine(std::vector<Eigen::Vector3d> a, std::vector<Eigen::Vector3d> b) {
  Motion m;
  m.kind = MotionKind::FoldSliding;
  m.ropeRadius = 0.05;
  m.fingerRadius = 0.05;
  m.finalIsUnknot = true;
  MotionPhase ph;
  ph.duration = 1;
  ph.state = [a, b](double s) {
    MotionState st;
    for (std::size_t i = 0; i < a.size(); ++i) st.chain.push_back((1 - s) * a[i] + s * b[i]);
    return st;
  };
  m.phases.push_back(ph);
  return m;
}

}  // namespace

TEST(MotionCheck, AcceptsARigidTranslation) {
  std::vector<Eigen::Vector3d> a{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  std::vector<Eigen::Vector3d> b = a;
  for (auto& p : b) p += Eigen::Vector3d(0, 2, 1);
  auto r = certifyMotion(straightLine(a, b), 24);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_GT(r->statesChecked, 24u);  // sub-steps beyond the frames
  // On a straight string, parts four diameters apart along it (the least that counts as
  // non-adjacent) are exactly four diameters apart in space.
  EXPECT_NEAR(r->minClearance, 4.0, 1e-9);
}

TEST(MotionCheck, CatchesASegmentPassingThroughAnother) {
  // Segment 0-1 sweeps across segment 2-3 of the same string.
  std::vector<Eigen::Vector3d> a{{0, -1, 0}, {0, 1, 0}, {3, 1, 0}, {3, 0, -1}, {3, 0, 1}};
  // Move the first segment in x from 0 to 6, through the vertical segment at x = 3.
  std::vector<Eigen::Vector3d> b = a;
  b[0].x() = 6;
  b[1].x() = 6;
  Motion m = straightLine(a, b);
  m.stringLengthFixed = false;
  MotionCheckOptions opt;
  opt.lengthTolerance = 1e9;  // only the collision check is under test
  MotionCheckFailure where;
  auto r = certifyMotion(m, 24, opt, &where);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("segments 0 and 3"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("come within"), std::string::npos);
  // Where it failed, for a planner: the pair, the time, and the two closest points, one
  // on each segment of the failing state, as far apart as the message says.
  EXPECT_EQ(where.kind, MotionCheckFailure::Kind::SelfContact);
  EXPECT_EQ(where.segmentA, 0u);
  EXPECT_EQ(where.segmentB, 3u);
  EXPECT_EQ(where.message, r.error().message);
  EXPECT_EQ(where.ropeRadius, m.ropeRadius);
  ASSERT_EQ(where.points.size(), 2u);
  const MotionState st = m.at(where.t);
  EXPECT_NEAR(pointSegmentDistance(where.points[0], st.chain[0], st.chain[1]), 0.0, 1e-12);
  EXPECT_NEAR(pointSegmentDistance(where.points[1], st.chain[3], st.chain[4]), 0.0, 1e-12);
  const double d = (where.points[0] - where.points[1]).norm();
  EXPECT_LT(d, 2 * m.ropeRadius);
  EXPECT_NEAR(d, segmentSegmentDistance(st.chain[0], st.chain[1], st.chain[3], st.chain[4]), 1e-12);
}

TEST(MotionCheck, CatchesAStretchedString) {
  std::vector<Eigen::Vector3d> a{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  std::vector<Eigen::Vector3d> b{{0, 0, 0}, {1, 0, 0}, {2.001, 0, 0}};
  MotionCheckFailure where;
  auto r = certifyMotion(straightLine(a, b), 24, {}, &where);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("string length changed"), std::string::npos) << r.error().message;
  EXPECT_EQ(where.kind, MotionCheckFailure::Kind::Other);  // no place to name
  EXPECT_TRUE(where.points.empty());
}

TEST(MotionCheck, CatchesALinkStretchedWithFixedFingers) {
  // Total length constant, but two links trade length.
  std::vector<Eigen::Vector3d> a{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  std::vector<Eigen::Vector3d> b{{0, 0, 0}, {1.5, 0, 0}, {2, 0, 0}};
  Motion m = straightLine(a, b);
  m.linkLengthsFixed = true;
  auto r = certifyMotion(m, 24);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("link 0 changed length"), std::string::npos) << r.error().message;
}

TEST(MotionCheck, CatchesAStringThroughAFinger) {
  std::vector<Eigen::Vector3d> a{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  std::vector<Eigen::Vector3d> b = a;
  for (auto& p : b) p.y() += 2;
  Motion m = straightLine(a, b);
  auto inner = m.phases[0].state;
  m.phases[0].state = [inner](double s) {
    MotionState st = inner(s);
    st.fingers.push_back({7, Eigen::Vector3d(1, 1, 0), false});
    return st;
  };
  MotionCheckFailure where;
  auto r = certifyMotion(m, 24, {}, &where);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("finger 7"), std::string::npos) << r.error().message;
  EXPECT_EQ(where.kind, MotionCheckFailure::Kind::Finger);
  EXPECT_EQ(where.finger, 7);
  ASSERT_EQ(where.points.size(), 2u);
  EXPECT_EQ(where.points[0], Eigen::Vector3d(1, 1, 0));  // the finger, then the string's nearest point
  EXPECT_LT((where.points[1] - where.points[0]).norm(), m.ropeRadius + m.fingerRadius);
}

TEST(MotionCheck, FinalFrameMustShowTheTarget) {
  // A straight string cannot show the overhand.
  std::vector<Eigen::Vector3d> a{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  Motion m = straightLine(a, a);
  m.finalIsUnknot = false;
  m.target = parseGaussCode("1+ 2- 3+ 1- 2+ 3-").value();
  auto r = certifyMotion(m, 24);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("does not show"), std::string::npos) << r.error().message;
}

TEST(MotionCheck, UntangledFinalFrameHasNoCrossings) {
  // Projection with a crossing is not untangled.
  std::vector<Eigen::Vector3d> a{{0, 0, 1}, {2, 2, 1}, {2, 0, 0}, {0, 2, -1}};
  auto r = certifyMotion(straightLine(a, a), 24);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("not untangled"), std::string::npos) << r.error().message;
}

// ---- The culled check against the brute force --------------------------------------

#include <random>

#include "core/weave/align.hpp"
#include "core/codes/catalog.hpp"
#include "core/diagram/layout_paper.hpp"
#include "core/diagram/lift.hpp"
#include "core/motion/motion_weave.hpp"
#include "core/weave/weaving.hpp"

namespace {

// Certifies `m` culled and by brute force and expects the same outcome: the same error
// message, or the same report (states checked, minimum clearance; only the number of
// distance tests may differ). Returns the outcome, "ok" or the message; `saved` gets the
// culled distance tests over the brute force's.
std::string culledEqualsBruteForce(const Motion& m, double fps, MotionCheckOptions opt = {},
                                   double* saved = nullptr) {
  opt.cull = true;
  auto culled = certifyMotion(m, fps, opt);
  // Without reusing a batch's broad phase and the last state's tests, every displacement
  // measured at every arc length: the same states and report again.
  MotionCheckOptions fresh = opt;
  fresh.reuse = false;
  auto perState = certifyMotion(m, fps, fresh);
  EXPECT_EQ(culled.ok(), perState.ok());
  if (culled.ok() && perState.ok()) {
    EXPECT_EQ(culled->statesChecked, perState->statesChecked);
    EXPECT_EQ(culled->minClearance, perState->minClearance);
  } else if (!culled.ok() && !perState.ok()) {
    EXPECT_EQ(culled.error().message, perState.error().message);
  }
  // The batches' pairs found anew per batch, not kept for fat boxes: the very same
  // candidates, so the very same tests (their count too).
  MotionCheckOptions anew = opt;
  anew.fatMargin = 0;
  auto perBatch = certifyMotion(m, fps, anew);
  EXPECT_EQ(culled.ok(), perBatch.ok());
  if (culled.ok() && perBatch.ok()) {
    EXPECT_EQ(culled->statesChecked, perBatch->statesChecked);
    EXPECT_EQ(culled->minClearance, perBatch->minClearance);
    EXPECT_EQ(culled->distanceTests, perBatch->distanceTests);
  } else if (!culled.ok() && !perBatch.ok()) {
    EXPECT_EQ(culled.error().message, perBatch.error().message);
  }
  opt.cull = false;
  auto brute = certifyMotion(m, fps, opt);
  EXPECT_EQ(culled.ok(), brute.ok());
  if (!culled.ok() || !brute.ok()) {
    const std::string a = culled.ok() ? "ok" : culled.error().message;
    const std::string b = brute.ok() ? "ok" : brute.error().message;
    EXPECT_EQ(a, b);
    return a;
  }
  EXPECT_EQ(culled->statesChecked, brute->statesChecked);
  EXPECT_EQ(culled->minClearance, brute->minClearance);  // bit for bit
  EXPECT_GT(brute->minClearance, 0);
  EXPECT_LE(culled->distanceTests, brute->distanceTests);
  if (saved) *saved = double(culled->distanceTests) / double(brute->distanceTests);
  return "ok";
}

// A seeded random motion: a random-walk string that bends and moves rigidly, with fingers
// holding some of its vertices (one of them drifting off), a free finger and a post
// crossing its space. Only the collision and grip tests are under test (length is free).
Motion randomMotion(std::uint64_t seed, double ropeRadius) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  // Walks that turn gently; crowded ones (seed % 3 == 0) meet themselves, the others drift
  // along x and stay clear of themselves but not always of the fingers and the post.
  const double drift = seed % 3 == 0 ? 0.0 : 0.4;
  auto walk = [&](int n) {
    std::vector<Eigen::Vector3d> c{Eigen::Vector3d(u(rng) - 8 * drift, u(rng), u(rng))};
    Eigen::Vector3d dir(1, 0, 0);
    for (int i = 1; i < n; ++i) {
      dir = (dir + 0.9 * Eigen::Vector3d(u(rng), u(rng), 0.3 * u(rng))).normalized();
      c.push_back(c.back() + Eigen::Vector3d(drift, 0, 0) + 0.5 * dir);
    }
    return c;
  };
  const int n = 20 + static_cast<int>(rng() % 40);
  auto a = walk(n), b = a;
  for (auto& p : b) p += 0.25 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  const Eigen::Vector3d shift(0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng));
  const Eigen::Vector3d f0(3 * u(rng), u(rng), 0), f1(3 * u(rng), u(rng), 0);
  const double angle = 0.3 * u(rng);
  const int held = static_cast<int>(rng() % n), drifting = static_cast<int>(rng() % n);
  const bool drifts = seed % 5 == 0;
  const Eigen::Vector3d post(3 * u(rng), u(rng), 0);
  return onePhase(MotionKind::Weave, ropeRadius, [=](double s) {
    MotionState st;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle * s, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (int i = 0; i < n; ++i) st.chain.push_back(R * ((1 - s) * a[i] + s * b[i]) + s * shift);
    st.fingers.push_back({0, st.chain[held], true});
    if (drifts) st.fingers.push_back({1, st.chain[drifting] + Eigen::Vector3d(0, 0, 0.5 * s), true});
    st.fingers.push_back({2, (1 - s) * f0 + s * f1, false});
    Fixture fx;
    fx.a = post + Eigen::Vector3d(0, 0, -2);
    fx.b = post + Eigen::Vector3d(0, 0, 2);
    fx.radius = ropeRadius;
    st.fixtures.push_back(fx);
    return st;
  });
}

}  // namespace

TEST(MotionCheckCulled, EqualsBruteForceOnRandomMotions) {
  MotionCheckOptions opt;
  opt.lengthTolerance = 1e9;
  std::map<std::string, int> kinds;
  for (std::uint64_t seed = 1; seed <= 90; ++seed) {
    // Thin to thick ropes: some motions pass every test, others fail at some state.
    const double radius = 0.01 * std::pow(1.1, static_cast<double>(seed % 30));
    const std::string outcome = culledEqualsBruteForce(randomMotion(seed, radius), 12, opt);
    for (const char* k : {"come within", "passes through finger", "holds nothing", "passes through post",
                          "not untangled", "ok"})
      if (outcome == k || outcome.find(k) != std::string::npos) ++kinds[k];
  }
  // Every kind of outcome occurs, so every culled test has been compared.
  for (const char* k :
       {"come within", "passes through finger", "holds nothing", "passes through post", "not untangled"})
    EXPECT_GT(kinds[k], 0) << k;
}

TEST(MotionCheckCulled, EqualsBruteForceOnRealMotions) {
  int compared = 0, failed = 0;
  for (const char* name : {"overhand", "figure-eight", "8_18"}) {
    auto knot = resolveKnot(name);
    ASSERT_TRUE(knot.ok());
    auto d = layoutPaper(knot->code.open);
    ASSERT_TRUE(d.ok()) << name << ": " << d.error().message;
    auto lift = liftPolygonal(d.value());
    ASSERT_TRUE(lift.ok()) << lift.error().message;
    auto fold = foldSliding(lift.value());
    ASSERT_TRUE(fold.ok());
    double saved = 1;
    EXPECT_EQ(culledEqualsBruteForce(fold.value(), 24, {}, &saved), "ok") << name;
    // The culling does cull: on the 15 links of 8_18 most pairs are never measured.
    if (std::string(name) == "8_18") {
      EXPECT_LT(saved, 0.5);
    }
    // The same fold with a rope too thick for the target fails at some state.
    FoldOptions thick;
    thick.ropeRadius = 4 * fold->ropeRadius;
    const std::string outcome = culledEqualsBruteForce(foldSliding(lift.value(), thick).value(), 24);
    EXPECT_NE(outcome, "ok") << name;
    failed += outcome != "ok";
    const WeaveResult w = weaveBest(knot->code.open);
    auto aligned = alignDiagram(d.value(), w);
    ASSERT_TRUE(aligned.ok()) << aligned.error().message;
    EXPECT_EQ(culledEqualsBruteForce(weaveMotion(aligned.value(), w).value(), 24), "ok") << name;
    EXPECT_EQ(culledEqualsBruteForce(untangleMotion(aligned.value(), w).value(), 24), "ok") << name;
    compared += 4;
  }
  EXPECT_EQ(compared, 12);
  EXPECT_EQ(failed, 3);
}

// The fixed fingers' fold moves a long tail of links and fingers at once, for many
// states (the motion whose certificate costs most): culled, with the batches' pairs kept
// across batches (fat boxes), it decides as the brute force does; and with a rope too
// thick for it, it fails at the same state with the same message.
TEST(MotionCheckCulled, EqualsBruteForceOnAFixedFingerFold) {
  auto knot = resolveKnot("figure-eight");
  ASSERT_TRUE(knot.ok());
  auto d = layoutPaper(knot->code.open);
  ASSERT_TRUE(d.ok()) << d.error().message;
  auto lift = liftPolygonal(d.value());
  ASSERT_TRUE(lift.ok()) << lift.error().message;
  auto plan = planFixedFold(lift.value(), false);
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  auto fold = foldFixed(plan.value());
  ASSERT_TRUE(fold.ok()) << fold.error().message;
  double saved = 1;
  EXPECT_EQ(culledEqualsBruteForce(fold.value(), 24, {}, &saved), "ok");
  EXPECT_LT(saved, 0.5);  // most pairs are never measured
  Motion thick = fold.value();
  thick.ropeRadius *= 3;
  thick.fingerRadius *= 3;
  const std::string outcome = culledEqualsBruteForce(thick, 24);
  EXPECT_NE(outcome.find("come within"), std::string::npos) << outcome;
}

namespace {

// A seeded random zigzag: links of 5 to 14 rope radii (about the window a holding
// finger is exempt within, 8.5 radii, so the windows cut them), corners from `sharpest`
// degrees to straight, bending into other corners and turning as a whole while a finger
// holds every joint or a point inside the link after it (a little off the string). The corners near 14.5
// degrees are where a bound of adjacent segments (minGap sin(phi) against a diameter)
// decides, and those near the least distance so far decide against the minimum.
Motion zigzagMotion(std::uint64_t seed, double sharpest) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const double r = 0.01;
  const int n = 8 + static_cast<int>(rng() % 24);
  std::vector<double> length(n), turn0(n), turn1(n), tilt(n);
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i) {
    length[i] = r * (5 + 9 * u(rng));
    // The interior angle at a joint is pi - |turn|: a sharp corner (sharpest to 40
    // degrees) at one joint in five, else a gentle one, turning left and right in turn so
    // that the string goes on.
    auto corner = [&]() { return (u(rng) < 0.2 ? sharpest + (40 - sharpest) * u(rng) : 120 + 60 * u(rng)) * pi / 180; };
    const double side = i % 2 ? 1 : -1;
    turn0[i] = side * (pi - corner());
    turn1[i] = side * (pi - corner());
    tilt[i] = 0.6 * (u(rng) - 0.5);
  }
  std::vector<Eigen::Vector3d> offset(n + 1);
  for (auto& o : offset) o = 0.4 * r * Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
  std::vector<double> along(n + 1, 0.0);
  for (auto& w : along) w = u(rng) < 0.5 ? 0.0 : u(rng);
  const double spin = 0.5 * (u(rng) - 0.5);
  return onePhase(MotionKind::FoldFixed, r, [=](double s) {
    MotionState st;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(spin * s, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    double heading = 0;
    st.chain.push_back(p);
    for (int i = 0; i < n; ++i) {
      if (i > 0) heading += (1 - s) * turn0[i] + s * turn1[i];
      p += length[i] * Eigen::Vector3d(std::cos(heading), std::sin(heading), tilt[i]).normalized();
      st.chain.push_back(p);
    }
    for (auto& q : st.chain) q = R * q;
    // At a joint, or (one finger in two) inside the link after it: the grip inside a link,
    // a sharp corner after it.
    for (int j = 0; j <= n; ++j) {
      const Eigen::Vector3d at = j < n && along[j] > 0 ? st.chain[j] + along[j] * (st.chain[j + 1] - st.chain[j])
                                                      : st.chain[j];
      st.fingers.push_back({j, at + offset[j], true});
    }
    return st;
  });
}

}  // namespace

// The culled check decides some tests by a bound instead of a distance (testsBounded):
// a pair of adjacent segments whose counted parts are provably farther apart than both the
// diameter and the least distance so far, a holding finger's segments beyond its window,
// and a finger near the joint of its only two candidate segments. On zigzags whose corners come near those bounds, culled and brute force give
// the same outcome (the same failing pair, or the same minimum bit for bit), so every
// bound that decided held: a bound too optimistic would pass a corner the brute force
// fails, or keep a minimum from being lowered.
TEST(MotionCheckCulled, BoundedTestsDecideAsTheBruteForce) {
  MotionCheckOptions opt;
  opt.lengthTolerance = 1e9;  // the links bend only, but the test is of the clearances
  int passed = 0, failedCorner = 0, failedFinger = 0;
  std::size_t bounded = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    // Sharpest corners of 8 to 30 degrees: some below 14.5 (8 radii times sin(phi) under
    // a diameter), so the corner fails; others just above.
    const double sharpest = 8 + static_cast<double>(seed % 12) * 2;
    const Motion m = zigzagMotion(seed, sharpest);
    const std::string outcome = culledEqualsBruteForce(m, 12, opt);
    if (outcome == "ok" || outcome.find("not untangled") != std::string::npos) ++passed;  // every state passed
    int a = -1, b = -1;
    if (std::sscanf(outcome.c_str(), "motion certificate (fold-fixed): at t = %*s s%*[^:]: segments %d and %d", &a, &b) ==
            2 &&
        b <= a + 2)
      ++failedCorner;  // at a sharp corner: segments next to each other, or to one between
    if (outcome.find("finger") != std::string::npos) ++failedFinger;
    auto culled = certifyMotion(m, 12, opt);
    MotionCheckOptions brute = opt;
    brute.cull = false;
    auto all = certifyMotion(m, 12, brute);
    if (all.ok()) {
      EXPECT_EQ(all->testsBounded, 0u);
    }  // the brute force measures every test
    if (culled.ok()) bounded += culled->testsBounded;
  }
  EXPECT_GT(passed, 10);
  EXPECT_GT(failedCorner, 5);
  EXPECT_GT(bounded, 1000u);  // the bounds did decide, on the motions that passed
  RecordProperty("failed_finger", failedFinger);
}

// One corner, moving rigidly: its two links' parts four diameters from the joint along
// them are 8 r sin(phi) apart. Just over a diameter it passes with that minimum, which
// the bound cannot give (it is not above the minimum), just under it fails at the corner:
// culled as by brute force.
TEST(MotionCheckCulled, ACornerAtTheBoundDecidesAsTheBruteForce) {
  const double r = 0.01, critical = std::asin(0.25);  // 8 r sin(phi) = 2 r
  for (double phi : {critical * (1 + 1e-6), critical * (1 - 1e-6), 2 * critical}) {
    const Eigen::Vector3d v(0, 0, 0), a = 12 * r * Eigen::Vector3d(1, 0, 0),
                          b = 12 * r * Eigen::Vector3d(std::cos(phi), std::sin(phi), 0);
    std::vector<Eigen::Vector3d> c0{a, v, b}, c1 = c0;
    for (auto& p : c1) p += Eigen::Vector3d(0.1, 0.05, 0.02);
    Motion m = straightLine(c0, c1);
    m.ropeRadius = r;
    m.fingerRadius = 0.5 * r;
    const std::string outcome = culledEqualsBruteForce(m, 12);
    if (phi < critical) {
      EXPECT_NE(outcome.find("segments 0 and 1 of the string come within"), std::string::npos) << outcome;
    } else {
      EXPECT_EQ(outcome, "ok");
      auto rep = certifyMotion(m, 12);
      ASSERT_TRUE(rep.ok());
      EXPECT_NEAR(rep->minClearance, 4 * std::sin(phi), 1e-9);
    }
  }
}

// A finger grips a link 0.01 from its start, 0.04 before a corner that closes from 60 to
// 3 degrees: the link after it comes back past the finger. Its part beyond the finger's
// window (8.5 rope radii from the grip along the string) starts 0.045 past the corner,
// about 0.0055 from the finger at the end: through it. The bound on that part (at least
// 0.085 - 2 x 0.04 = 0.005 from the grip) is below the finger's reach, so it is measured,
// and the check fails as by brute force, after its first state (which is brute force).
TEST(MotionCheckCulled, AGripBeforeASharpCornerDecidesAsTheBruteForce) {
  const double r = 0.01, pi = std::acos(-1.0);
  const Motion m = onePhase(MotionKind::FoldFixed, r, [pi](double s) {
    const double phi = (60 - 57 * s) * pi / 180;
    MotionState st;
    st.chain = {Eigen::Vector3d(-0.05, 0, 0), Eigen::Vector3d(0, 0, 0),
                0.15 * Eigen::Vector3d(-std::cos(phi), std::sin(phi), 0)};
    st.fingers.push_back({0, Eigen::Vector3d(-0.04, 0, 0), true});
    return st;
  });
  const std::string outcome = culledEqualsBruteForce(m, 12);
  EXPECT_NE(outcome.find("segment 1 passes through finger 0"), std::string::npos) << outcome;
  EXPECT_EQ(outcome.find("t = 0 s"), std::string::npos) << outcome;  // not in the first state
}
