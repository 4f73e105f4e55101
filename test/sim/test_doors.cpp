// Hinged doors in the physics: the leaf's swing as Bullet has it, the robot in its arc, closers,
// tunnelling through moving and half-open leaves, and determinism (docs/simulation.md, "Doors").
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/test_helpers.hpp"
#include "tmprl/rng.hpp"
#include "tmprl/sim/world.hpp"

using namespace tmprl::sim;
using namespace tmprl::world;

using tmprl::test::twoRoomsWith;

namespace {

constexpr double kDeg = kPi / 180.0;

// The leaf's angle from shut, from its pose in Bullet.
double bulletAngle(const World& w, int d) {
  const DoorSpec& door = w.spec().doors[d];
  return door.swingSign() * wrapAngle(w.leafPose(d).yaw - door.leafPose(0.0).yaw);
}

}  // namespace

TEST(Doors, AHingedLeafOpensToItsAngleInItsSwingTime) {
  for (const std::string& keys : {std::string("    open_time: {mean: 1, stddev: 0}\n"),
                                  std::string("    open_time: {mean: 1, stddev: 0}\n    swing_time: 3\n"
                                              "    open_angle: 110\n    hinge: end\n")}) {
    SCOPED_TRACE(keys);
    World world(twoRoomsWith(keys), 3, {});
    const DoorSpec& door = world.spec().doors[0];
    ASSERT_EQ(door.model, DoorModel::Hinge);
    EXPECT_EQ(world.leafState(0), LeafState::Shut);
    const double answered = world.requestOpen(0);
    double reached = -1.0;
    while (world.time() < answered + 2.0 * door.swing.swing_time) {
      world.step();
      if (reached < 0.0 && std::abs(bulletAngle(world, 0) - door.swing.open_angle) <= 2.0 * kDeg)
        reached = world.time();
    }
    ASSERT_GT(reached, 0.0) << "never came within 2 degrees of open";
    std::printf("swing: %.3f s to within 2 degrees, for a swing time of %.3f s; at rest at %.3f degrees\n",
                reached - answered, door.swing.swing_time, bulletAngle(world, 0) / kDeg);
    // The motor's torque limit is in the profile: without it the leaf comes 3 % early.
    EXPECT_NEAR(reached - answered, door.swing.swing_time, 0.01 * door.swing.swing_time);
    EXPECT_EQ(world.leafState(0), LeafState::Open);
    EXPECT_TRUE(world.doorOpen(0));
    EXPECT_NEAR(bulletAngle(world, 0), door.swing.open_angle, 2.0 * kDeg);
    // The leaf turned about its hinge: its centre is half a width from it.
    EXPECT_NEAR((world.leafPose(0).position - door.hinge()).norm(), 0.5 * door.width, 1e-3);
  }
}

// A light leaf on a strong motor turns several times its braking distance in a step near the
// end of its swing: it ends on its open angle and never turns past it (into what stands beyond).
TEST(Doors, AStrongMotorNeverTurnsTheLeafPastOpen) {
  World world(twoRoomsWith("    open_time: {mean: 1, stddev: 0}\n    leaf_mass: 1\n    max_torque: 400\n"
                           "    swing_time: 0.3\n"),
              3, {});
  const DoorSpec& door = world.spec().doors[0];
  const double answered = world.requestOpen(0);
  double widest = 0.0;
  while (world.time() < answered + 2.0) {
    world.step();
    widest = std::max(widest, bulletAngle(world, 0));
  }
  std::printf("strong motor: widest %.4f degrees for %.1f open\n", widest / kDeg,
              door.swing.open_angle / kDeg);
  EXPECT_EQ(world.leafState(0), LeafState::Open);
  EXPECT_LE(widest, door.swing.open_angle + 1e-4);
}

