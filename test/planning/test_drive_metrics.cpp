// DriveMetrics: what a Navigator drive adds to its metrics, at its ticks: the people present,
// and each touch of a wall counted once, when it begins; and a whole drive's metrics.
#include <gtest/gtest.h>

#include <cmath>
#include "support/test_helpers.hpp"

#include "tmprl/planning/drive_metrics.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::planning {
namespace {

TEST(DriveMetrics, ATouchCountsOnceHoweverLongItLasts) {
  sim::World world(tmprl::test::twoRooms(), 1);
  DriveMetrics watch;
  double t = 0.0;
  auto tickAt = [&](const world::Pose2& pose, int ticks) {
    world.teleportRobot(pose);
    for (int k = 0; k < ticks; ++k) {
      world.step();
      watch.tick(world, t += 0.05);
    }
  };
  const world::Pose2 on_wall{world::Vec2(0.29, 3.0), 0.0}, free{world::Vec2(2.0, 3.0), 0.0};
  tickAt(on_wall, 5);  // one touch, five ticks long
  ASSERT_TRUE(world.robotInContact());
  tickAt(free, 3);
  tickAt(on_wall, 2);  // a second touch
  NavResult r;
  r.outcome = NavOutcome::Stuck;
  r.trajectory = {{0.0, on_wall}, {0.5, free}};
  NavGoal goal;
  goal.pose = free;
  const world::NavMetrics m = watch.finish(world, r, goal);
  EXPECT_EQ(m.collisions.wall, 2);
  EXPECT_EQ(m.collisions.person, 0);
  EXPECT_FALSE(m.success);
  EXPECT_TRUE(std::isnan(m.spl)) << "no plan: no shortest path";
}

TEST(DriveMetrics, ADriveAmongPeopleHasItsMetrics) {
  const world::WorldSpec spec = world::loadWorld(tmprl::test::worldPath("office-day"));
  NavigatorConfig config;
  sim::WorldConfig wc;
  wc.time_of_day = 10 * 3600 + 52 * 60;  // the class break
  sim::World world(spec, 1, wc);
  MotionPlanner planner(spec, 1);
  DriveMetrics watch;
  config.record_trajectory = true;
  config.on_tick = [&](sim::World& w, double elapsed) { watch.tick(w, elapsed); };
  NavGoal goal;
  goal.pose = *spec.placePose("door_top@corridor_n8");
  goal.open = DoorSet::allClosed(spec.doors.size());
  const NavResult r = Navigator(world, planner, config).navigate(goal);
  const world::NavMetrics m = watch.finish(world, r, goal);
  ASSERT_EQ(r.outcome, NavOutcome::Reached);
  EXPECT_TRUE(m.success);
  EXPECT_NEAR(m.shortest_path, r.path_length, 1e-12);
  EXPECT_NEAR(m.path_length, r.distance_driven, 0.05 * r.distance_driven);
  EXPECT_GT(m.spl, 0.9);
  EXPECT_LT(m.min_person_distance, 3.6) << "it met the crowd";
  EXPECT_GT(m.time_social + m.time_personal + m.time_intimate, 0.0);
  EXPECT_EQ(m.collisions.person, r.person_contacts.total());
}

}  // namespace
}  // namespace tmprl::planning
