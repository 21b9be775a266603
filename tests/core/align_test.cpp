#include "core/align.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/certificate.hpp"
#include "core/gauss_parser.hpp"
#include "core/random_knots.hpp"

using namespace knot::core;

namespace {

// Checks what ALIGN promises: certified diagram and lift of the same code, the aligned
// crossings' passes on the straight stretch, the stretch on the 3D line at z = 0.
void expectAligned(const AlignedDiagram& a, const WeaveResult& w, const std::string& what) {
  EXPECT_TRUE(a.diagram.certified) << what;
  EXPECT_TRUE(a.lift.certified) << what;
  EXPECT_EQ(a.diagram.code, w.code) << what;
  EXPECT_TRUE(a.method == "algorithm5" || a.method == "straightened") << what;
  EXPECT_EQ(a.segments, a.diagram.segmentCount()) << what;
  EXPECT_EQ(a.segmentBound, 2 * w.code.crossingCount() - 1) << what;
  const Eigen::Vector3d d = a.line[1] - a.line[0];
  ASSERT_GT(d.norm(), 0) << what;
  // Every aligned crossing: its pass point lies on the 3D line (up to rounding).
  for (int label : a.aligned) {
    const auto pos = w.code.positionsOf(label);
    const std::size_t pass = w.end == WeaveEnd::Right ? pos[1] : pos[0];
    const Eigen::Vector2d p = a.diagram.passPoint(pass);
    const Eigen::Vector3d q(p.x(), p.y(), 0);
    const double dist = (q - a.line[0]).cross(d).norm() / d.norm();
    EXPECT_LT(dist, 1e-9 * (1 + d.norm())) << what << " label " << label;
    // And it is between the stretch's ends along the string.
    const PassSite& s = a.diagram.passes[pass];
    EXPECT_GE(s.segment, a.stretchBegin) << what;
    EXPECT_LE(s.segment, a.stretchEnd) << what;
  }
  EXPECT_EQ(a.aligned.size() + a.unaligned.size(), w.sequences[static_cast<std::size_t>(a.sequence)].size());
}

}  // namespace

TEST(Align, RejectsBadInput) {
  const auto rp = knot::test::randomKnot(5, 7);
  auto d = certifyDiagram(rp.code, rp.projection(), "random");
  ASSERT_TRUE(d.ok()) << d.error().message;
  const WeaveResult w = weave(rp.code, WeaveEnd::Right);
  AlignOptions o;
  o.sequence = w.regrasps();
  EXPECT_FALSE(alignDiagram(d.value(), w, o).ok());
  Diagram uncertified = d.value();
  uncertified.certified = false;
  EXPECT_FALSE(alignDiagram(uncertified, w).ok());
  const WeaveResult other = weave(parseGaussCode("1+ 2- 3+ 1- 2+ 3-").value(), WeaveEnd::Right);
  if (other.code != rp.code) {
    EXPECT_FALSE(alignDiagram(d.value(), other).ok());
  }
}

TEST(AlignProperty, RandomDiagramsBothMethods) {
  int straightened = 0, projected = 0, cases = 0;
  for (std::uint32_t seed = 1; seed <= 100; ++seed) {
    const auto rp = knot::test::randomKnot(2 + static_cast<int>(seed % 12), seed);
    auto d = certifyDiagram(rp.code, rp.projection(), "random");
    ASSERT_TRUE(d.ok()) << d.error().message;
    for (WeaveEnd end : {WeaveEnd::Right, WeaveEnd::Left}) {
      const WeaveResult w = weave(rp.code, end);
      if (w.regrasps() == 0) continue;
      for (bool tryProjection : {true, false}) {
        AlignOptions o;
        o.tryAlgorithm5 = tryProjection;
        const std::string what = rp.code.toString() + " from the " + weaveEndName(end);
        auto a = alignDiagram(d.value(), w, o);
        ASSERT_TRUE(a.ok()) << what << ": " << a.error().message;
        expectAligned(a.value(), w, what);
        ++cases;
        (a->method == "straightened" ? straightened : projected)++;
        if (!tryProjection) {
          EXPECT_EQ(a->method, "straightened");
        }
      }
    }
  }
  EXPECT_GT(cases, 150);
  EXPECT_GT(straightened, 0);
}