TEST(Doors, TheRobotInTheArcStopsTheLeafAndIsNotPushed) {
  World world(twoRoomsWith("    open_time: {mean: 0.5, stddev: 0}\n"), 3, {});
  const DoorSpec& door = world.spec().doors[0];
  // In the east room, inside the quarter disc the leaf sweeps (hinge at (5, 2.5)).
  const Pose2 placed{{5.55, 3.05}, 0.3};
  ASSERT_EQ(door.distanceToSweep(placed.position), 0.0);
  world.teleportRobot(placed);
  world.requestOpen(0);
  world.stepFor(8.0);
  EXPECT_EQ(world.leafState(0), LeafState::Blocked);
  EXPECT_TRUE(world.doorBlocked(0));
  EXPECT_FALSE(world.doorOpen(0));
  const double angle = bulletAngle(world, 0);
  std::printf("blocked at %.2f degrees; the robot moved %.4f m and drives %.5f m/s\n", angle / kDeg,
              (world.robotPose().position - placed.position).norm(), world.robotTwist().v);
  EXPECT_GT(angle, 5.0 * kDeg) << "the leaf moved";
  EXPECT_LT(angle, door.swing.open_angle - 10.0 * kDeg) << "and stopped against the robot";
  // It stops short of the robot, before touching it (it used to push it by a step's contact).
  EXPECT_LT((world.robotPose().position - placed.position).norm(), 0.002);
  EXPECT_LT(std::abs(world.robotTwist().v), 1e-3);
  EXPECT_LT(std::abs(world.robotTwist().omega), 1e-3);
  // Out of the way, the leaf goes on to open.
  world.teleportRobot({{8.0, 3.0}, 0.0});
  world.stepFor(4.0);
  EXPECT_EQ(world.leafState(0), LeafState::Open);
}

// A propped leaf stands at its open angle at once, and its closer does not shut it behind the robot.
TEST(Doors, AProppedLeafIsOpenAtOnceAndItsCloserLeavesItBe) {
  World world(twoRoomsWith("    open_time: {mean: 1, stddev: 0}\n    closes_after: 2\n"), 3, {});
  ASSERT_EQ(world.spec().doors[0].model, DoorModel::Hinge);
  world.propOpen(0);
  EXPECT_EQ(world.leafState(0), LeafState::Open);
  EXPECT_NEAR(bulletAngle(world, 0), world.spec().doors[0].swing.open_angle, 1e-9);
  world.command(world.spec().robot.maxLinearSpeed(), 0.0);
  world.stepFor(6.0);
  ASSERT_GT(world.robotPose().position.x(), 6.0) << "drove through";
  world.stepFor(10.0);
  EXPECT_EQ(world.leafState(0), LeafState::Open) << "a propped door stays open";
}

TEST(Doors, ACloserShutsTheDoorItsTimeAfterTheRobotClearsItAndOpenDoorOpensItAgain) {
  World world(twoRoomsWith("    open_time: {mean: 1, stddev: 0}\n    closes_after: 5\n"), 3, {});
  const DoorSpec& door = world.spec().doors[0];
  const double r = world.spec().robot.footprint_radius;
  world.requestOpen(0);
  while (!world.doorOpen(0)) world.step();
  // From home (2, 3), straight east through the doorway at y = 3, and on to x = 7.5.
  world.command(0.5, 0.0);
  double cleared = -1.0;
  while (world.time() < 60.0 && world.leafState(0) != LeafState::Shut) {
    world.step();
    const Vec2 p = world.robotPose().position;
    if (p.x() >= 7.5) world.command(0.0, 0.0);
    const bool clear =
        p.x() > 5.0 && door.distanceToSweep(p) >= r &&
        distanceToRect(p, door.center, door.axis(), 0.5 * door.width, 0.5 * door.thickness) >= r;
    if (clear && cleared < 0.0) cleared = world.time();
    if (!clear) cleared = -1.0;
    EXPECT_TRUE(cleared >= 0.0 || world.leafState(0) == LeafState::Open)
        << "moved while the robot was in the way";
  }
  ASSERT_EQ(world.leafState(0), LeafState::Shut);
  ASSERT_GT(cleared, 0.0);
  std::printf("shut %.3f s after the robot cleared it\n", world.time() - cleared);
  EXPECT_NEAR(world.time() - cleared, 5.0, 0.5);
  EXPECT_FALSE(world.doorOpen(0));
  EXPECT_NEAR(bulletAngle(world, 0), 0.0, 1e-6);
  // open_door again: a new delay, then the swing.
  const double answered = world.requestOpen(0);
  EXPECT_GT(answered, world.time());
  world.stepFor(answered - world.time() + door.swing.swing_time + 0.5);
  EXPECT_TRUE(world.doorOpen(0));
}

