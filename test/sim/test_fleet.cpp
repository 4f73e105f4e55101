// Several robots in one world (docs/fleet.md): each drives on its own, every lidar sees the other
// robots, touches between robots are counted with who moved into whom, a robot in a leaf's sweep
// holds the leaf, people keep clear of every robot; and a world of one robot is as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "support/test_helpers.hpp"
#include "tmprl/sim/world.hpp"

using namespace tmprl::sim;
using namespace tmprl::world;
using tmprl::test::twoRoomsFleet;

namespace {

// Two robots in the west room, alpha at home (2, 3) facing east, beta 2 m ahead of it.
WorldSpec alphaAndBeta(const std::string& extra = "") {
  return twoRoomsFleet(extra +
                       "robots:\n"
                       "  - {name: alpha, start: {landmark: home}}\n"
                       "  - {name: beta, start: {pose: [4, 3, 180]}}\n");
}

// The range of the ray nearest straight ahead.
double ahead(const LidarScan& s) {
  int best = 0;
  for (int i = 0; i < static_cast<int>(s.ranges.size()); ++i)
    if (std::abs(wrapAngle(s.angleOf(i))) < std::abs(wrapAngle(s.angleOf(best)))) best = i;
  return s.ranges[best];
}

// Over `steps` steps, the least distance from a person's body to robot `robot`'s centre.
double closestPersonOver(World& world, int robot, int steps) {
  double closest = 1e9;
  for (int i = 0; i < steps; ++i) {
    world.step();
    for (const PersonState& p : world.people())
      if (p.present)
        closest = std::min(closest, (p.position - world.robotPose(robot).position).norm() - p.radius);
  }
  return closest;
}

}  // namespace

TEST(Fleet, EachRobotIsABodyThatDrivesOnItsOwnCommands) {
  World world(alphaAndBeta(), 1, {});
  ASSERT_EQ(world.robotCount(), 2);
  EXPECT_EQ(world.robotName(1), "beta");
  EXPECT_EQ(world.robotIndex("beta"), 1);
  EXPECT_EQ(world.robotIndex("gamma"), -1);
  EXPECT_EQ(world.robotPose(1).position, Vec2(4, 3));
  world.command(1, 0.0, 1.0);  // beta turns on the spot; alpha stands
  world.stepFor(1.0);
  EXPECT_EQ(world.robotPose(0).position, Vec2(2, 3));
  EXPECT_GT(world.robotPose(1).yaw - (-kPi), 0.5) << "beta turned";
  EXPECT_NEAR((world.robotPose(1).position - Vec2(4, 3)).norm(), 0.0, 1e-6);
  world.teleportRobot(1, {{3, 1.5}, 0.0});
  EXPECT_EQ(world.robotPose(1).position, Vec2(3, 1.5));
  EXPECT_EQ(world.robotPose().position, Vec2(2, 3)) << "the one-robot API is robot 0's";
}

TEST(Fleet, EveryLidarSeesTheOtherRobots) {
  WorldConfig config;
  config.lidar_noise = false;
  World world(alphaAndBeta(), 1, config);
  world.stepFor(0.1);
  // Alpha's lidar sees beta's body 2 m ahead (its near side, a radius short), beta sees alpha.
  const double r = world.spec().robot.footprint_radius;
  EXPECT_NEAR(ahead(world.scan(0)), 2.0 - r, 0.02);
  EXPECT_NEAR(ahead(world.scan(1)), 2.0 - r, 0.02);
  // With beta out of the way, alpha sees the closed door at x = 5 (3 m, less half its thickness).
  world.teleportRobot(1, {{3, 1}, 0.0});
  const LidarScan clear = world.scanNow(0);
  EXPECT_NEAR(ahead(clear), 3.0 - 0.5 * world.spec().doors[0].thickness, 0.01);
}

