// Physics in the loop, in simulated time: contacts, doors, determinism and exact resets.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "support/test_helpers.hpp"
#include "tmprl/sim/world.hpp"

using tmprl::Rng;
using namespace tmprl::sim;
using namespace tmprl::world;

namespace {

bool touches(const World& w, const std::string& what) {
  for (const auto& c : w.robotContacts(0.01))
    if (c.with == what) return true;
  return false;
}

struct Sample {
  double x, y, yaw;
  bool operator==(const Sample& o) const { return x == o.x && y == o.y && yaw == o.yaw; }
};

// A fixed scripted drive with a door request, recorded every step.
std::vector<Sample> scriptedDrive(World& world) {
  std::vector<Sample> out;
  world.requestOpen(0);
  for (int i = 0; i < 1500; ++i) {
    if (i % 10 == 0) world.command(1.0, 0.8 * std::sin(0.01 * i));
    world.step();
    const Pose2 p = world.robotPose();
    out.push_back({p.position.x(), p.position.y(), p.yaw});
  }
  return out;
}

}  // namespace

TEST(WorldPhysics, TopSpeedIntoAWallStopsInContact) {
  World world(tmprl::test::twoRooms(), 1, {});
  world.teleportRobot({{2.0, 1.5}, kPi});  // facing the west wall, inner face at x = 0.05
  const double r = world.spec().robot.footprint_radius;
  double min_x = 1e9;
  world.command(world.spec().robot.maxLinearSpeed(), 0.0);
  for (int i = 0; i < 500; ++i) {
    world.step();
    min_x = std::min(min_x, world.robotPose().position.x());
  }
  EXPECT_GT(min_x, 0.05 + r - 0.02) << "penetrated the wall";
  EXPECT_NEAR(world.robotPose().position.x(), 0.05 + r, 0.02);
  EXPECT_TRUE(touches(world, "wall"));
  EXPECT_LT(std::abs(world.robotTwist().v), 0.05) << "pressed against the wall, it does not move";
}

TEST(WorldPhysics, ClosedDoorStopsTheRobotUntilItOpens) {
  for (const char* model : {"vanish", "hinge"}) {
    SCOPED_TRACE(model);
    World world(tmprl::test::twoRooms(std::string("door_model: ") + model + "\n"), 1, {});
    const double vmax = world.spec().robot.maxLinearSpeed();
    world.command(vmax, 0.0);  // from home (2, 3) straight at the door at x = 5
    double max_x = -1e9;
    for (int i = 0; i < 600; ++i) {
      world.step();
      max_x = std::max(max_x, world.robotPose().position.x());
    }
    const double r = world.spec().robot.footprint_radius;
    EXPECT_LT(max_x, 4.975 - r + 0.02) << "passed into the door";
    EXPECT_TRUE(touches(world, "door:door"));

    const double opens_at = world.requestOpen(0);
    EXPECT_GT(opens_at, world.time());
    while (!world.doorOpen(0)) world.step();
    if (world.spec().doors[0].model == DoorModel::Vanish) {
      EXPECT_NEAR(world.time(), opens_at, world.dt() + 1e-9);
    } else {
      // The leaf swings away from the robot, which leans on it (and pushes it on).
      EXPECT_GT(world.time(), opens_at);
      EXPECT_LT(world.time(), opens_at + 1.1 * world.spec().doors[0].swing.swing_time);
    }
    world.stepFor(4.0);
    EXPECT_GT(world.robotPose().position.x(), 6.0) << "drove through the open doorway";
    EXPECT_LT(world.robotPose().position.x(), 9.95 - r + 0.02);
  }
}

