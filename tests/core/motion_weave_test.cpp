#include "core/motion_weave.hpp"

#include <gtest/gtest.h>

#include "core/certificate.hpp"
#include "core/gauss_parser.hpp"

using namespace knot::core;

namespace {

// The overhand drawn with four segments (crossings inside segments), certified.
Diagram overhandDiagram() {
  auto g = parseGaussCode("1+ 2- 3+ 1- 2+ 3-").value();
  auto d = certifyDiagram(g, {{-2, 2}, {5, 3}, {1, 0}, {2, 4}, {2, 0}}, "hand");
  EXPECT_TRUE(d.ok()) << (d.ok() ? "" : d.error().message);
  return d.value();
}

struct Prepared {
  WeaveResult weave;
  AlignedDiagram aligned;
};

Prepared prepare() {
  Diagram d = overhandDiagram();
  Prepared p;
  p.weave = weaveBest(d.code);
  auto a = alignDiagram(d, p.weave);
  EXPECT_TRUE(a.ok()) << (a.ok() ? "" : a.error().message);
  p.aligned = a.value();
  return p;
}

}  // namespace

TEST(MotionWeave, WeavesTheOverhandWithOneRegrasp) {
  Prepared p = prepare();
  auto m = weaveMotion(p.aligned, p.weave);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->regrasps, 1);
  // Ends exactly at the aligned lift.
  MotionState end = m->at(m->duration());
  ASSERT_EQ(end.chain.size(), p.aligned.lift.vertices.size());
  auto cert = certifyMotion(m.value(), 24);
  ASSERT_TRUE(cert.ok()) << cert.error().message;
  // The captions name the stages.
  EXPECT_NE(m->captionAt(0).find("warp"), std::string::npos);
  EXPECT_NE(m->captionAt(m->duration()).find("weft"), std::string::npos);
}

TEST(MotionWeave, UntanglesTheOverhand) {
  Prepared p = prepare();
  auto m = untangleMotion(p.aligned, p.weave);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_TRUE(m->finalIsUnknot);
  auto cert = certifyMotion(m.value(), 24);
  ASSERT_TRUE(cert.ok()) << cert.error().message;
  // The rod is gone at the end and present during the pull.
  EXPECT_TRUE(m->at(m->duration()).fixtures.empty());
  EXPECT_EQ(m->at(0.5 * m->duration()).fixtures.size(), 1u);
}