// 1000 top-speed drives at leaves that are moving (opening or closing) when the robot gets
// there, from either side and at angles across the leaf; a leaf that stops against the robot
// is then a half-open leaf it keeps pushing at. The robot's centre never crosses the leaf's
// line within its length, and never comes nearer it than the footprint (less 2 cm).
TEST(Doors, TopSpeedDrivesNeverPassThroughMovingOrHalfOpenLeaves) {
  const WorldSpec spec = twoRoomsWith("    open_time: {mean: 0, stddev: 0}\n");
  World world(spec, 1, {});
  const DoorSpec& door = spec.doors[0];
  const double r = spec.robot.footprint_radius, vmax = spec.robot.maxLinearSpeed();
  tmprl::Rng rng(20261217);
  int passed = 0, touched = 0;
  double nearest = 1e9;
  for (int drive = 0; drive < 1000; ++drive) {
    world.reset(static_cast<std::uint64_t>(drive));
    const bool closing = drive % 2 == 1;
    world.teleportRobot({{2.0, 1.0}, 0.0});  // out of the way
    world.requestOpen(0);
    if (closing) {
      while (!world.doorOpen(0)) world.step();
      world.closeDoor(0);
    }
    // Aim at a point of the leaf as it will be in ~0.7 s, from 0.6 to 1.4 m off it, on either side.
    const double when = 0.7;
    const double open = door.swing.open_angle;
    const double expect =
        closing ? open * (1.0 - when / door.swing.swing_time) : open * when / door.swing.swing_time;
    const Vec2 h = door.hinge(), dir = door.leafDirection(expect);
    const Vec2 aim = h + rng.uniform(0.3, 0.95) * door.width * dir;
    const Vec2 across(-dir.y(), dir.x());
    const double side = rng.uniform() < 0.5 ? -1.0 : 1.0;
    const Vec2 from = aim + side * rng.uniform(0.6, 1.4) * across;
    const Vec2 to = aim - from;
    const double yaw = std::atan2(to.y(), to.x()) + rng.uniform(-0.4, 0.4);
    const Vec2 now_tip = h + door.width * door.leafDirection(world.leafAngle(0));
    if (std::min({from.x() - 0.05, 9.95 - from.x(), from.y() - 0.05, 5.95 - from.y()}) < r + 0.05 ||
        std::abs(from.x() - 5.0) < r + 0.1 || distanceToSegment(from, h, now_tip) < r + 0.05) {
      --drive;  // a start in a wall or on the leaf: draw again
      continue;
    }
    world.teleportRobot({from, yaw});
    world.command(vmax, 0.0);
    double last = 0.0;
    bool touch = false;
    for (int k = 0; k < 250; ++k) {
      world.step();
      const Pose2 leaf = world.leafPose(0);
      const Vec2 u = leaf.heading(), hinge = leaf.position - 0.5 * door.width * u;
      const Vec2 rel = world.robotPose().position - hinge;
      const double along = rel.dot(u), off = cross(u, rel);
      if (along >= 0.0 && along <= door.width) {
        if (last != 0.0 && off * last < 0.0) ++passed;
        nearest = std::min(nearest, std::abs(off) - 0.5 * door.thickness);
        last = off;
      } else {
        last = 0.0;  // round the free end: the line beyond the leaf is not the leaf
      }
      for (const auto& c : world.robotContacts(0.01)) touch = touch || c.with == "door:door";
    }
    touched += touch ? 1 : 0;
  }
  std::printf("%d drives touched a leaf; the nearest the centre came to a leaf face: %.4f m\n", touched,
              nearest);
  EXPECT_EQ(passed, 0);
  EXPECT_GT(nearest, r - 0.02);
  EXPECT_GT(touched, 700) << "most drives met a leaf";
}