TEST(Fleet, ATouchBetweenRobotsIsCountedWithWhoMovedIntoWhom) {
  World world(alphaAndBeta(), 1, {});
  world.command(0, 0.5, 0.0);  // alpha drives into beta, which stands
  for (int i = 0; i < 600 && world.robotTouches().empty(); ++i) world.step();
  ASSERT_EQ(world.robotTouches().size(), 1u);
  const RobotTouch& t = world.robotTouches()[0];
  EXPECT_EQ(t.a, 0);
  EXPECT_EQ(t.b, 1);
  EXPECT_TRUE(t.a_moving);
  EXPECT_FALSE(t.b_moving);
  bool saw_beta = false;
  for (const Contact& c : world.robotContacts(0, 0.01)) saw_beta |= c.with == "robot:beta";
  EXPECT_TRUE(saw_beta);
  // Held against beta, the touch goes on: still one event.
  world.stepFor(1.0);
  EXPECT_EQ(world.robotTouches().size(), 1u);
  // Apart, then beta drives into the standing alpha: a second touch, beta's.
  world.command(0, 0.0, 0.0);
  world.teleportRobot(0, {{2, 3}, 0.0});
  world.stepFor(0.2);
  world.command(1, 0.5, 0.0);
  for (int i = 0; i < 600 && world.robotTouches().size() < 2; ++i) world.step();
  ASSERT_EQ(world.robotTouches().size(), 2u);
  EXPECT_FALSE(world.robotTouches()[1].a_moving);
  EXPECT_TRUE(world.robotTouches()[1].b_moving);
  world.reset();
  EXPECT_TRUE(world.robotTouches().empty());
  EXPECT_EQ(world.robotPose(1).position, Vec2(4, 3)) << "reset puts every robot at its start";
}

TEST(Fleet, ARobotInALeafsSweepHoldsTheLeaf) {
  // Alpha asks the door open from the west; beta stands in the east room, in the leaf's sweep.
  World world(twoRoomsFleet("robots:\n"
                            "  - {name: alpha, start: {landmark: home}}\n"
                            "  - {name: beta, start: {pose: [5.55, 3.05, 0]}}\n"),
              3, {});
  ASSERT_EQ(world.spec().doors[0].model, DoorModel::Hinge);
  ASSERT_EQ(world.spec().doors[0].distanceToSweep(world.robotPose(1).position), 0.0);
  world.requestOpen(0);
  world.stepFor(8.0);
  EXPECT_EQ(world.leafState(0), LeafState::Blocked);
  EXPECT_LT((world.robotPose(1).position - Vec2(5.55, 3.05)).norm(), 0.05) << "beta was not pushed";
  world.teleportRobot(1, {{8, 1}, 0.0});
  world.stepFor(6.0);
  EXPECT_EQ(world.leafState(0), LeafState::Open);
}

TEST(Fleet, PeopleKeepClearOfEveryRobot) {
  // A person walks to where beta stands, and back, along y = 3.
  World world(twoRoomsFleet("people:\n"
                            "  - {name: walker, route: [[0.6, 3], [2.5, 3]], speed: 1.2, loop: false}\n"
                            "robots:\n"
                            "  - {name: alpha, start: {pose: [8, 3, 180]}}\n"
                            "  - {name: beta, start: {pose: [2.5, 3, 0]}}\n"),
              5, {});
  const double closest = closestPersonOver(world, 1, 3000);
  const double r = world.spec().robotModel(1).footprint_radius;
  EXPECT_GE(closest, r - 1e-6) << "the person never overlapped beta";
  EXPECT_LT(closest, r + 0.5) << "but came close: beta stood in its way";
  EXPECT_LT((world.robotPose(1).position - Vec2(2.5, 3)).norm(), 1e-3) << "nor pushed it";
  EXPECT_EQ(world.personContacts(1).robot_moving, 0);
  EXPECT_EQ(world.personContacts().total(),
            world.personContacts(0).total() + world.personContacts(1).total());
}

