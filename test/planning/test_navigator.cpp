// The Navigator with physics in the loop: every goal is driven through the Bullet world on
// simulated time, with the lidar and the controller running.
#include <gtest/gtest.h>

#include <cmath>

#include "support/test_helpers.hpp"
#include "tmprl/planning/navigator.hpp"

using namespace tmprl;
using namespace tmprl::planning;
using world::Vec2;

namespace {

struct Rig {
  explicit Rig(std::uint64_t seed = 1)
      : spec(world::loadWorld(tmprl::test::worldPath("small"))),
        world(spec, seed),
        planner(spec, seed),
        navigator(world, planner) {}
  world::Pose2 landmark(const std::string& name) const {
    return spec.landmarks[spec.landmarkIndex(name)].pose;
  }
  NavGoal goal(const std::string& name, std::optional<DoorSet> open = std::nullopt) const {
    NavGoal g;
    g.pose = landmark(name);
    g.open = std::move(open);
    return g;
  }
  void openAllDoors() {
    world.stepFor(world.requestAllOpen() - world.time() + world.dt());
    // Answered; hinged leaves take their swing time on top.
    auto all_open = [&] {
      for (int d = 0; d < static_cast<int>(spec.doors.size()); ++d)
        if (!world.doorOpen(d)) return false;
      return true;
    };
    for (int k = 0; k < 1000 && !all_open(); ++k) world.step();
    ASSERT_TRUE(all_open());
  }
  world::WorldSpec spec;
  sim::World world;
  MotionPlanner planner;
  Navigator navigator;
};

double headingError(const world::Pose2& pose, double yaw) {
  return std::abs(world::wrapAngle(pose.yaw - yaw));
}

}  // namespace

TEST(Navigator, EveryLandmarkReachesEveryOtherWithoutContact) {
  Rig rig;
  rig.openAllDoors();
  const PursuitParams& pp = rig.navigator.config().pursuit;
  for (const auto& from : rig.spec.landmarks)
    for (const auto& to : rig.spec.landmarks) {
      if (from.name == to.name) continue;
      rig.world.teleportRobot(from.pose);
      const double t0 = rig.world.time();
      const NavResult r = rig.navigator.navigate(rig.goal(to.name));
      SCOPED_TRACE(from.name + " -> " + to.name);
      ASSERT_EQ(r.outcome, NavOutcome::Reached);
      EXPECT_EQ(r.contact_time, 0.0);
      EXPECT_LE((r.final_pose.position - to.pose.position).norm(), pp.goal_tolerance_xy + 0.01);
      EXPECT_LE(headingError(r.final_pose, to.pose.yaw), pp.goal_tolerance_yaw + 0.01);
      EXPECT_NEAR(r.sim_time, rig.world.time() - t0, 1e-9);
      // Driving takes at least the path at top speed, and the robot drives about the path.
      EXPECT_GE(r.sim_time, r.path_length / rig.spec.robot.maxLinearSpeed());
      EXPECT_NEAR(r.distance_driven, r.path_length, 0.05 * r.path_length + 0.2);
    }
}

TEST(Navigator, ClosedDoorBlocksInFrontOfItThenOpensTheWay) {
  Rig rig;
  const int door = rig.spec.doorIndex("door_a");
  const NavGoal through = rig.goal("desk_a", DoorSet::allOpen(rig.spec.doors.size()));
  const NavResult blocked = rig.navigator.navigate(through);
  ASSERT_EQ(blocked.outcome, NavOutcome::Blocked);
  EXPECT_EQ(blocked.blocked_door, door);
  EXPECT_EQ(blocked.contact_time, 0.0);
  EXPECT_FALSE(rig.world.robotInContact(0.02));
  // In front of it: on the corridor side, close, and facing it.
  const auto& d = rig.spec.doors[door];
  const Vec2 p = blocked.final_pose.position;
  EXPECT_EQ(rig.spec.regionAt(p), rig.spec.regionIndex("corridor"));
  EXPECT_LT((p - d.center).norm(), 1.0);
  const Vec2 to_door = d.center - p;
  EXPECT_LT(headingError(blocked.final_pose, std::atan2(to_door.y(), to_door.x())), 0.15);

  // Once it opens, the same goal is reached.
  const double opens_at = rig.world.requestOpen(door);
  rig.world.stepFor(opens_at - rig.world.time() + rig.world.dt());
  for (int k = 0; k < 1000 && !rig.world.doorOpen(door); ++k) rig.world.step();  // a leaf's swing
  ASSERT_TRUE(rig.world.doorOpen(door));
  const NavResult reached = rig.navigator.navigate(through);
  EXPECT_EQ(reached.outcome, NavOutcome::Reached);
  EXPECT_EQ(reached.contact_time, 0.0);
}

