// Navigation among people, with physics in the loop and on simulated time: a class break costs
// time, the robot never runs into anyone, a corridor that stays jammed ends the goal Blocked,
// and an obstacle that does not move is still Stuck (docs/people.md).
#include <gtest/gtest.h>

#include <iostream>

#include "support/test_helpers.hpp"
#include "tmprl/planning/navigator.hpp"
#include "tmprl/world/world_loader.hpp"

using namespace tmprl;
using namespace tmprl::planning;

namespace {

std::string dataWorld(const std::string& name) {
  return std::string(TMPRL_TEST_DATA_DIR) + "/worlds/" + name + ".yaml";
}

NavResult drive(const world::WorldSpec& spec, MotionPlanner& planner, const world::Pose2& from,
                const world::Pose2& to, std::uint64_t seed, double time_of_day, NavigatorConfig config = {}) {
  sim::WorldConfig wc;
  wc.time_of_day = time_of_day;
  sim::World world(spec, seed, wc);
  world.teleportRobot(from);
  Navigator nav(world, planner, config);
  NavGoal goal;
  goal.pose = to;
  return nav.navigate(goal);
}

}  // namespace

TEST(Crowds, AClassBreakCostsTimeWithoutTouchingAnyone) {
  const world::WorldSpec spec = world::loadWorld(tmprl::test::worldPath("office-day"));
  MotionPlanner planner(spec, 1);
  const world::Pose2 from = spec.landmarks[spec.landmarkIndex("start_area")].pose;
  const auto& top = spec.doors[spec.doorIndex("door_top")];
  const world::Pose2 to = top.approach[top.sideOf(spec.regionIndex("corridor_n8"))];
  const NavResult morning = drive(spec, planner, from, to, 1, *world::parseTimeOfDay("09:00"));
  const NavResult brk = drive(spec, planner, from, to, 1, *world::parseTimeOfDay("10:55"));
  ASSERT_EQ(morning.outcome, NavOutcome::Reached);
  ASSERT_EQ(brk.outcome, NavOutcome::Reached);
  EXPECT_GE(brk.sim_time, 1.3 * morning.sim_time)
      << morning.sim_time << " s at 09:00, " << brk.sim_time << " s at 10:55";
  EXPECT_EQ(morning.person_contacts.total(), 0);
  EXPECT_EQ(brk.person_contacts.total(), 0);
  RecordProperty("sim_s_0900", std::to_string(morning.sim_time));
  RecordProperty("sim_s_1055", std::to_string(brk.sim_time));
}

TEST(Crowds, TwoHundredCrossingsAmongTenPeopleWithoutRunningIntoAnyone) {
  const world::WorldSpec spec = world::loadWorld(dataWorld("busy_corridor"));
  ASSERT_EQ(spec.people.size(), 10u);
  MotionPlanner planner(spec, 1);
  const world::Pose2 west = spec.landmarks[spec.landmarkIndex("west")].pose;
  const world::Pose2 east = spec.landmarks[spec.landmarkIndex("east")].pose;
  int moving = 0, stopped = 0, reached = 0;
  for (int k = 0; k < 200; ++k) {
    const bool eastward = k % 2 == 0;
    const NavResult r = drive(spec, planner, eastward ? west : east, eastward ? east : west, 1000 + k,
                              world::kDefaultTimeOfDay);
    moving += r.person_contacts.robot_moving;
    stopped += r.person_contacts.robot_stopped;
    reached += r.outcome == NavOutcome::Reached;
  }
  EXPECT_EQ(moving, 0) << "touches the robot made while moving";
  EXPECT_EQ(reached, 200);
  RecordProperty("contacts_robot_moving", moving);
  RecordProperty("contacts_robot_stopped", stopped);
  std::cout << "200 crossings: " << moving << " touches by the moving robot, " << stopped
            << " by people against a stopped robot\n";
}

TEST(Crowds, AThrongIsCrossedSlowlyWithoutTouchingAnyone) {
  const world::WorldSpec spec = world::loadWorld(dataWorld("pacing"));
  world::WorldSpec empty = spec;
  empty.crowds.clear();
  MotionPlanner planner(spec, 1), bare(empty, 1);
  for (std::uint64_t seed : {3, 4}) {
    const NavResult through =
        drive(spec, planner, spec.landmarks[0].pose, spec.landmarks[1].pose, seed, world::kDefaultTimeOfDay);
    const NavResult clear =
        drive(empty, bare, spec.landmarks[0].pose, spec.landmarks[1].pose, seed, world::kDefaultTimeOfDay);
    EXPECT_EQ(through.outcome, NavOutcome::Reached) << toString(through.outcome);
    EXPECT_GT(through.sim_time, 1.5 * clear.sim_time) << "the robot slows among people";
    EXPECT_EQ(through.person_contacts.total(), 0);
  }
}

TEST(Crowds, AWayThatKeepsMovingButNeverClearsEndsBlockedAfterTheJamTimeout) {
  // Across the small world's corridor, a row of posts too close for the robot to pass, and
  // behind them, seen through the gaps, something that moves to and fro every second (people
  // who never leave a way through): the robot waits, since what it sees moves, and gives up after
  // jam_timeout. The same posts with nothing moving are a still obstacle: Stuck, as before.
  const world::WorldSpec spec = world::loadWorld(tmprl::test::worldPath("small"));
  MotionPlanner planner(spec, 1);
  for (const bool moving : {true, false}) {
    sim::World world(spec, 3);
    world.teleportRobot(spec.landmarks[spec.landmarkIndex("west_end")].pose);
    for (double y : {0.15, 0.55, 0.95, 1.35, 1.75}) {
      world::ObstacleSpec post;
      post.name = "post";
      post.shape = world::ObstacleSpec::Shape::Cylinder;
      post.radius = 0.1;
      post.pose = {{6.0, y}, 0.0};
      world.addObstacle(post);
    }
    NavigatorConfig config;
    config.jam_timeout = 20.0;
    int handle = -1, shifts = 0;
    double shifted_at = -1.0;
    config.on_tick = [&](sim::World& w, double elapsed) {
      if (!moving || elapsed - shifted_at < 1.0) return;
      shifted_at = elapsed;
      if (handle >= 0) w.removeObstacle(handle);
      world::ObstacleSpec walker;
      walker.name = "walker";
      walker.pose = {{7.0, shifts++ % 2 ? 0.5 : 1.5}, 0.0};
      walker.size = {0.4, 0.4};
      handle = w.addObstacle(walker);
    };
    Navigator nav(world, planner, config);
    NavGoal goal;
    goal.pose = spec.landmarks[spec.landmarkIndex("east_end")].pose;
    const NavResult r = nav.navigate(goal);
    EXPECT_EQ(r.contact_time, 0.0);
    if (moving) {
      EXPECT_EQ(r.outcome, NavOutcome::Blocked) << toString(r.outcome);
      EXPECT_EQ(r.blocked_door, -1) << "no door: a jam";
      EXPECT_GT(r.sim_time, config.jam_timeout);
      EXPECT_LT(r.sim_time, config.jam_timeout + 15.0);
    } else {
      EXPECT_EQ(r.outcome, NavOutcome::Stuck) << toString(r.outcome);
      EXPECT_LT(r.sim_time, config.jam_timeout);
    }
  }
}
