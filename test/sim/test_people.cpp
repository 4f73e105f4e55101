// People in a running world, with physics in the loop and on simulated time: they keep out of
// walls and off the robot, crowds walk in and out through their exits as their windows open and
// close, routes are walked as written, the lidar sees them, and the same seed gives the same
// walk. Doors answer by the time of day.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "support/test_helpers.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/world_loader.hpp"

using namespace tmprl::sim;
using namespace tmprl::world;

namespace {

double at(const char* hhmm) {
  return *parseTimeOfDay(hhmm);
}

// Distance from p to the nearest wall box.
double wallGap(const WorldSpec& w, const Vec2& p) {
  double best = 1e9;
  for (const auto& wall : w.walls)
    best = std::min(best, distanceToRect(p, wall.center(), wall.axis(), wall.halfLength(), wall.halfWidth()));
  return best;
}

WorldConfig startingAt(double t) {
  WorldConfig c;
  c.time_of_day = t;
  return c;
}

int presentOf(const World& w, const std::string& prefix) {
  int n = 0;
  for (const auto& p : w.people()) n += p.present && p.name.rfind(prefix, 0) == 0;
  return n;
}

}  // namespace

TEST(People, StayOutOfWallsAndInsideTheirRegionsThroughAClassBreak) {
  const WorldSpec spec = loadWorld(tmprl::test::worldPath("office-day"));
  World world(spec, 4, startingAt(at("10:52")));
  double worst = 1e9;
  int outside = 0;
  for (int k = 0; k < 6000; ++k) {  // a minute
    world.step();
    if (k % 10) continue;
    for (const auto& p : world.people()) {
      if (!p.present) continue;
      worst = std::min(worst, wallGap(spec, p.position) - p.radius);
      if (p.name.rfind("class_break", 0) == 0) {
        const int r = spec.regionAt(p.position);
        outside += std::find(spec.crowds[0].regions.begin(), spec.crowds[0].regions.end(), r) ==
                   spec.crowds[0].regions.end();
      }
    }
  }
  EXPECT_EQ(presentOf(world, "class_break"), 30);
  EXPECT_GE(worst, -1e-9) << "a walker overlapped a wall";
  EXPECT_EQ(outside, 0) << "a crowd member left its regions";
}

TEST(People, ACrowdWalksInThroughItsExitAndOutAgain) {
  const WorldSpec spec = loadWorld(tmprl::test::worldPath("office-day"));
  const Vec2 exit = spec.crowds[0].exits.at(0);
  World world(spec, 2, startingAt(at("10:49:50")));
  world.step();
  EXPECT_EQ(presentOf(world, "class_break"), 0);
  // Nobody appears anywhere but at the exit: where a member is first seen is next to it.
  std::vector<char> seen(world.people().size(), 0);
  for (std::size_t i = 0; i < seen.size(); ++i) seen[i] = world.people()[i].name.rfind("class_break", 0) != 0;
  double farthest_new = 0.0;
  while (world.timeOfDay() < at("10:52")) {
    world.step();
    const auto people = world.people();
    for (std::size_t i = 0; i < people.size(); ++i)
      if (people[i].present && !seen[i]) {
        seen[i] = 1;
        farthest_new = std::max(farthest_new, (people[i].position - exit).norm());
      }
  }
  EXPECT_EQ(presentOf(world, "class_break"), 30) << "one walks in every 1.5 s";
  EXPECT_LT(farthest_new, 0.5) << "a member appeared away from the exit";
  // At 11:10 they leave through it; by 11:12 the corridor is empty again.
  World late(spec, 2, startingAt(at("11:09:30")));
  late.step();
  EXPECT_EQ(presentOf(late, "class_break"), 30);
  while (late.timeOfDay() < at("11:13")) late.step();
  EXPECT_EQ(presentOf(late, "class_break"), 0);
}

TEST(People, ARouteIsWalkedThereAndBackAndOnlyInItsWindow) {
  const WorldSpec spec = loadWorld(tmprl::test::worldPath("office-day"));
  World world(spec, 1, startingAt(at("07:00")));
  world.step();
  // The courier walks the south corridor all day; the visitor only from 08:30.
  EXPECT_EQ(presentOf(world, "courier"), 1);
  EXPECT_EQ(presentOf(world, "visitor"), 0);
  double min_x = 1e9, max_x = -1e9;
  for (int k = 0; k < 12000; ++k) {  // two minutes: more than a round of 2 x 40 m at 1.1 m/s
    world.step();
    for (const auto& p : world.people())
      if (p.name == "courier") {
        min_x = std::min(min_x, p.position.x());
        max_x = std::max(max_x, p.position.x());
        EXPECT_NEAR(p.position.y(), 2.0, 0.3);
      }
  }
  EXPECT_LT(min_x, 15.5);
  EXPECT_GT(max_x, 54.5);
  World later(spec, 1, startingAt(at("09:00")));
  later.step();
  EXPECT_EQ(presentOf(later, "visitor"), 1);
}

