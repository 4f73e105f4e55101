// Robots of a fleet driving at once (docs/fleet.md, "Right of way"): two robots meeting head-on in
// a corridor one robot wide, and in a doorway, both reach their goals, the one after the other in
// the fleet's order giving way; nobody drives into anybody.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "support/test_helpers.hpp"
#include "tmprl/rng.hpp"

#include "tmprl/planning/fleet_navigator.hpp"
#include "tmprl/world/world_loader.hpp"

using namespace tmprl;
using namespace tmprl::planning;
using world::Pose2;
using world::Vec2;

namespace {

// Two rooms 6 m x 6 m joined by a corridor 8 m long whose free width is 0.8 m: one robot wide.
const char* kCorridor = R"(
walls:
  - [0, 0, 6, 0]
  - [6, 0, 6, 2.55]
  - [6, 2.55, 14, 2.55]
  - [14, 2.55, 14, 0]
  - [14, 0, 20, 0]
  - [20, 0, 20, 6]
  - [20, 6, 14, 6]
  - [14, 6, 14, 3.45]
  - [14, 3.45, 6, 3.45]
  - [6, 3.45, 6, 6]
  - [6, 6, 0, 6]
  - [0, 6, 0, 0]
regions:
  - {name: west, rect: [0, 0, 6, 6]}
  - {name: corridor, rect: [6, 2.55, 14, 3.45]}
  - {name: east, rect: [14, 0, 20, 6]}
landmarks:
  - {name: west_end, pose: [2, 3, 180]}
  - {name: east_end, pose: [18, 3, 0]}
)";

// The shared two rooms (10 m x 6 m, split at x = 5) with no door in their 1 m doorway, one robot wide.
const std::string kDoorway = tmprl::test::twoRoomsDoorwayText();

// What n seeded head-on crossings gave: alpha from the west room to the east one, beta the other
// way, each from and to a point drawn in its room (x within `room` of the ends, y in [1.5, 4.5]).
struct Crossings {
  int reached = 0, blocked = 0, other = 0;
  int moving_touches = 0, touches = 0;
  int alpha_gave_way = 0, beta_gave_way = 0;
  double giving_way_time = 0.0;  // beta's
  double slowest = 0.0;
};

Crossings crossings(const std::string& world_text, double west_x, double east_x, int n, std::uint64_t seed0) {
  Crossings c;
  for (int i = 0; i < n; ++i) {
    const std::uint64_t seed = seed0 + static_cast<std::uint64_t>(i);
    Rng rng(seed);
    auto west = [&] { return Vec2(west_x + rng.uniform(-1.0, 1.0), rng.uniform(1.5, 4.5)); };
    auto east = [&] { return Vec2(east_x + rng.uniform(-1.0, 1.0), rng.uniform(1.5, 4.5)); };
    const Vec2 a0 = west(), b0 = east(), a1 = east(), b1 = west();
    char robots[256];
    std::snprintf(robots, sizeof robots,
                  "robots:\n  - {name: alpha, start: {pose: [%.3f, %.3f, 0]}}\n"
                  "  - {name: beta, start: {pose: [%.3f, %.3f, 180]}}\n",
                  a0.x(), a0.y(), b0.x(), b0.y());
    const world::WorldSpec spec = world::parseWorld(world_text + robots, "crossing.yaml", ".");
    sim::World world(spec, seed, {});
    MotionPlanner planner(spec, seed);
    FleetNavigator fleet(world, planner);
    const auto results =
        fleet.navigate({NavGoal{{a1, 0.0}, false, std::nullopt}, NavGoal{{b1, 0.0}, false, std::nullopt}});
    for (const auto& r : results) {
      if (r->outcome != NavOutcome::Reached)
        std::printf("  seed %llu: %s at %.1f s, at (%.2f, %.2f)\n", static_cast<unsigned long long>(seed),
                    toString(r->outcome), r->sim_time, r->final_pose.position.x(),
                    r->final_pose.position.y());
      c.reached += r->outcome == NavOutcome::Reached ? 1 : 0;
      c.blocked += r->outcome == NavOutcome::Blocked ? 1 : 0;
      c.other += r->outcome != NavOutcome::Reached && r->outcome != NavOutcome::Blocked ? 1 : 0;
      c.slowest = std::max(c.slowest, r->sim_time);
    }
    c.alpha_gave_way += results[0]->gave_way;
    c.beta_gave_way += results[1]->gave_way;
    c.giving_way_time += results[1]->giving_way_time;
    for (const auto& t : world.robotTouches()) {
      ++c.touches;
      c.moving_touches += t.a_moving || t.b_moving ? 1 : 0;
    }
  }
  return c;
}