// Beta stands in the open doorway, where a person running through (2.5 m/s, faster than the
// social force alone can stop) cannot go round it: the person stops at beta, and never pushes it.
TEST(Fleet, APersonStopsAtARobotInADoorwayAndNeverPushesIt) {
  World world(twoRoomsFleet("people:\n"
                            "  - {name: walker, route: [[1.5, 3], [8.5, 3]], speed: 2.5, loop: false}\n"
                            "robots:\n"
                            "  - {name: alpha, start: {pose: [8, 1, 180]}}\n"
                            "  - {name: beta, start: {pose: [5, 3, 0]}}\n"),
              5, {});
  world.propOpen(0);
  const double closest = closestPersonOver(world, 1, 2000);
  const double r = world.spec().robotModel(1).footprint_radius;
  EXPECT_GE(closest, r - 1e-6) << "the person never overlapped beta";
  EXPECT_LT(closest, r + 0.1) << "it walked up to beta";
  EXPECT_LT((world.robotPose(1).position - Vec2(5, 3)).norm(), 1e-3) << "and never pushed it";
}

// Beta, behind the closed door in the east room, is out of alpha's sight: alpha's scans, noise and
// all, are those of alpha alone, since each robot's noise has a stream of its own.
TEST(Fleet, ARobotOutOfSightChangesNothingOfAnothersScans) {
  auto scans = [](const std::string& robots) {
    World world(twoRoomsFleet(robots), 4, {});
    world.command(0, 0.0, 0.5);
    std::vector<std::vector<float>> out;
    for (int i = 0; i < 20; ++i) {
      world.stepFor(0.1);
      out.push_back(world.scan(0).ranges);
    }
    return out;
  };
  const auto alone = scans("robots:\n  - {name: alpha, start: {landmark: home}}\n");
  const auto with_beta = scans(
      "robots:\n  - {name: alpha, start: {landmark: home}}\n  - {name: beta, start: {landmark: away}}\n");
  ASSERT_EQ(alone.size(), 20u);
  EXPECT_EQ(alone, with_beta);
}

// Each robot's noise is a stream of its own: the noise on alpha's rays (its scan less the same
// scan without noise) is not beta's.
TEST(Fleet, EachRobotsRangeNoiseIsItsOwn) {
  auto scans = [](bool noise) {
    WorldConfig config;
    config.lidar_noise = noise;
    World world(twoRoomsFleet("robots:\n  - {name: alpha, start: {landmark: home}}\n"
                              "  - {name: beta, start: {landmark: away}}\n"),
                4, config);
    world.stepFor(0.1);
    return std::make_pair(world.scan(0).ranges, world.scan(1).ranges);
  };
  const auto noisy = scans(true), clean = scans(false);
  ASSERT_EQ(noisy.first.size(), noisy.second.size());
  int differ = 0, noised = 0;
  for (std::size_t i = 0; i < noisy.first.size(); ++i) {
    const double a = noisy.first[i] - clean.first[i], b = noisy.second[i] - clean.second[i];
    noised += a != 0.0 ? 1 : 0;
    differ += std::abs(a - b) > 1e-4 ? 1 : 0;
  }
  EXPECT_GT(noised, 300);
  EXPECT_GT(differ, 300) << "alpha's and beta's rays drew the same noise";
}

TEST(Fleet, AFleetIsNeverQuietAndSteppingItIsDeterministic) {
  auto run = [](std::uint64_t seed) {
    World world(alphaAndBeta(), seed, {});
    world.command(0, 0.4, 0.2);
    world.command(1, 0.3, -0.1);
    world.stepFor(3.0);
    world.command(0, 0.0, 0.0);
    world.command(1, 0.0, 0.0);
    world.stepFor(3.0);
    EXPECT_FALSE(world.quiet());
    EXPECT_EQ(world.stepsSkipped(), 0);
    return std::make_pair(world.robotPose(1), world.scan(1).ranges);
  };
  const auto a = run(9), b = run(9);
  EXPECT_EQ(a.first.position, b.first.position);
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(run(10).second, a.second) << "each robot's lidar noise comes from the world's seed";
}