TEST(People, NeverOverlapTheRobotAndYieldToIt) {
  // The robot parked across the busy corridor: walkers wait or go round, and never touch it.
  const WorldSpec spec = loadWorld(std::string(TMPRL_TEST_DATA_DIR) + "/worlds/busy_corridor.yaml");
  World world(spec, 5);
  world.teleportRobot({{12.0, 1.5}, 1.57});
  double closest = 1e9;
  for (int k = 0; k < 6000; ++k) {
    world.step();
    for (const auto& p : world.people())
      if (p.present) closest = std::min(closest, (p.position - world.robotPose().position).norm() - p.radius);
  }
  EXPECT_GE(closest, spec.robot.footprint_radius) << "a walker overlapped the robot";
  EXPECT_EQ(world.personContacts().robot_moving, 0);
  EXPECT_LT((world.robotPose().position - Vec2(12.0, 1.5)).norm(), 1e-3) << "the robot was pushed";
}

TEST(People, TheGuaranteesHoldWithoutTheSocialForce) {
  // With no repulsion from walls or the robot at all, walkers still never overlap either: the
  // pedestrian model stops them there (what the social force otherwise makes rare).
  const WorldSpec spec = loadWorld(std::string(TMPRL_TEST_DATA_DIR) + "/worlds/busy_corridor.yaml");
  WorldConfig config;
  config.pedestrians.wall_strength = 0.0;
  config.pedestrians.robot_strength = 0.0;
  World world(spec, 5, config);
  world.teleportRobot({{12.0, 1.5}, 1.57});
  double to_robot = 1e9, to_wall = 1e9;
  for (int k = 0; k < 6000; ++k) {
    world.step();
    for (const auto& p : world.people())
      if (p.present) {
        to_robot = std::min(to_robot, (p.position - world.robotPose().position).norm() - p.radius);
        to_wall = std::min(to_wall, wallGap(spec, p.position) - p.radius);
      }
  }
  EXPECT_GE(to_robot, spec.robot.footprint_radius - 1e-9);
  EXPECT_GE(to_wall, -1e-9);
  EXPECT_LT((world.robotPose().position - Vec2(12.0, 1.5)).norm(), 1e-3) << "the robot was pushed";
}

TEST(People, ARouteThatDoesNotLoopIsWalkedBackAlongItself) {
  const WorldSpec spec = tmprl::test::twoRooms(R"(
people:
  - {name: pacer, route: [[1, 1], [1, 5], [4, 5]], speed: 1.2, loop: false}
)");
  World world(spec, 1);
  world.teleportRobot({{8, 3}, 0.0});
  // The order in which it passes its waypoints: 0, 1, 2, 1, 0, 1, 2 ...
  std::vector<int> order;
  for (int k = 0; k < 4000 && order.size() < 7; ++k) {
    world.step();
    const Vec2 p = world.people()[0].position;
    for (int i = 0; i < 3; ++i)
      if ((p - spec.people[0].route[i]).norm() < 0.45 && (order.empty() || order.back() != i))
        order.push_back(i);
  }
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 1, 0, 1, 2}))
      << "a route without a loop goes back the way it came";
}

TEST(People, TheLidarSeesThemAsCircles) {
  const WorldSpec spec = loadWorld(std::string(TMPRL_TEST_DATA_DIR) + "/worlds/busy_corridor.yaml");
  World world(spec, 7);
  world.teleportRobot({{12.0, 0.5}, 1.5707963267948966});  // facing north, across the corridor
  world.step();
  for (const auto& p : world.people()) {
    if (!p.present) continue;
    // A ray from the robot straight at the walker's centre ends on its circle.
    const Vec2 from = world.robotPose().position;
    const Vec2 d = p.position - from;
    const LidarScan s = world.scanFrom({from, std::atan2(d.y(), d.x())});
    const double expected = d.norm() - p.radius;
    if (s.ranges[0] < expected - 1e-3) continue;  // someone else is in the way
    EXPECT_NEAR(s.ranges[0], expected, 1e-3) << p.name;
  }
}

TEST(People, TheSameSeedAndStartGiveTheSameWalk) {
  const WorldSpec spec = loadWorld(tmprl::test::worldPath("office-day"));
  World a(spec, 9, startingAt(at("10:55"))), b(spec, 9, startingAt(at("10:55"))),
      c(spec, 10, startingAt(at("10:55")));
  for (int k = 0; k < 3000; ++k) {
    a.step();
    b.step();
    c.step();
  }
  const auto pa = a.people(), pb = b.people(), pc = c.people();
  bool differs = false;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].position, pb[i].position) << pa[i].name;  // bit for bit
    differs = differs || pa[i].position != pc[i].position;
  }
  EXPECT_TRUE(differs) << "another seed should give another walk";
  // And reset(seed) is a new world.
  a.reset(9, at("10:55"));
  for (int k = 0; k < 3000; ++k) a.step();
  const auto again = a.people();
  for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_EQ(again[i].position, pa[i].position) << pa[i].name;
}