// A hundred crossings: every goal reached, robot 1 the one that gives way, nobody driving into anybody.
void expectEveryCrossingEndsAtItsGoals(const char* where, const Crossings& c) {
  std::printf(
      "%s: %d reached, %d blocked, %d other; beta gave way %d times (%.0f s), alpha %d; %d touches "
      "(%d by a moving robot); slowest %.1f s\n",
      where, c.reached, c.blocked, c.other, c.beta_gave_way, c.giving_way_time, c.alpha_gave_way, c.touches,
      c.moving_touches, c.slowest);
  EXPECT_EQ(c.reached, 200);
  EXPECT_EQ(c.moving_touches, 0);
  EXPECT_EQ(c.alpha_gave_way, 0) << "robot 0 has the right of way";
  EXPECT_GE(c.beta_gave_way, 50) << "the robots met";
}

}  // namespace

TEST(FleetNavigator, AHundredSeededHeadOnCrossingsInACorridorOneRobotWideAllEndAtTheirGoals) {
  expectEveryCrossingEndsAtItsGoals("corridor", crossings(kCorridor, 2.5, 17.5, 100, 100));
}

TEST(FleetNavigator, AHundredSeededHeadOnCrossingsThroughADoorwayAllEndAtTheirGoals) {
  expectEveryCrossingEndsAtItsGoals("doorway", crossings(kDoorway, 2.0, 8.0, 100, 200));
}

// A door with a closer (shut 1 s after the sweep is clear) stays open for the robot close behind:
// beta follows alpha through it, and finds it open (the synergy of a door another opened).
TEST(FleetNavigator, ACloserHoldsTheDoorForTheRobotCloseBehind) {
  const std::string text = kDoorway +
                           "doors:\n"
                           "  - {name: door, between: [west, east], center: [5, 3], yaw: 90, width: 1.0,\n"
                           "     open_time: {mean: 1, stddev: 0}, closes_after: 1}\n"
                           "robots:\n"
                           "  - {name: alpha, start: {pose: [3, 3, 0]}}\n"
                           "  - {name: beta, start: {pose: [1.2, 3, 0]}}\n";
  const world::WorldSpec spec = world::parseWorld(text, "door.yaml", ".");
  ASSERT_EQ(spec.doors[0].model, world::DoorModel::Hinge);
  sim::World world(spec, 3, {});
  MotionPlanner planner(spec, 3);
  world.requestOpen(0);
  while (!world.doorOpen(0)) world.step();
  FleetNavigator fleet(world, planner);
  fleet.start(0, NavGoal{{{8.5, 2.0}, 0.0}, false, std::nullopt});
  fleet.start(1, NavGoal{{{8.5, 4.0}, 0.0}, false, std::nullopt});
  bool open_as_beta_crossed = false, shut_after = false;
  double beta_x = world.robotPose(1).position.x();
  std::vector<std::optional<NavResult>> results(2);
  while (fleet.driving()) {
    for (auto& [robot, result] : fleet.step()) results[robot] = result;
    const double x = world.robotPose(1).position.x();
    if (beta_x < 5.0 && x >= 5.0) open_as_beta_crossed = world.doorOpen(0);
    beta_x = x;
  }
  for (int i = 0; i < 1000 && !shut_after; ++i) {
    world.step();
    shut_after = world.leafState(0) == sim::LeafState::Shut;
  }
  ASSERT_TRUE(results[0] && results[1]);
  EXPECT_EQ(results[0]->outcome, NavOutcome::Reached);
  EXPECT_EQ(results[1]->outcome, NavOutcome::Reached);
  EXPECT_TRUE(open_as_beta_crossed) << "the closer waited for beta";
  EXPECT_TRUE(shut_after) << "and shut behind it";
}

// A robot that stands on another's way, one robot wide (working at a door, say), is waited for as
// people are: the robot behind queues (the jam timeout runs, not the stuck timeout) and drives on
// once the way is clear, here after 25 s.
TEST(FleetNavigator, ARobotQueuesBehindARobotThatStandsInItsWay) {
  const world::WorldSpec spec = world::parseWorld(std::string(kCorridor) +
                                                      "robots:\n  - {name: alpha, start: {pose: [11, 3, "
                                                      "0]}}\n  - {name: beta, start: {pose: [3, 3, 0]}}\n",
                                                  "queue.yaml", ".");
  sim::World world(spec, 1, {});
  MotionPlanner planner(spec, 1);
  FleetNavigator fleet(world, planner);
  fleet.start(1, NavGoal{{Vec2(17, 3), 0.0}, false, std::nullopt});
  std::optional<NavResult> beta;
  bool alpha_there = true;
  while (fleet.driving()) {
    if (alpha_there && world.time() >= 25.0) {
      EXPECT_LT(world.robotPose(1).position.x(), 10.5) << "beta passed alpha in a corridor one robot wide";
      world.teleportRobot(0, Pose2{Vec2(-100, -100), 0.0});  // alpha leaves
      alpha_there = false;
    }
    for (auto& [robot, result] : fleet.step()) beta = result;
  }
  ASSERT_TRUE(beta.has_value());
  EXPECT_EQ(beta->outcome, NavOutcome::Reached) << "at " << beta->sim_time << " s";
  EXPECT_GT(beta->sim_time, 25.0);
  EXPECT_TRUE(world.robotTouches().empty());
}
