#include <gtest/gtest.h>

#include "tmprl/sim/diff_drive.hpp"

using namespace tmprl::sim;
using namespace tmprl::world;

TEST(DiffDrive, KinematicsRoundTrip) {
  RobotModel m;
  const Twist t{0.4, 0.7};
  const Twist back = bodyTwist(wheelTargets(t, m), m);
  EXPECT_NEAR(back.v, 0.4, 1e-12);
  EXPECT_NEAR(back.omega, 0.7, 1e-12);
}

TEST(DiffDrive, SpeedLimitKeepsCurvature) {
  RobotModel m;
  const Twist t{5.0, 2.0};  // far beyond the wheel limit
  const WheelSpeeds w = wheelTargets(t, m);
  EXPECT_NEAR(std::max(std::abs(w.left), std::abs(w.right)), m.max_wheel_speed, 1e-12);
  const Twist got = bodyTwist(w, m);
  EXPECT_NEAR(got.omega / got.v, t.omega / t.v, 1e-12);
}

TEST(DiffDrive, AccelerationLimitRampsWheels) {
  RobotModel m;
  DiffDriveBase base(m);
  base.command(m.maxLinearSpeed(), 0.0);
  const double dt = 0.01;
  base.update(dt);
  EXPECT_NEAR(base.wheels().left, m.max_wheel_accel * dt, 1e-12);
  // Reaches top speed after max_wheel_speed / max_wheel_accel seconds, not before.
  const int steps_needed = static_cast<int>(std::ceil(m.max_wheel_speed / (m.max_wheel_accel * dt)));
  for (int i = 1; i < steps_needed - 1; ++i) base.update(dt);
  EXPECT_LT(base.twist().v, m.maxLinearSpeed());
  for (int i = 0; i < 5; ++i) base.update(dt);
  EXPECT_NEAR(base.twist().v, m.maxLinearSpeed(), 1e-12);
}

TEST(DiffDrive, TurnInPlace) {
  RobotModel m;
  DiffDriveBase base(m);
  base.command(0.0, 1.0);
  for (int i = 0; i < 200; ++i) base.update(0.01);
  EXPECT_NEAR(base.twist().v, 0.0, 1e-12);
  EXPECT_NEAR(base.twist().omega, 1.0, 1e-12);
  EXPECT_NEAR(base.wheels().left, -base.wheels().right, 1e-12);
}
