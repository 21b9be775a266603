#include "app/exec/interrupt.hpp"

#include <gtest/gtest.h>

namespace knot::app {
namespace {

TEST(Interrupt, TheFlagLastsWhileAGuardLivesAndEndsWithTheLast) {
  {
    InterruptGuard outer;
    EXPECT_FALSE(interruptRequested());
    {
      InterruptGuard inner;  // a render inside a script's run: made after the request it clears
      requestInterrupt();
      EXPECT_TRUE(interruptRequested());
    }
    EXPECT_TRUE(interruptRequested());  // the outer guard's render stops too
  }
  // No guard left: a later render in the same process starts clean.
  EXPECT_FALSE(interruptRequested());
}

}  // namespace
}  // namespace knot::app
