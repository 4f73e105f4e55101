// Quiet time (docs/simulation.md, "Quiet time"): while nothing can move, the world skips the steps
// to the next event, and leaves everything as stepping them would: the same poses, scans and
// noise to the bit, whatever comes after. Each test drives a world with quiet_jumps on and one
// with it off through the same script and compares them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "support/test_helpers.hpp"
#include "tmprl/sim/world.hpp"

using namespace tmprl::sim;
using namespace tmprl::world;

using tmprl::test::twoRoomsWith;

namespace {

World makeWorld(const WorldSpec& spec, bool jumps) {
  WorldConfig c;
  c.quiet_jumps = jumps;
  return World(spec, 11, c);
}

// Everything a later step can see: the clock, the robot, the doors, the latest scan (its noise
// included) and the count of scans.
std::vector<double> fingerprint(const World& w) {
  const Pose2 p = w.robotPose();
  const Twist t = w.robotTwist();
  std::vector<double> f{w.time(),
                        static_cast<double>(w.steps()),
                        static_cast<double>(w.scanCount()),
                        p.position.x(),
                        p.position.y(),
                        p.yaw,
                        t.v,
                        t.omega,
                        w.scan().time};
  for (int d = 0; d < static_cast<int>(w.spec().doors.size()); ++d) {
    f.push_back(w.leafAngle(d));
    f.push_back(static_cast<double>(w.leafState(d)));
  }
  for (float r : w.scan().ranges) f.push_back(r);
  return f;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// A controller that follows its lidar, so that a noise stream left elsewhere steers elsewhere.
void reactiveCommand(World& w) {
  const LidarScan& s = w.scan();
  double front = s.range_max, left = 0.0, right = 0.0;
  for (int i = 0; i < static_cast<int>(s.ranges.size()); ++i) {
    const double a = wrapAngle(s.angleOf(i));
    if (std::abs(a) < 0.4) front = std::min<double>(front, s.ranges[i]);
    (a > 0 ? left : right) += std::abs(a) < 1.2 ? s.ranges[i] : 0.0;
  }
  w.command(0.6 * std::clamp((front - 0.7) / 1.0, 0.0, 1.0), 0.02 * (left - right));
}

// The script: up to the door, stop, ask it open and wait (advance), drive through it on the lidar,
// stand while its closer shuts it, ask again and stand for a minute (stepFor). The fingerprint
// after every phase, and every step of the drive.
struct Script {
  std::vector<std::vector<double>> prints;
  double first_wait_steps = 0;
};

Script run(World& w) {
  Script out;
  w.command(0.5, 0.0);
  for (int i = 0; i < 150; ++i) w.step();
  w.command(0.0, 0.0);
  for (int i = 0; i < 50; ++i) w.step();
  out.prints.push_back(fingerprint(w));
  w.requestOpen(0);
  const std::int64_t asked = w.steps();
  while (!w.doorOpen(0)) w.advance(1 << 20);
  out.first_wait_steps = static_cast<double>(w.steps() - asked);
  out.prints.push_back(fingerprint(w));
  for (int i = 0; i < 900; ++i) {
    if (i % 10 == 0) reactiveCommand(w);
    w.step();
    out.prints.push_back(fingerprint(w));
  }
  w.command(0.0, 0.0);
  w.stepFor(20.0);
  out.prints.push_back(fingerprint(w));
  w.requestOpen(0);
  w.stepFor(60.0);
  out.prints.push_back(fingerprint(w));
  return out;
}

}  // namespace

TEST(QuietTime, AJumpedWaitLeavesTheWorldAsTheSteppedOne) {
  for (const std::string& door : {std::string("    open_time: {mean: 30, stddev: 5}\n    closes_after: 4\n"),
                                  std::string("    open_time: {mean: 30, stddev: 5}\n    model: vanish\n")}) {
    SCOPED_TRACE(door);
    const WorldSpec spec = twoRoomsWith(door);
    World jumping = makeWorld(spec, true), stepping = makeWorld(spec, false);
    const Script a = run(jumping), b = run(stepping);
    ASSERT_EQ(a.prints.size(), b.prints.size());
    for (std::size_t i = 0; i < a.prints.size(); ++i)
      ASSERT_TRUE(sameBits(a.prints[i], b.prints[i])) << "print " << i;
    EXPECT_EQ(stepping.stepsSkipped(), 0);
    // Nearly all of the first wait was skipped (it is quiet once the wheels have stopped).
    EXPECT_GT(jumping.stepsSkipped(), 0.9 * a.first_wait_steps);
    std::printf("first wait %.0f steps; %lld steps skipped in all of %lld\n", a.first_wait_steps,
                static_cast<long long>(jumping.stepsSkipped()), static_cast<long long>(jumping.steps()));
    // The drive went through the doorway into the east room.
    EXPECT_GT(jumping.robotPose().position.x(), 5.5);
  }
}

// A robot that touches something, moves, or waits on a swinging leaf is not quiet; nor is a world
// with people in it; nor one whose jumps are off.
TEST(QuietTime, NothingIsSkippedWhileSomethingCanMove) {
  const WorldSpec spec = twoRoomsWith("    open_time: {mean: 30, stddev: 5}\n");
  World w = makeWorld(spec, true);
  // Steps until the world is quiet (the broadphase settles within a few dozen steps of a move).
  auto settle = [&w] {
    for (int i = 0; i < 200; ++i) {
      if (w.quiet()) return true;
      w.step();
    }
    return false;
  };
  EXPECT_FALSE(w.quiet()) << "before the first step";
  EXPECT_TRUE(settle());
  w.command(0.3, 0.0);
  EXPECT_FALSE(w.quiet()) << "commanded to move";
  EXPECT_EQ(w.advance(100), 1);
  w.command(0.0, 0.0);
  EXPECT_TRUE(settle()) << "stopped again";
  // Against the wall of the west room: in contact, the solver may still push.
  w.teleportRobot(Pose2{Vec2(spec.robot.footprint_radius + 0.002, 1.0), kPi});
  EXPECT_FALSE(w.quiet()) << "teleported";
  for (int i = 0; i < 200; ++i) w.step();
  ASSERT_TRUE(w.robotInContact(0.05));
  EXPECT_FALSE(w.quiet()) << "touching the wall";
  EXPECT_EQ(w.advance(100), 1);
  w.teleportRobot(Pose2{Vec2(4.0, 3.0), 0.0});
  EXPECT_TRUE(settle());
  // A door put open at once moves its box in Bullet's broadphase, which then re-sorts its tree
  // of still bodies for a few dozen steps: not quiet until that is done (the tree orders the
  // pairs the robot meets later), though nothing visibly moves.
  w.propOpen(0);
  for (int i = 0; i < 3; ++i) w.step();
  EXPECT_FALSE(w.quiet()) << "the broadphase still re-sorting";
  EXPECT_TRUE(settle());
  w.closeDoor(0);
  w.propOpen(0);
  w.closeDoor(0);  // a hinged leaf swings shut
  EXPECT_FALSE(w.quiet()) << "a leaf swinging";

  WorldConfig off;
  off.quiet_jumps = false;
  World stepping(spec, 11, off);
  for (int i = 0; i < 200; ++i) stepping.step();
  EXPECT_FALSE(stepping.quiet());
  EXPECT_EQ(stepping.advance(100), 1);

  World with_people(tmprl::test::twoRooms(R"(
people:
  - {name: ann, route: [[7, 1], [7, 5]], speed: 1.0}
)"),
                    11, {});
  for (int i = 0; i < 200; ++i) with_people.step();
  EXPECT_FALSE(with_people.quiet());
}

// A jump stops short of the step at which the door opens: that step is taken, and the door opens
// at the same step as it does when stepped.
TEST(QuietTime, AJumpStopsShortOfTheOpening) {
  const WorldSpec spec = twoRoomsWith("    open_time: {mean: 30, stddev: 5}\n    model: vanish\n");
  World jumping = makeWorld(spec, true), stepping = makeWorld(spec, false);
  for (World* w : {&jumping, &stepping}) {
    w->step();
    w->step();
    w->requestOpen(0);
  }
  std::int64_t jumps = 0;
  while (!jumping.doorOpen(0)) jumps += jumping.advance(1 << 20) > 1 ? 1 : 0;
  while (!stepping.doorOpen(0)) stepping.step();
  EXPECT_EQ(jumping.steps(), stepping.steps());
  EXPECT_GE(jumping.time(), jumping.doors().openTime(0));
  EXPECT_LT(jumping.time() - jumping.dt(), jumping.doors().openTime(0));
  EXPECT_EQ(jumps, 1) << "one jump, then the opening step";
  EXPECT_TRUE(sameBits(fingerprint(jumping), fingerprint(stepping)));
}
