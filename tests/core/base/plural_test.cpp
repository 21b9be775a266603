#include "core/base/plural.hpp"

#include <gtest/gtest.h>

namespace knot::core {
namespace {

TEST(Plural, OneTakesTheSingular) {
  EXPECT_EQ(counted(1, "pass lies", "passes lie"), "1 pass lies");
  EXPECT_EQ(counted(3, "pass lies", "passes lie"), "3 passes lie");
  EXPECT_EQ(counted(0, "frame"), "0 frames");
  EXPECT_EQ(counted(1, "frame"), "1 frame");
  EXPECT_EQ(counted(2, "re-grasp"), "2 re-grasps");
  EXPECT_EQ(counted(-1, "degree"), "-1 degrees");
}

}  // namespace
}  // namespace knot::core