// A propped door is open at once, draws nothing from the doors' stream, lets the robot through,
// and stays open behind it (a closer leaves it be) until someone closes it.
TEST(WorldPhysics, AProppedDoorIsOpenAtOnceAndStaysOpen) {
  for (const char* model : {"vanish", "hinge"}) {
    SCOPED_TRACE(model);
    World world(tmprl::test::twoRooms(std::string("door_model: ") + model + "\n"), 1, {});
    World fresh(tmprl::test::twoRooms(std::string("door_model: ") + model + "\n"), 1, {});
    world.propOpen(0);
    EXPECT_TRUE(world.doorOpen(0));
    EXPECT_EQ(world.leafState(0), LeafState::Open);
    world.command(world.spec().robot.maxLinearSpeed(), 0.0);
    world.stepFor(5.0);
    EXPECT_GT(world.robotPose().position.x(), 6.0) << "drove through the propped doorway";
    EXPECT_FALSE(touches(world, "door:door"));
    world.stepFor(20.0);
    EXPECT_TRUE(world.doorOpen(0));
    // The next request draws what a fresh world's first request draws: propping took nothing.
    world.closeDoor(0);
    world.stepFor(3.0);
    EXPECT_FALSE(world.doorOpen(0));
    EXPECT_DOUBLE_EQ(world.requestOpen(0) - world.time(), fresh.requestOpen(0) - fresh.time());
  }
}

TEST(WorldPhysics, NeverPassesThroughClosedDoorsOrWalls) {
  // Seeded drives at top speed from random poses in the west room: nothing reaches the east room.
  const WorldSpec spec = tmprl::test::twoRooms();
  Rng rng(99);
  for (int trial = 0; trial < 30; ++trial) {
    World world(spec, trial, {});
    const Pose2 start{{rng.uniform(0.5, 4.5), rng.uniform(0.5, 5.5)}, rng.uniform(-kPi, kPi)};
    world.teleportRobot(start);
    // Aim roughly at the door or the dividing wall.
    const Vec2 target(5.0, rng.uniform(1.0, 5.0));
    const Vec2 d = target - start.position;
    world.teleportRobot({start.position, std::atan2(d.y(), d.x())});
    world.command(spec.robot.maxLinearSpeed(), 0.0);
    for (int i = 0; i < 800; ++i) {
      world.step();
      ASSERT_LT(world.robotPose().position.x(), 5.0) << "trial " << trial << " passed through at step " << i;
    }
  }
}

TEST(WorldPhysics, SameSeedBitIdenticalTrajectory) {
  World a(tmprl::test::twoRooms(), 5, {}), b(tmprl::test::twoRooms(), 5, {});
  const auto ta = scriptedDrive(a), tb = scriptedDrive(b);
  ASSERT_EQ(ta.size(), tb.size());
  for (std::size_t i = 0; i < ta.size(); ++i) ASSERT_TRUE(ta[i] == tb[i]) << "step " << i;
  EXPECT_EQ(a.scan().ranges, b.scan().ranges);
  EXPECT_EQ(a.doors().openTime(0), b.doors().openTime(0));
}

TEST(WorldPhysics, AThousandTopSpeedDrivesIntoThinWallsAndClosedDoorsNeverPassThrough) {
  // Walls and the door 2 cm thick; drives from up to 1.5 m away at random angles toward the
  // dividing wall (x = 5), at the top speed, for two simulated seconds each.
  std::string text = tmprl::test::kTwoRooms;
  text = "wall_thickness: 0.02\n" + text;
  const std::string door = "    width: 1.0\n";
  text.replace(text.find(door), door.size(), "    width: 1.0\n    thickness: 0.02\n");
  const WorldSpec spec = parseWorld(text, "thin.yaml", ".");
  ASSERT_NEAR(spec.doors[0].thickness, 0.02, 1e-12);
  WorldConfig config;
  config.lidar_enabled = false;  // not needed to drive into walls; keeps the thousand drives quick
  World world(spec, 1, config);
  Rng rng(2024);
  int passes = 0, drives = 0;
  for (; drives < 1000; ++drives) {
    const Vec2 p(rng.uniform(3.5, 4.7), rng.uniform(0.4, 5.6));
    const double angle = rng.uniform(-1.2, 1.2);  // within about 70 degrees of straight at the wall
    world.teleportRobot({p, angle});
    world.command(spec.robot.maxLinearSpeed(), 0.0);
    bool through = false;
    for (int i = 0; i < 200; ++i) {
      world.step();
      through = through || world.robotPose().position.x() > 5.0;
    }
    passes += through;
  }
  RecordProperty("drives", drives);
  RecordProperty("passes", passes);
  EXPECT_EQ(passes, 0) << passes << " of " << drives << " drives passed through";
}

