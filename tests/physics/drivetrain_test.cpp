#include "tcva/physics/drivetrain.h"

#include <gtest/gtest.h>

namespace tcva::physics {
namespace {

TEST(Drivetrain, OpenDifferentialIsLimitedByTheWeakerWheel) {
  AxleInput in;
  in.demand = 20;
  in.traction_left = 2;   // ice
  in.traction_right = 18; // dirt
  AxleOutput out = split_axle(in);
  EXPECT_DOUBLE_EQ(out.force_left, 2);
  EXPECT_DOUBLE_EQ(out.force_right, 2);
  EXPECT_TRUE(out.slip);
}

TEST(Drivetrain, LockedDifferentialPassesTheExcessToTheGrippingWheel) {
  AxleInput in;
  in.demand = 20;
  in.traction_left = 2;
  in.traction_right = 18;
  in.locked = true;
  AxleOutput out = split_axle(in);
  EXPECT_DOUBLE_EQ(out.force_left, 2);
  EXPECT_DOUBLE_EQ(out.force_right, 18);
  EXPECT_FALSE(out.slip);
  in.demand = 30;
  EXPECT_TRUE(split_axle(in).slip);
}

TEST(Drivetrain, EvenGripSplitsEvenlyAndDoesNotSlip) {
  for (bool locked : {false, true}) {
    AxleInput in;
    in.demand = -10;
    in.traction_left = in.traction_right = 9;
    in.locked = locked;
    AxleOutput out = split_axle(in);
    EXPECT_DOUBLE_EQ(out.force_left, -5);
    EXPECT_DOUBLE_EQ(out.force_right, -5);
    EXPECT_FALSE(out.slip);
  }
}

TEST(Drivetrain, LockCouplingOpposesWheelSpeedDifference) {
  AxleInput in;
  in.demand = 4;
  in.traction_left = in.traction_right = 20;
  in.locked = true;
  in.speed_left = 1.0;   // left wheel faster: turning right
  in.speed_right = 0.8;
  in.lock_coupling = 100;
  AxleOutput out = split_axle(in);
  EXPECT_LT(out.force_left, 2);
  EXPECT_GT(out.force_right, 2);
  EXPECT_NEAR(out.force_left + out.force_right, 4, 1e-12);
}

// the deficit is what locking changes: on split grip open delivers twice the weaker wheel's limit and
// locked the sum of both; on even grip the two deliver the same
TEST(Drivetrain, TheDeficitDiffersBetweenOpenAndLockedOnSplitGripOnly) {
  AxleInput in;
  in.demand = 60;
  in.traction_left = 5;
  in.traction_right = 45;
  EXPECT_DOUBLE_EQ(split_axle(in).deficit, 50);
  in.locked = true;
  EXPECT_DOUBLE_EQ(split_axle(in).deficit, 10);
  in.traction_right = 5;
  EXPECT_DOUBLE_EQ(split_axle(in).deficit, 50);
  in.locked = false;
  EXPECT_DOUBLE_EQ(split_axle(in).deficit, 50);
  in.demand = -8;  // within the grip, backwards: nothing is missing
  EXPECT_DOUBLE_EQ(split_axle(in).deficit, 0);
}

TEST(Drivetrain, MotorForceFallsWithSpeedAndBrakesAtZeroThrottle) {
  EXPECT_DOUBLE_EQ(motor_force(1, 0, 60, 7.5), 60);
  EXPECT_DOUBLE_EQ(motor_force(1, 7.5, 60, 7.5), 0);
  EXPECT_LT(motor_force(0, 2, 60, 7.5), 0);
  EXPECT_DOUBLE_EQ(motor_force(5, 0, 60, 7.5), 60) << "throttle is clamped";
}

}  // namespace
}  // namespace tcva::physics
