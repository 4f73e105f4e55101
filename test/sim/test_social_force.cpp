// The social force laws one by one, against hand-worked values (docs/people.md).
#include <gtest/gtest.h>

#include <cmath>

#include "tmprl/sim/social_force.hpp"

using namespace tmprl::sim;
using tmprl::world::Vec2;

TEST(SocialForce, DrivingRelaxesTowardThePreferredVelocity) {
  const SocialForceParams p;  // tau = 0.5 s
  // At rest, heading for a target 3 m east at 1.2 m/s: a = (1.2, 0) / 0.5.
  const Vec2 a = drivingAcceleration({0, 0}, {0, 0}, {3, 0}, 1.2, p);
  EXPECT_NEAR(a.x(), 2.4, 1e-12);
  EXPECT_NEAR(a.y(), 0.0, 1e-12);
  // Already at the preferred velocity: no driving force.
  EXPECT_NEAR(drivingAcceleration({0, 0}, {0, 1.2}, {0, 5}, 1.2, p).norm(), 0.0, 1e-12);
  // At the target, the desired velocity is zero: it brakes.
  const Vec2 brake = drivingAcceleration({1, 1}, {0.5, 0}, {1, 1}, 1.2, p);
  EXPECT_NEAR(brake.x(), -1.0, 1e-12);
}

TEST(SocialForce, AnisotropyWeighsWhatIsAheadMore) {
  EXPECT_DOUBLE_EQ(anisotropy({1, 0}, {1, 0}, 0.35), 1.0);    // straight ahead: (1 + cos 0) / 2 = 1
  EXPECT_DOUBLE_EQ(anisotropy({1, 0}, {-1, 0}, 0.35), 0.35);  // behind: lambda
  EXPECT_DOUBLE_EQ(anisotropy({1, 0}, {0, 2}, 0.35), 0.35 + 0.65 * 0.5);
  EXPECT_DOUBLE_EQ(anisotropy({0, 0}, {0, 1}, 0.35), 1.0);  // standing still: all around alike
}

TEST(SocialForce, RepulsionDecaysExponentiallyAwayFromTheOther) {
  SocialForceParams p;
  // Two radii 0.25, centres 1 m apart along x, the other ahead: A exp((0.5 - 1) / B) pointing -x.
  const Vec2 f = discRepulsion({0, 0}, {1, 0}, 0.25, {1, 0}, 0.25, 2.1, 0.3, p);
  EXPECT_NEAR(f.x(), -2.1 * std::exp(-0.5 / 0.3), 1e-12);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
  // Behind, the same distance weighs lambda as much.
  const Vec2 b = discRepulsion({0, 0}, {1, 0}, 0.25, {-1, 0}, 0.25, 2.1, 0.3, p);
  EXPECT_NEAR(b.x(), 0.35 * 2.1 * std::exp(-0.5 / 0.3), 1e-12);
  // Beyond the cutoff it is nothing.
  p.cutoff = 0.4;
  EXPECT_EQ(discRepulsion({0, 0}, {1, 0}, 0.25, {1, 0}, 0.25, 2.1, 0.3, p), Vec2(0, 0));
}

TEST(SocialForce, WallsPushStraightAwayFromTheirNearestPoint) {
  const SocialForceParams p;  // A_w = 10, B_w = 0.1
  const Vec2 f = wallRepulsion({0, 0.45}, 0.25, {0, 0}, p);
  EXPECT_NEAR(f.y(), 10.0 * std::exp((0.25 - 0.45) / 0.1), 1e-12);
  EXPECT_NEAR(f.x(), 0.0, 1e-12);
  EXPECT_GT(wallRepulsion({0, 0.3}, 0.25, {0, 0}, p).y(), f.y());  // closer pushes harder
}

TEST(SocialForce, SpeedIsCappedAboveThePreferredOne) {
  const SocialForceParams p;  // cap 1.3 v0
  const Vec2 v = integrateVelocity({1.0, 0}, {100, 0}, 0.1, 1.0, p);
  EXPECT_NEAR(v.norm(), 1.3, 1e-12);
  const Vec2 slow = integrateVelocity({0.5, 0}, {1, 0}, 0.1, 1.0, p);
  EXPECT_NEAR(slow.x(), 0.6, 1e-12);  // v + a dt under the cap
}
