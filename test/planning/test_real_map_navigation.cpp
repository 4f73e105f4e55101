// Navigation on BWI's real 3NE floor (worlds/bwi-3ne.yaml): static geometry from the map, doors
// from BWI's door file, everything driven through the physics on simulated time.
#include <gtest/gtest.h>

#include "support/test_helpers.hpp"
#include "tmprl/planning/navigator.hpp"

using namespace tmprl;
using namespace tmprl::planning;
using world::Vec2;

namespace {

struct Floor {
  Floor() : spec(world::loadWorld(tmprl::test::worldPath("bwi-3ne"))), world(spec, 7), planner(spec, 7) {}
  world::Pose2 approach(const std::string& door, const std::string& region) const {
    const auto& d = spec.doors[spec.doorIndex(door)];
    return d.approach[d.sideOf(spec.regionIndex(region))];
  }
  world::WorldSpec spec;
  sim::World world;
  MotionPlanner planner;
};

}  // namespace

TEST(RealMapNavigation, DrivesAcrossTheCorridorComponentWithTheDoorsClosed) {
  Floor f;
  NavigatorConfig config;
  Navigator nav(f.world, f.planner, config);
  // The corridors, the open area and the rooms they open onto are one component.
  const std::vector<std::pair<std::string, world::Pose2>> goals = {
      {"o3_410f in l3_410", f.spec.landmarks[f.spec.landmarkIndex("o3_410f")].pose},
      {"d3_414b2 from l3_400", f.approach("d3_414b2", "l3_400")},
      {"d3_436a from l3_400 (the far east)", f.approach("d3_436a", "l3_400")},
      {"d3_414b1 from l3_500", f.approach("d3_414b1", "l3_500")},
      {"d3_502 from l3_500", f.approach("d3_502", "l3_500")},
  };
  for (const auto& [what, pose] : goals) {
    SCOPED_TRACE(what);
    NavGoal g;
    g.pose = pose;
    const NavResult r = nav.navigate(g);
    ASSERT_EQ(r.outcome, NavOutcome::Reached);
    EXPECT_EQ(r.contact_time, 0.0);
    EXPECT_LE((r.final_pose.position - pose.position).norm(), config.pursuit.goal_tolerance_xy + 0.01);
  }
}

TEST(RealMapNavigation, EntersTheTargetRoomByEachOfItsThreeDoors) {
  Floor f;
  f.world.stepFor(f.world.requestAllOpen() - f.world.time() + f.world.dt());
  const int target = f.spec.regionIndex("l3_414b");
  for (const auto& [door, outside] : std::vector<std::pair<std::string, std::string>>{
           {"d3_414b2", "l3_400"}, {"d3_414b3", "l3_414"}, {"d3_414b1", "l3_500"}}) {
    SCOPED_TRACE(door);
    const int d = f.spec.doorIndex(door);
    f.world.teleportRobot(f.approach(door, outside));
    // Only this door may be passed, so the drive must go through it.
    NavGoal g;
    g.pose = f.approach(door, "l3_414b");
    g.open = DoorSet::allClosed(f.spec.doors.size());
    g.open->set(d, true);
    NavigatorConfig config;
    config.record_trajectory = true;
    Navigator nav(f.world, f.planner, config);
    const NavResult r = nav.navigate(g);
    ASSERT_EQ(r.outcome, NavOutcome::Reached);
    EXPECT_EQ(r.contact_time, 0.0);
    EXPECT_EQ(f.spec.regionAt(r.final_pose.position), target);
    // It crossed the doorway: from one side of the door's line to the other, within its width.
    const auto& spec_door = f.spec.doors[d];
    bool crossed = false;
    for (std::size_t i = 1; i < r.trajectory.size(); ++i) {
      const Vec2 a = r.trajectory[i - 1].pose.position, b = r.trajectory[i].pose.position;
      const Vec2 e0 = spec_door.center - 0.5 * spec_door.width * spec_door.axis();
      const Vec2 e1 = spec_door.center + 0.5 * spec_door.width * spec_door.axis();
      crossed |= world::segmentsIntersect(a, b, e0, e1);
    }
    EXPECT_TRUE(crossed);
  }
}
