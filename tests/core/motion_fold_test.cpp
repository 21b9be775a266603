#include "core/motion_fold.hpp"

#include <gtest/gtest.h>

#include "core/certificate.hpp"
#include "core/gauss_parser.hpp"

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

TEST(MotionFold, FixedFingersFoldTheOverhandCertified) {
  Lift target = overhandLift();
  auto m = foldFixedCertified(target, 24);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_TRUE(m->linkLengthsFixed);
  EXPECT_EQ(m->fingersUsed, m->links + 1);
  // Every finger holds its point for the whole motion.
  for (double t : {0.0, 0.5 * m->duration(), m->duration()})
    for (const auto& f : m->at(t).fingers) EXPECT_TRUE(f.holding);
  MotionState s0 = m->at(0);
  // Straight at the start: all joints on one line.
  const Eigen::Vector3d d = (s0.chain.back() - s0.chain.front()).normalized();
  for (const auto& p : s0.chain) EXPECT_LT(((p - s0.chain.front()) - d * d.dot(p - s0.chain.front())).norm(), 1e-9);
}