// The two rooms, with 600 more wall boxes (a row of small pillars south of them): above
// 512 boxes, the walls go into Bullet as one compound body, as a whole floor's do.
std::string withManyWallBoxes(std::string text) {
  std::string pillars;
  for (int i = 0; i < 600; ++i)
    pillars += "  - [" + std::to_string(0.015 * i) + ", -1, " + std::to_string(0.015 * i) + ", -1.05]\n";
  text.replace(text.find("walls:\n"), 7, "walls:\n" + pillars);
  return text;
}

TEST(WorldPhysics, CompoundWallsStopTheRobotAndNeverLetItThrough) {
  std::string text = "wall_thickness: 0.02\n" + withManyWallBoxes(tmprl::test::kTwoRooms);
  const WorldSpec spec = parseWorld(text, "many_walls.yaml", ".");
  ASSERT_GT(spec.walls.size(), 512u);
  WorldConfig config;
  config.lidar_enabled = false;
  World world(spec, 1, config);
  // The lidar sees the compound's boxes: the west wall's inner face, 2 m straight ahead.
  const LidarScan scan = world.scanFrom({{2.0, 1.5}, kPi});
  int ahead = 0;
  for (int i = 0; i < static_cast<int>(scan.ranges.size()); ++i)
    if (std::abs(scan.angleOf(i)) < std::abs(scan.angleOf(ahead))) ahead = i;
  EXPECT_NEAR(scan.ranges[ahead], 2.0 - 0.01, 0.01);
  // Into the west wall at the top speed: stopped in contact, as with one body per box.
  world.teleportRobot({{2.0, 1.5}, kPi});
  const double r = spec.robot.footprint_radius;
  world.command(spec.robot.maxLinearSpeed(), 0.0);
  for (int i = 0; i < 500; ++i) world.step();
  EXPECT_NEAR(world.robotPose().position.x(), 0.01 + r, 0.02);
  EXPECT_TRUE(touches(world, "wall"));
  EXPECT_LT(std::abs(world.robotTwist().v), 0.05);
  // And 300 drives at the 2 cm dividing wall (the door closed): none passes.
  Rng rng(2025);
  int passes = 0;
  for (int drive = 0; drive < 300; ++drive) {
    world.teleportRobot({{rng.uniform(3.5, 4.7), rng.uniform(0.4, 2.3)}, rng.uniform(-1.2, 1.2)});
    world.command(spec.robot.maxLinearSpeed(), 0.0);
    bool through = false;
    for (int i = 0; i < 200; ++i) {
      world.step();
      through = through || world.robotPose().position.x() > 5.0;
    }
    passes += through;
  }
  EXPECT_EQ(passes, 0);
}

TEST(WorldPhysics, DifferentSeedsDrawDifferentDoorTimes) {
  World a(tmprl::test::twoRooms(), 5, {}), b(tmprl::test::twoRooms(), 6, {});
  EXPECT_NE(a.requestOpen(0), b.requestOpen(0));
}

TEST(WorldPhysics, ResetIsExact) {
  World fresh(tmprl::test::twoRooms(), 8, {});
  const auto reference = scriptedDrive(fresh);

  World reused(tmprl::test::twoRooms(), 8, {});
  scriptedDrive(reused);  // an episode that leaves contacts, an open door and moving wheels
  ObstacleSpec box;
  box.pose.position = Vec2(3, 1);
  reused.addObstacle(box);
  // The box stands in front of the start: Bullet's rays and the lidar see it.
  const Vec2 from(1.0, 1.0);
  const double open_range = reused.bulletRayRange(from, 0.0, 10.0);
  ASSERT_NEAR(open_range, 1.75, 0.02)
      << "the box's near face, 2 m - 0.25 m from the start (and Bullet's margin)";
  reused.reset(8);
  // After the reset it is gone for both: the ray runs on to whatever is behind it.
  EXPECT_GT(reused.bulletRayRange(from, 0.0, 10.0), 2.5);
  EXPECT_GT(reused.scanFrom({from, 0.0}).ranges[0], 2.5);
  EXPECT_EQ(reused.time(), 0.0);
  EXPECT_FALSE(reused.doorOpen(0));
  const Pose2 p = reused.robotPose();
  EXPECT_EQ(p.position, reused.spec().start.position);
  const auto again = scriptedDrive(reused);
  for (std::size_t i = 0; i < reference.size(); ++i) ASSERT_TRUE(reference[i] == again[i]) << "step " << i;
}

