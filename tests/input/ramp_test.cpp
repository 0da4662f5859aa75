#include "rcvsim/input/ramp.h"

#include <gtest/gtest.h>

namespace rcvsim {
namespace {

// Steps until the ramp reaches `goal`; returns the number of steps taken (capped).
int stepsUntil(Ramp& ramp, int direction, double dt, float goal) {
  for (int step = 1; step <= 10000; ++step) {
    if (ramp.advance(direction, dt) == goal) return step;
  }
  return -1;
}

TEST(Ramp, RisesToExactlyFullInTheRiseTime) {
  Ramp ramp({1.0, 0.5});
  const double dt = 1.0 / 60.0;
  for (int step = 1; step < 60; ++step) {
    ASSERT_LT(ramp.advance(+1, dt), 1.0f) << "full too early, at step " << step;
  }
  EXPECT_EQ(ramp.advance(+1, dt), 1.0f);
  EXPECT_EQ(ramp.advance(+1, dt), 1.0f);  // and stays there
}

TEST(Ramp, RiseIsLinear) {
  Ramp ramp({1.0, 0.5});
  EXPECT_FLOAT_EQ(ramp.advance(+1, 0.25), 0.25f);
  EXPECT_FLOAT_EQ(ramp.advance(+1, 0.25), 0.5f);
}

TEST(Ramp, RiseTimeNotAMultipleOfDtIsReachedWithinOneStep) {
  Ramp ramp({0.5, 0.3});
  const double dt = 0.03;  // 0.5 s is 16.7 steps: full after 17, not after 16
  EXPECT_EQ(stepsUntil(ramp, +1, dt, 1.0f), 17);
}

TEST(Ramp, FallsBackToZeroInTheFallTime) {
  Ramp ramp({1.0, 0.5});
  ramp.advance(+1, 1.0);
  ASSERT_EQ(ramp.value(), 1.0f);
  EXPECT_EQ(stepsUntil(ramp, 0, 1.0 / 60.0, 0.0f), 30);
  EXPECT_EQ(ramp.advance(0, 1.0 / 60.0), 0.0f);
}

TEST(Ramp, NegativeDirectionMirrorsPositive) {
  Ramp ramp({0.5, 0.3});
  EXPECT_EQ(stepsUntil(ramp, -1, 0.01, -1.0f), 50);
  EXPECT_EQ(stepsUntil(ramp, 0, 0.01, 0.0f), 30);
}

TEST(Ramp, OppositeKeyFallsThroughZeroThenRises) {
  Ramp ramp({1.0, 0.5});
  ramp.advance(+1, 1.0);
  // full to zero at the fall rate (0.5 s), then zero to -1 at the rise rate (1.0 s)
  EXPECT_FLOAT_EQ(ramp.advance(-1, 0.25), 0.5f);
  EXPECT_FLOAT_EQ(ramp.advance(-1, 0.25), 0.0f);
  EXPECT_FLOAT_EQ(ramp.advance(-1, 0.5), -0.5f);
  EXPECT_EQ(ramp.advance(-1, 0.5), -1.0f);
}

TEST(Ramp, OneStepAcrossZeroSpendsTheRestOfTheStepRising) {
  Ramp ramp({1.0, 0.5});
  ramp.advance(+1, 0.2);                          // 0.2, which takes 0.1 s to fall
  EXPECT_FLOAT_EQ(ramp.advance(-1, 0.3), -0.2f);  // 0.1 s falling, 0.2 s rising
}

TEST(Ramp, ZeroTimeIsAnInstantJump) {
  Ramp ramp({0.0, 0.0});
  EXPECT_EQ(ramp.advance(+1, 0.001), 1.0f);
  EXPECT_EQ(ramp.advance(-1, 0.001), -1.0f);
  EXPECT_EQ(ramp.advance(0, 0.001), 0.0f);
}

TEST(Ramp, NoTimeNoChange) {
  Ramp ramp({1.0, 0.5});
  EXPECT_EQ(ramp.advance(+1, 0.0), 0.0f);
  EXPECT_EQ(ramp.advance(+1, -1.0), 0.0f);
}

TEST(DeadZone, InsideIsZero) {
  EXPECT_EQ(applyDeadZone(0.0f, 0.15f), 0.0f);
  EXPECT_EQ(applyDeadZone(0.1f, 0.15f), 0.0f);
  EXPECT_EQ(applyDeadZone(-0.15f, 0.15f), 0.0f);
}

TEST(DeadZone, FullDeflectionIsExactlyOne) {
  EXPECT_EQ(applyDeadZone(1.0f, 0.15f), 1.0f);
  EXPECT_EQ(applyDeadZone(-1.0f, 0.15f), -1.0f);
  EXPECT_EQ(applyDeadZone(1.2f, 0.15f), 1.0f);  // overshoot is clamped
}

TEST(DeadZone, JustOutsideIsSmallAndRescaled) {
  const float just_outside = applyDeadZone(0.16f, 0.15f);
  EXPECT_GT(just_outside, 0.0f);
  EXPECT_LT(just_outside, 0.02f);
  EXPECT_NEAR(applyDeadZone(0.575f, 0.15f), 0.5f, 1e-6f);  // halfway between edge and full
  EXPECT_NEAR(applyDeadZone(-0.575f, 0.15f), -0.5f, 1e-6f);
}

TEST(DeadZone, ZeroDeadZoneIsIdentity) {
  EXPECT_EQ(applyDeadZone(0.3f, 0.0f), 0.3f);
}

}  // namespace
}  // namespace rcvsim