TEST(Doors, TheLidarSeesTheLeafAtItsAngle) {
  World world(twoRoomsWith("    open_time: {mean: 0, stddev: 0}\n"), 3, {});
  const DoorSpec& door = world.spec().doors[0];
  world.requestOpen(0);
  world.step();  // answered: the leaf starts to swing
  for (int k = 0; k < 80; ++k) world.step();
  ASSERT_EQ(world.leafState(0), LeafState::Opening);
  // From the east room, toward the middle of the leaf as Bullet has it: the range is the
  // distance to its face, along the leaf's normal.
  const Pose2 leaf = world.leafPose(0);
  const Vec2 normal(-std::sin(leaf.yaw), std::cos(leaf.yaw));
  const Vec2 side = normal.dot(Vec2(1, 0)) > 0 ? normal : Vec2(-normal);
  const Vec2 sensor = leaf.position + 1.5 * side;
  const LidarScan scan = world.scanFrom({sensor, std::atan2(-side.y(), -side.x())});
  const int mid = static_cast<int>(std::lround(-scan.angle_min / scan.angle_increment));
  EXPECT_NEAR(scan.ranges[mid], 1.5 - 0.5 * door.thickness, 0.01);
}

TEST(Doors, SameSeedSameSwingsAndTrajectory) {
  auto run = [] {
    World world(twoRoomsWith("    open_time: {mean: 1, stddev: 0.5}\n    closes_after: 2\n"), 11, {});
    std::vector<double> out;
    world.requestOpen(0);
    for (int i = 0; i < 3000; ++i) {
      if (i % 10 == 0) world.command(i < 1200 ? 0.0 : 0.6, 0.02 * std::sin(0.01 * i));
      world.step();
      out.push_back(world.robotPose().position.x());
      out.push_back(world.robotPose().position.y());
      out.push_back(bulletAngle(world, 0));
    }
    return out;
  };
  const std::vector<double> a = run(), b = run();
  EXPECT_EQ(a, b);
}

TEST(Doors, APersonInTheArcStopsTheLeafAsTheRobotDoes) {
  // Someone pacing slowly inside the quarter disc the leaf sweeps (hinge at (5, 2.5)), the robot
  // far away in the west room: the leaf stops against them, and never overlaps them.
  World world(twoRoomsWith("    open_time: {mean: 0.5, stddev: 0}\n"
                           "people:\n"
                           "  - {name: pacer, route: [[5.5, 2.95], [5.6, 3.05]], speed: 0.05}\n"),
              3, {});
  const DoorSpec& door = world.spec().doors[0];
  world.teleportRobot({{1.0, 1.0}, 0.0});
  world.step();
  ASSERT_EQ(world.peoplePresent(), 1);
  world.requestOpen(0);
  double closest = 1e9, widest = 0.0;
  bool blocked = false;
  for (int k = 0; k < 800; ++k) {
    world.step();
    const PersonState p = world.people()[0];
    const double angle = bulletAngle(world, 0);
    const Vec2 tip = door.hinge() + door.width * door.leafDirection(angle);
    closest = std::min(closest, distanceToSegment(p.position, door.hinge(), tip) - p.radius);
    widest = std::max(widest, angle);
    blocked = blocked || world.doorBlocked(0);
  }
  std::printf("leaf opened to %.1f degrees; came within %.4f m of the person's body\n", widest / kDeg,
              closest);
  EXPECT_TRUE(blocked) << "the person never stopped the leaf";
  EXPECT_FALSE(world.doorOpen(0));
  EXPECT_GT(widest, 5.0 * kDeg) << "the leaf moved";
  EXPECT_GE(closest, 0.5 * door.thickness - 0.01) << "the leaf swung through the person";
}
