#include <gtest/gtest.h>

#include "core/certificate.hpp"
#include "core/gauss_parser.hpp"
#include "core/motion.hpp"
#include "core/motion_fold.hpp"

using namespace knot::core;

namespace {

// A hand-made overhand diagram: the string 1+ 2- 3+ 1- 2+ 3- with crossings inside
// segments (a star-like trefoil polyline, opened at one edge).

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
  auto r = certifyMotion(m, 24, opt);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("segments 0 and 3"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("come within"), std::string::npos);
}

TEST(MotionCheck, CatchesAStretchedString) {
  std::vector<Eigen::Vector3d> a{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  std::vector<Eigen::Vector3d> b{{0, 0, 0}, {1, 0, 0}, {2.001, 0, 0}};
  auto r = certifyMotion(straightLine(a, b), 24);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("string length changed"), std::string::npos) << r.error().message;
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
  auto r = certifyMotion(m, 24);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("finger 7"), std::string::npos) << r.error().message;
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
