// Worlds imported from the messy-annotation corpus (test/data/messy_maps/, repaired by
// import-ros) run: the robot drives across each through the physics, and a door that the
// repairs left unreachable from one side is never planned through.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/test_helpers.hpp"
#include "tmprl/planning/navigator.hpp"
#include "tmprl/planning/symbolic_domain.hpp"
#include "tmprl/world/ros_map.hpp"

using namespace tmprl;
using namespace tmprl::planning;
namespace fs = std::filesystem;

namespace {

world::WorldSpec importCorpusMap(const std::string& map) {
  return world::importRos(tmprl::test::messyMapImport(map));
}

}  // namespace

TEST(MessyMaps, TheRobotDrivesAcrossEveryRepairedFloor) {
  for (const std::string map : {"clean", "split_region", "overlap", "door_short", "door_stale",
                                "empty_region", "painted_door", "cluttered_approach", "everything"}) {
    SCOPED_TRACE(map);
    const world::WorldSpec spec = importCorpusMap(map);
    sim::World world(spec, 3);
    world.stepFor(world.requestAllOpen() - world.time() + world.dt());
    MotionPlanner planner(spec, 3);
    Navigator nav(world, planner);
    // From the corridor's west end into room B's far corner: through room B's door, or room
    // A's and the door between the rooms.
    NavGoal goal;
    goal.pose = spec.landmarks[spec.landmarkIndex("desk_b")].pose;
    const NavResult r = nav.navigate(goal);
    EXPECT_EQ(r.outcome, NavOutcome::Reached);
    EXPECT_EQ(r.contact_time, 0.0);
    EXPECT_GT(r.path_length, 6.0);
  }
}

TEST(MessyMaps, ADoorUnreachableFromOneSideIsNeverPlannedThrough) {
  const world::WorldSpec spec = importCorpusMap("cluttered_approach");
  const int db = spec.doorIndex("dB");
  ASSERT_FALSE(spec.doors[db].usable());
  const SymbolicDomain domain(spec);
  for (const Action& a : domain.actions()) EXPECT_NE(a.door, db) << toString(a.type);
  EXPECT_LT(domain.approachSide(spec.regionIndex("corridor"), db), 0);
  EXPECT_GE(domain.approachSide(spec.regionIndex("corridor"), spec.doorIndex("dA")), 0);
}
