// The regulated pure pursuit control laws, one by one, and the controller's states.
#include <gtest/gtest.h>

#include <cmath>

#include "tmprl/planning/pure_pursuit.hpp"

using namespace tmprl::planning;
using tmprl::world::kPi;

// The laws with parameters of the test's own, against numbers worked out by hand.
PursuitParams handParams() {
  PursuitParams p;
  p.desired_speed = 1.0;
  p.lookahead_time = 1.5;
  p.min_lookahead = 0.4;
  p.max_lookahead = 2.0;
  p.min_turn_radius = 0.9;
  p.min_regulated_speed = 0.25;
  p.approach_distance = 1.0;
  p.min_approach_speed = 0.05;
  p.max_linear_accel = 1.0;
  p.stop_buffer = 0.3;
  return p;
}

TEST(PursuitLaws, LookaheadGrowsWithSpeedWithinItsBounds) {
  const PursuitParams p = handParams();
  EXPECT_DOUBLE_EQ(lookaheadDistance(0.0, p), 0.4);   // the floor
  EXPECT_DOUBLE_EQ(lookaheadDistance(0.2, p), 0.4);   // 0.3 m, below the floor
  EXPECT_DOUBLE_EQ(lookaheadDistance(1.0, p), 1.5);   // 1 m/s x 1.5 s
  EXPECT_DOUBLE_EQ(lookaheadDistance(-1.0, p), 1.5);  // reversing looks as far
  EXPECT_DOUBLE_EQ(lookaheadDistance(10.0, p), 2.0);  // the ceiling
}

TEST(PursuitLaws, CurvatureOfTheArcThroughTheTarget) {
  EXPECT_DOUBLE_EQ(pursuitCurvature({{0, 0}, 0.0}, {2, 0}), 0.0);
  EXPECT_NEAR(pursuitCurvature({{0, 0}, 0.0}, {1, 1}), 1.0, 1e-12);    // left: positive
  EXPECT_NEAR(pursuitCurvature({{0, 0}, 0.0}, {1, -1}), -1.0, 1e-12);  // right: negative
  // The same target seen from a rotated, shifted pose.
  EXPECT_NEAR(pursuitCurvature({{1, 1}, kPi / 2}, {0, 2}), 1.0, 1e-12);
}

TEST(PursuitLaws, SpeedIsRegulatedByCurvatureGoalAndObstacles) {
  const PursuitParams p = handParams();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(regulatedSpeed(0.0, 20.0, inf, p), 1.0);
  // A turn of radius 0.5 m, tighter than 0.9 m: 1.0 x 0.5 / 0.9 = 5/9 m/s.
  EXPECT_NEAR(regulatedSpeed(2.0, 20.0, inf, p), 5.0 / 9.0, 1e-12);
  EXPECT_NEAR(regulatedSpeed(-2.0, 20.0, inf, p), 5.0 / 9.0, 1e-12);  // right turns alike
  // Radius 0.02 m would give 0.022 m/s: the floor of 0.25 m/s holds.
  EXPECT_NEAR(regulatedSpeed(50.0, 20.0, inf, p), 0.25, 1e-12);
  // 0.4 m from the goal: 1.0 x 0.4 / 1.0 = 0.4 m/s (the braking curve allows sqrt(0.8) + 0.02).
  EXPECT_NEAR(regulatedSpeed(0.0, 0.4, inf, p), 0.4, 1e-12);
  // 1 cm from it: 0.01 m/s, raised to the approach floor 0.05 m/s.
  EXPECT_NEAR(regulatedSpeed(0.0, 0.01, inf, p), 0.05, 1e-12);
  // 0.425 m free ahead: sqrt(2 x 1.0 x (0.425 - 0.3)) = 0.5 m/s.
  EXPECT_NEAR(regulatedSpeed(0.0, 20.0, 0.425, p), 0.5, 1e-12);
  // An obstacle ahead: zero at the stop buffer, and never more than can be braked.
  EXPECT_DOUBLE_EQ(regulatedSpeed(0.0, 20.0, 0.3, p), 0.0);
  for (double free = p.stop_buffer; free < 3.0; free += 0.1) {
    const double v = regulatedSpeed(0.0, 20.0, free, p);
    EXPECT_LE(stoppingDistance(v, p), free - p.stop_buffer + 1e-9);
    EXPECT_LE(v, regulatedSpeed(0.0, 20.0, free + 0.1, p));
  }
  EXPECT_DOUBLE_EQ(proximityScale(10.0, p), 1.0);
  EXPECT_DOUBLE_EQ(proximityScale(0.0, p), 0.35);  // the default proximity_min_scale
}

TEST(PursuitLaws, RotationInPlaceSaturatesAndStopsOnTarget) {
  const PursuitParams p;
  EXPECT_DOUBLE_EQ(rotateInPlaceSpeed(3.0, p), p.max_rotate_speed);
  EXPECT_DOUBLE_EQ(rotateInPlaceSpeed(-3.0, p), -p.max_rotate_speed);
  EXPECT_DOUBLE_EQ(rotateInPlaceSpeed(0.0, p), 0.0);
  // Small errors: bounded so that the turn can stop in the angle left.
  for (double e : {0.01, 0.05, 0.2}) {
    const double w = rotateInPlaceSpeed(e, p);
    EXPECT_GT(w, 0.0);
    EXPECT_LE(w * w / (2.0 * p.max_angular_accel), e + 1e-12);
  }
  // Errors wrap: just under a full turn left is a small turn right.
  EXPECT_LT(rotateInPlaceSpeed(2 * kPi - 0.1, p), 0.0);
}