TEST(People, DoorsAnswerByTheTimeOfDay) {
  const WorldSpec spec = loadWorld(tmprl::test::worldPath("office-day"));
  const int top = spec.doorIndex("door_top"), bottom = spec.doorIndex("door_bottom");
  double morning = 0.0, lunch = 0.0;
  const int n = 200;
  World w(spec, 1);
  for (int k = 0; k < n; ++k) {
    w.reset(100 + k, at("09:00"));
    morning += w.requestOpen(top) / n;
    w.reset(100 + k, at("12:15"));
    lunch += w.requestOpen(top) / n;
  }
  EXPECT_NEAR(morning, 20.0, 3.0);  // N(20, 10) truncated at zero: a mean a little above 20
  EXPECT_NEAR(lunch, 90.0, 6.0);    // N(90, 30)
  World evening(spec, 1, startingAt(at("17:45")));
  EXPECT_TRUE(std::isinf(evening.requestOpen(bottom)));
  World afternoon(spec, 1, startingAt(at("17:29")));
  EXPECT_TRUE(std::isfinite(afternoon.requestOpen(bottom)));
}

TEST(People, AWorldWithoutPeopleHasNone) {
  World world(loadWorld(tmprl::test::worldPath("office")), 1);
  world.step();
  EXPECT_TRUE(world.people().empty());
  EXPECT_EQ(world.peoplePresent(), 0);
  EXPECT_EQ(world.timeOfDay(), kDefaultTimeOfDay + world.dt());
}

TEST(People, CrowdMembersWalkRoundARobotInTheirWayInsteadOfLeaningOnIt) {
  // The robot parked in the real floor's main corridor through a class break: members whose
  // way runs through its spot choose another; nobody stands pressed against it for long.
  const WorldSpec spec = loadWorld(tmprl::test::worldPath("bwi-3ne-day"));
  World world(spec, 4, startingAt(at("10:53")));
  world.teleportRobot({{9.17, 15.23}, 0.0});
  const double touching = spec.robot.footprint_radius + 0.01;
  std::vector<double> since(world.people().size(), -1.0);
  double longest = 0.0;
  for (int k = 0; k < 12000; ++k) {  // two minutes
    world.step();
    const auto people = world.people();
    for (std::size_t i = 0; i < people.size(); ++i) {
      const bool at_robot =
          people[i].present &&
          (people[i].position - world.robotPose().position).norm() - people[i].radius < touching;
      if (!at_robot) {
        since[i] = -1.0;
        continue;
      }
      if (since[i] < 0) since[i] = world.time();
      longest = std::max(longest, world.time() - since[i]);
    }
  }
  EXPECT_LT(longest, 10.0) << "a member leaned on the robot for " << longest << " s";
  EXPECT_EQ(world.personContacts().robot_moving, 0);
}

namespace {

// A corridor 14 m long and 1.2 m wide with one person walking east along its middle.
WorldSpec corridorWithAWalker(double from_x, double speed) {
  char walker[128];
  std::snprintf(walker, sizeof walker,
                "  - {name: walker, route: [[%.2f, 0.6], [13.5, 0.6]], speed: %.2f, loop: false}\n", from_x,
                speed);
  const std::string text = R"(
walls:
  - [0, 0, 14, 0]
  - [14, 0, 14, 1.2]
  - [14, 1.2, 0, 1.2]
  - [0, 1.2, 0, 0]
regions:
  - {name: hall, kind: corridor, rect: [0, 0, 14, 1.2]}
landmarks:
  - {name: home, pose: [0.6, 0.6, 0]}
start: {landmark: home}
people:
)" + std::string(walker);
  return parseWorld(text, "corridor.yaml", ".");
}

}  // namespace

TEST(People, AContactIsBlamedOnWhoeverMovedIntoTheOther) {
  // People who do not shy from the robot, so that they touch it at all.
  WorldConfig config;
  config.pedestrians.robot_strength = 0.0;
  {
    // The robot parked across the corridor: the walker walks into it and stops there.
    World world(corridorWithAWalker(1.0, 1.0), 1, config);
    world.teleportRobot({{7.0, 0.6}, 1.57});
    world.stepFor(12.0);
    const PersonContacts& c = world.personContacts();
    std::printf("parked robot: %d moving, %d stopped\n", c.robot_moving, c.robot_stopped);
    EXPECT_GE(c.robot_stopped, 1) << "the walker touched the parked robot";
    EXPECT_EQ(c.robot_moving, 0) << "a parked robot ran into nobody";
  }
  {
    // The robot drives at 0.8 m/s behind a walker at 0.3 m/s and catches them up.
    World world(corridorWithAWalker(4.0, 0.3), 1, config);
    world.teleportRobot({{1.0, 0.6}, 0.0});
    double first_touch = -1.0;
    for (int k = 0; k < 1500 && first_touch < 0.0; ++k) {
      world.command(0.8, 0.0);
      world.step();
      if (world.personContacts().total() > 0) first_touch = world.time();
    }
    ASSERT_GT(first_touch, 0.0) << "the robot never caught the walker up";
    EXPECT_EQ(world.personContacts().robot_moving, 1) << "the robot ran into the walker";
    EXPECT_EQ(world.personContacts().robot_stopped, 0);
  }
}