TEST(WorldPhysics, ResetClosesDoorsAndReturnsToStart) {
  World world(tmprl::test::twoRooms(), 3, {});
  world.requestOpen(0);
  world.command(1.0, 0.5);
  world.stepFor(30.0);
  ASSERT_TRUE(world.doorOpen(0));
  world.reset();
  EXPECT_FALSE(world.doorOpen(0));
  EXPECT_EQ(world.doors().state(0), DoorState::Closed);
  EXPECT_TRUE(world.robotPose().position.isApprox(world.spec().start.position));
  EXPECT_EQ(world.base().twist().v, 0.0);
  EXPECT_NEAR(world.scanFrom({{2, 3}, 0}).ranges[0], 2.975, 1e-4) << "the door is back in place";
}

TEST(WorldPhysics, MovesInThePlaneOnly) {
  World world(tmprl::test::twoRooms(), 1, {});
  world.command(1.0, 1.0);
  world.stepFor(20.0);
  // A circle of radius v / omega = 1 m around (2, 4): well inside the west room.
  const Pose2 p = world.robotPose();
  EXPECT_NEAR((p.position - Vec2(2, 4)).norm(), 1.0, 0.05);
  EXPECT_FALSE(world.robotInContact());
}

namespace {

// FNV-1a over 64-bit words.
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void add(std::int64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= static_cast<std::uint64_t>(v >> (8 * i)) & 0xffu;
      h *= 1099511628211ull;
    }
  }
  void add(double v, double quantum) { add(static_cast<std::int64_t>(std::llround(v / quantum))); }
};

template <class Bits, class T>
Bits bitsOf(T v) {
  static_assert(sizeof(Bits) == sizeof(T));
  Bits b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// A fingerprint of the math library's results that the physics depends on (Bullet here is
// single precision): glibc picks its sin, cos, atan2, exp... by CPU features at run time, so
// two machines can differ in the last bit, and chaotic contact dynamics amplify that.
std::uint64_t mathFingerprint() {
  Fnv f;
  std::uint64_t x = 88172645463325252ull;
  for (int i = 0; i < 2000; ++i) {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    const double a = static_cast<double>(x % 2000003) / 2000003.0 * 40.0 - 20.0;
    const float af = static_cast<float>(a);
    for (double v :
         {std::sin(a), std::cos(a), std::atan2(a, 1.7), std::exp(a * 0.1), std::log(std::abs(a) + 1e-3),
          std::hypot(a, 0.3), std::sqrt(std::abs(a)), std::pow(std::abs(a), 0.7)})
      f.add(static_cast<std::int64_t>(bitsOf<std::uint64_t>(v)));
    for (float v :
         {std::sin(af), std::cos(af), std::atan2(af, 1.7f), std::sqrt(std::abs(af)), std::exp(af * 0.1f)})
      f.add(static_cast<std::int64_t>(bitsOf<std::uint32_t>(v)));
  }
  return f.h;
}

}  // namespace