TEST(Navigator, UnreachableGoalIsNoPath) {
  Rig rig;
  const double t0 = rig.world.time();
  // Every door closed: room_a cannot be reached from the corridor.
  const NavResult r = rig.navigator.navigate(rig.goal("desk_a", DoorSet::allClosed(rig.spec.doors.size())));
  EXPECT_EQ(r.outcome, NavOutcome::NoPath);
  EXPECT_EQ(r.plan_status, PathStatus::NoPath);
  EXPECT_LT(rig.world.time() - t0, 2.5);  // no driving, only braking to rest
  NavGoal in_wall;
  in_wall.pose = {{4, 2}, 0.0};
  EXPECT_EQ(rig.navigator.navigate(in_wall).plan_status, PathStatus::InvalidGoal);
}

TEST(Navigator, BoxedInIsStuckWithoutHanging) {
  Rig rig;
  const world::Pose2 start{{4, 1}, 0.0};
  rig.world.teleportRobot(start);
  for (const auto& [x, y, w, h] : std::vector<std::array<double, 4>>{
           {4.0, 1.6, 1.3, 0.1}, {4.0, 0.4, 1.3, 0.1}, {3.4, 1.0, 0.1, 1.3}, {4.6, 1.0, 0.1, 1.3}}) {
    world::ObstacleSpec box;
    box.name = "box";
    box.pose = {{x, y}, 0.0};
    box.size = {w, h};
    rig.world.addObstacle(box);
  }
  rig.world.stepFor(0.2);  // a scan of the box
  const double t0 = rig.world.time();
  const NavResult r = rig.navigator.navigate(rig.goal("east_end"));
  EXPECT_EQ(r.outcome, NavOutcome::Stuck);
  EXPECT_EQ(r.contact_time, 0.0);
  EXPECT_LT(rig.world.time() - t0, rig.navigator.config().stuck_timeout + 5.0);
}

TEST(Navigator, GoesRoundAnObstacleTheMapDoesNotKnow) {
  Rig rig;
  world::ObstacleSpec crate;
  crate.name = "crate";
  crate.pose = {{6, 1.3}, 0.0};
  crate.size = {0.6, 0.6};
  rig.world.addObstacle(crate);
  rig.world.stepFor(0.2);
  const NavResult r = rig.navigator.navigate(rig.goal("east_end"));
  EXPECT_EQ(r.outcome, NavOutcome::Reached);
  EXPECT_GE(r.replans, 1);
  EXPECT_EQ(r.contact_time, 0.0);
}

TEST(Navigator, ReplansWhenPushedOffThePath) {
  Rig rig;
  rig.openAllDoors();
  NavigatorConfig config;
  bool pushed = false;
  config.on_tick = [&](sim::World& w, double elapsed) {
    if (pushed || elapsed < 3.0) return;
    pushed = true;
    const world::Pose2 p = w.robotPose();
    w.teleportRobot({p.position + Vec2(0, 0.6), p.yaw});  // 0.6 m sideways, still in the corridor
  };
  Navigator nav(rig.world, rig.planner, config);
  const NavResult r = nav.navigate(rig.goal("east_end"));
  EXPECT_TRUE(pushed);
  EXPECT_EQ(r.outcome, NavOutcome::Reached);
  EXPECT_GE(r.replans, 1);
  EXPECT_EQ(r.contact_time, 0.0);
}