TEST(PathTrack, ArcLengthProjectionAndLookahead) {
  const PathTrack t({{0, 0}, {2, 0}, {2, 2}});
  EXPECT_DOUBLE_EQ(t.length(), 4.0);
  EXPECT_TRUE(t.at(3.0).isApprox(Vec2(2, 1)));
  EXPECT_TRUE(t.direction(2.5).isApprox(Vec2(0, 1)));
  double lateral = 0.0;
  EXPECT_NEAR(t.project({1, 0.3}, 0.0, 10.0, &lateral), 1.0, 1e-12);
  EXPECT_NEAR(lateral, 0.3, 1e-12);
  // The window keeps the projection from jumping back along the path.
  EXPECT_GE(t.project({1, 0.3}, 2.5, 10.0), 2.5);
  const Vec2 p(1, 0);
  const Vec2 look = t.lookaheadPoint(p, 1.0, 1.5);
  EXPECT_NEAR((look - p).norm(), 1.5, 1e-9);
  EXPECT_NEAR(look.x(), 2.0, 1e-9);                                  // on the second leg
  EXPECT_TRUE(t.lookaheadPoint(p, 1.0, 50.0).isApprox(Vec2(2, 2)));  // past the end: the end
}

TEST(PathTrack, FreeDistanceIsWhereTheFootprintFirstMeetsAReturn) {
  const PathTrack t({{0, 0}, {5, 0}});
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NEAR(t.freeDistance(0.0, {{2, 0.1}}, 0.3, 10.0), 2.0 - std::sqrt(0.09 - 0.01), 1e-9);
  EXPECT_NEAR(t.freeDistance(1.0, {{2, 0.1}}, 0.3, 10.0), 1.0 - std::sqrt(0.09 - 0.01), 1e-9);
  EXPECT_EQ(t.freeDistance(0.0, {{2, 0.5}}, 0.3, 10.0), inf);   // beside the path
  EXPECT_EQ(t.freeDistance(3.0, {{2, 0.0}}, 0.3, 10.0), inf);   // behind the robot
  EXPECT_EQ(t.freeDistance(0.0, {{4, 0.0}}, 0.3, 2.0), inf);    // beyond the horizon
  EXPECT_EQ(t.freeDistance(0.0, {{0.1, 0.0}}, 0.3, 2.0), 0.0);  // already within reach
  // The nearest of several.
  EXPECT_NEAR(t.freeDistance(0.0, {{4, 0}, {3, 0}, {2.5, 0.2}}, 0.3, 10.0), 2.5 - std::sqrt(0.05), 1e-9);
}

TEST(PurePursuit, TurnsToThePathFollowsItAndEndsOnTheHeading) {
  PurePursuit pp;
  pp.setPath({{0, 0}, {3, 0}}, kPi / 2);
  // Facing backwards: turn in place first.
  PursuitOutput out = pp.compute({{0, 0}, kPi}, {}, {});
  EXPECT_EQ(out.state, PursuitState::RotatingToPath);
  EXPECT_DOUBLE_EQ(out.command.v, 0.0);
  EXPECT_NE(out.command.omega, 0.0);
  // Aligned: drive forward, straight.
  out = pp.compute({{0, 0}, 0.0}, {}, {});
  EXPECT_EQ(out.state, PursuitState::Following);
  EXPECT_GT(out.command.v, 0.0);
  EXPECT_NEAR(out.command.omega, 0.0, 1e-9);
  // Slightly left of the path and heading along it: steer right.
  out = pp.compute({{1, 0.1}, 0.0}, {0.5, 0.0}, {});
  EXPECT_LT(out.command.omega, 0.0);
  // At the goal, heading off by 90 degrees: turn left in place; then reached.
  out = pp.compute({{2.97, 0}, 0.0}, {}, {});
  EXPECT_EQ(out.state, PursuitState::RotatingToGoal);
  EXPECT_GT(out.command.omega, 0.0);
  out = pp.compute({{2.97, 0}, kPi / 2}, {}, {});
  EXPECT_EQ(out.state, PursuitState::Reached);
}

TEST(PurePursuit, AnObstacleOnThePathStopsIt) {
  PurePursuit pp;
  pp.setPath({{0, 0}, {5, 0}}, std::nullopt);
  pp.compute({{0, 0}, 0.0}, {}, {});
  // A return 0.4 m ahead on the path: within footprint + margin + buffer.
  const PursuitOutput out = pp.compute({{1, 0}, 0.0}, {0.5, 0.0}, {{1.4, 0.0}});
  EXPECT_EQ(out.state, PursuitState::Blocked);
  EXPECT_DOUBLE_EQ(out.command.v, 0.0);
  // One beside the path leaves it free.
  EXPECT_EQ(pp.compute({{1, 0}, 0.0}, {0.5, 0.0}, {{1.4, 0.6}}).state, PursuitState::Following);
}