// The golden test: a fixed world, seed and number of steps, a drive with turns, a door opening
// and wall contact, hashed (poses every 10 steps to 1 µm and 1 µrad, the door's open time, the
// last scan to 0.1 mm). It fails when the physics changes behaviour; update a golden only on
// purpose, with the reason in the commit. The hash assumes the math library's last bits, so the
// goldens are kept per math fingerprint:
//   - a known fingerprint must give its golden;
//   - an unknown one passes only if the hash is one of the known goldens (a libm whose other
//     bits the physics never meets: a CPU without FMA, say);
//   - otherwise the test cannot judge: it skips on a developer's machine, and under CI=1 it
//     fails, printing the fingerprint and the hash to record once the physics is checked.
TEST(WorldPhysics, GoldenHashOfAFixedDrive) {
  struct Golden {
    std::uint64_t fingerprint, hash;
    const char* platform;
  };
  constexpr Golden kGoldens[] = {
      {0x91e549485aa5b635ull, 0x6bbbed112cdeaf7bull, "AMD EPYC, glibc 2.36, Debian 12"},
  };
  // The vanishing door: its golden predates hinged leaves, and the model is kept as it was.
  World world(tmprl::test::twoRooms("door_model: vanish\n"), 2026, {});
  Fnv f;
  world.requestOpen(0);
  for (int i = 0; i < 4000; ++i) {
    if (i % 10 == 0) world.command(i < 3000 ? 1.0 : -0.6, i < 3000 ? 0.9 * std::sin(0.004 * i) : 0.3);
    world.step();
    if (i % 10 == 0) {
      const Pose2 p = world.robotPose();
      f.add(p.position.x(), 1e-6);
      f.add(p.position.y(), 1e-6);
      f.add(p.yaw, 1e-6);
      f.add(world.doorOpen(0) ? 1 : 0);
    }
  }
  f.add(world.doors().openTime(0), 1e-9);
  for (float r : world.scan().ranges) f.add(r, 1e-4);
  const std::uint64_t fingerprint = mathFingerprint();
  std::printf("math fingerprint 0x%016llx, golden hash 0x%016llx, final pose (%.6f, %.6f, %.6f)\n",
              static_cast<unsigned long long>(fingerprint), static_cast<unsigned long long>(f.h),
              world.robotPose().position.x(), world.robotPose().position.y(), world.robotPose().yaw);
  for (const Golden& g : kGoldens)
    if (g.fingerprint == fingerprint) {
      EXPECT_EQ(f.h, g.hash) << std::hex << "the physics changed behaviour on " << g.platform << ": hash 0x"
                             << f.h << " against 0x" << g.hash << "; update the golden only on purpose";
      return;
    }
  for (const Golden& g : kGoldens)
    if (g.hash == f.h) return;  // another libm, the same physics
  const char* ci = std::getenv("CI");
  if (ci && std::string(ci) == "1")
    FAIL() << std::hex << "unknown math fingerprint 0x" << fingerprint << " and physics hash 0x" << f.h
           << ": the golden test cannot judge this machine; check the physics and add {0x" << fingerprint
           << ", 0x" << f.h << "} to kGoldens";
  GTEST_SKIP() << std::hex << "unknown math fingerprint 0x" << fingerprint
               << " with an unknown physics hash 0x" << f.h << " (under CI=1 this fails)";
}

// The pose is read once per change of the robot's transform: a teleport, a step and a reset
// each show at once (a pose kept from before any of them would be wrong).
TEST(WorldPhysics, ThePoseFollowsEveryTeleportStepAndReset) {
  World world(tmprl::test::twoRooms(), 1, {});
  world.teleportRobot({{2.0, 1.5}, 0.5});
  EXPECT_NEAR(world.robotPose().position.x(), 2.0, 1e-6);
  EXPECT_NEAR(world.robotPose().yaw, 0.5, 1e-6);
  world.teleportRobot({{1.0, 1.0}, -1.0});
  EXPECT_NEAR(world.robotPose().position.x(), 1.0, 1e-6);
  EXPECT_NEAR(world.robotPose().yaw, -1.0, 1e-6);
  world.command(1.0, 0.0);
  const Pose2 before = world.robotPose();
  world.stepFor(0.5);
  EXPECT_GT((world.robotPose().position - before.position).norm(), 0.05);
  world.reset();
  const World fresh(tmprl::test::twoRooms(), 1, {});
  EXPECT_EQ(world.robotPose().position, fresh.robotPose().position);  // back at the world's start
}
