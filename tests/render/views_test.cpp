// Standard views without GL: where fingers grasp a polygonal and a smooth lift.
#include <gtest/gtest.h>

#include "core/codes/catalog.hpp"
#include "core/diagram/layout_paper.hpp"
#include "core/diagram/lift.hpp"
#include "render/views.hpp"

namespace knot::render {
namespace {

TEST(Views, FingersGraspTheDiagramsVerticesOfEitherLift) {
  // The paper layout of the overhand: its corners carry crossings, the case that once
  // broke the smooth lift's certificate.
  auto knot = core::resolveKnot("overhand");
  ASSERT_TRUE(knot.ok());
  auto d = core::layoutPaper(knot->code.open);
  ASSERT_TRUE(d.ok()) << d.error().message;
  auto polygonal = core::liftPolygonal(*d);
  auto smooth = core::liftSmooth(*d);
  ASSERT_TRUE(polygonal.ok()) << polygonal.error().message;
  ASSERT_TRUE(smooth.ok()) << smooth.error().message;
  EXPECT_GT(smooth->vertices.size(), d->vertices.size());  // subdivided
  for (const core::Lift* lift : {&*polygonal, &*smooth}) {
    const auto grasps = graspPoints(*lift);
    ASSERT_EQ(grasps.size(), d->vertices.size()) << lift->method;
    for (std::size_t i = 0; i < grasps.size(); ++i)
      EXPECT_LT((grasps[i].head<2>() - d->vertices[i]).norm(), 1e-12) << lift->method << " vertex " << i;
  }
}

}  // namespace
}  // namespace knot::render