TEST(Navigator, SameSeedSameTrajectory) {
  std::vector<world::Trajectory> runs;
  for (int run = 0; run < 2; ++run) {
    Rig rig(42);
    NavigatorConfig config;
    config.record_trajectory = true;
    Navigator nav(rig.world, rig.planner, config);
    rig.openAllDoors();
    const NavResult r = nav.navigate(rig.goal("desk_b"));
    ASSERT_EQ(r.outcome, NavOutcome::Reached);
    runs.push_back(r.trajectory);
  }
  ASSERT_EQ(runs[0].size(), runs[1].size());
  for (std::size_t i = 0; i < runs[0].size(); ++i) {
    EXPECT_EQ(runs[0][i].t, runs[1][i].t);
    EXPECT_EQ(runs[0][i].pose.position, runs[1][i].pose.position);
    EXPECT_EQ(runs[0][i].pose.yaw, runs[1][i].pose.yaw);
  }
}

TEST(Navigator, AGoalThatOutlastsItsTimeBudgetEndsTimeout) {
  // east_end is 10 m away: at 1.2 m/s at most, a 4 s budget runs out on the way.
  Rig rig;
  NavigatorConfig config;
  config.timeout = 4.0;
  Navigator nav(rig.world, rig.planner, config);
  rig.world.teleportRobot(rig.landmark("west_end"));
  const NavResult r = nav.navigate(rig.goal("east_end"));
  EXPECT_EQ(r.outcome, NavOutcome::Timeout);
  // Ends at the budget, on simulated time, and then brakes to rest (for at most 2 s).
  EXPECT_GE(r.sim_time, 4.0);
  EXPECT_LE(r.sim_time, 6.0);
  EXPECT_LT(rig.world.robotTwist().v, 0.05) << "at rest";
  EXPECT_GT(r.distance_driven, 1.0) << "it was driving, not stuck";
  EXPECT_LT(r.distance_driven, 4.0 * 1.2 + 0.1);
  // The default budget (30 s + 3x the path at the desired speed) lets the same goal finish.
  rig.world.teleportRobot(rig.landmark("west_end"));
  EXPECT_EQ(rig.navigator.navigate(rig.goal("east_end")).outcome, NavOutcome::Reached);
}

// A hinged door that the plan takes as open while its leaf is still on its way: the robot
// stops short of the leaf, waits for the lidar to show the doorway clear, and drives through
// without touching it. With a leaf that never moves, the goal ends Blocked, cleanly.
TEST(Navigator, WaitsAtAHingedDoorwayUntilTheLidarShowsItClear) {
  for (const bool opens : {true, false}) {
    SCOPED_TRACE(opens ? "the leaf swings open" : "the leaf stays shut");
    std::string text = tmprl::test::kTwoRooms;
    const std::string old = "    open_time: {mean: 2, stddev: 0.5}\n";
    text.replace(text.find(old), old.size(),
                 opens ? "    open_time: {mean: 7, stddev: 0}\n" : "    open_time: never\n");
    const world::WorldSpec spec = world::parseWorld(text, "two_rooms.yaml", ".");
    ASSERT_EQ(spec.doors[0].model, world::DoorModel::Hinge);
    sim::World world(spec, 1);
    MotionPlanner planner(spec, 1);
    world.requestOpen(0);
    NavGoal goal;
    goal.pose = spec.landmarks[spec.landmarkIndex("away")].pose;
    goal.open = DoorSet::allOpen(spec.doors.size());  // what a flag would say
    double crossed_at_angle = -1.0;
    Navigator watched(world, planner, [&] {
      NavigatorConfig c;
      c.on_tick = [&](sim::World& w, double) {
        if (crossed_at_angle < 0.0 && w.robotPose().position.x() > 5.0) crossed_at_angle = w.leafAngle(0);
      };
      return c;
    }());
    const NavResult r = watched.navigate(goal);
    EXPECT_EQ(r.contact_time, 0.0);
    if (opens) {
      EXPECT_EQ(r.outcome, NavOutcome::Reached);
      EXPECT_GT(crossed_at_angle, 80.0 * world::kPi / 180.0)
          << "went through before the leaf was out of the way";
    } else {
      EXPECT_EQ(r.outcome, NavOutcome::Blocked);
      EXPECT_EQ(r.blocked_door, 0);
      EXPECT_LT(world.robotPose().position.x(), 5.0);
    }
  }
}
