// Injected faults, each driven through the physics on simulated time: none may hang a run or
// crash it, and each ends in a clean, reported outcome. (A door that never opens is in
// test/learning/test_experiment.cpp; clingo missing or timing out in test_task_planner.cpp; a
// robot boxed in by obstacles in test_navigator.cpp.)
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "support/test_helpers.hpp"
#include "tmprl/testing.hpp"

using namespace tmprl;
namespace kit = tmprl::testing;
namespace fs = std::filesystem;

namespace {

// slow_door with door_b's open time replaced, written to a temporary file.
std::string slowDoorWith(const std::string& door_b_open_time) {
  std::ifstream in(std::string(TMPRL_SOURCE_DATA_DIR) + "/worlds/slow_door.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = std::regex_replace(
      ss.str(), std::regex("center: \\[7, 2\\], yaw: 0, width: 1.0, open_time: \\{mean: 60, stddev: 5\\}"),
      "center: [7, 2], yaw: 0, width: 1.0, open_time: " + door_b_open_time);
  text = std::regex_replace(text, std::regex("robot: \\.\\./models/segbot.yaml"),
                            "robot: " + std::string(TMPRL_SOURCE_DATA_DIR) + "/models/segbot.yaml");
  const fs::path file = tmprl::test::tempPath("faults-slow-door.yaml");
  std::ofstream(file) << text;
  return file.string();
}

world::ObstacleSpec box(const std::string& name, double x, double y, double w, double h) {
  world::ObstacleSpec b;
  b.name = name;
  b.pose = {{x, y}, 0.0};
  b.size = {w, h};
  return b;
}

}  // namespace

class Faults : public kit::WorldTest {};

TEST_F(Faults, ADoorThatOpensOnlyAfterAVeryLongTimeTimesOutAndTheNextEpisodeGoesOn) {
  load(slowDoorWith("{mean: 100000, stddev: 10}"), 5);
  learning::ExecutionParams params;
  params.door_timeout = 30.0;
  const double through_b =
      executePlan({"approach(door_b)", "open_door(door_b)", "go_through(door_b)"}, "west_end", params);
  // The approach's own seconds, then the failure reward of the open_door that timed out.
  EXPECT_LT(through_b, params.failure_reward);
  EXPECT_GT(through_b, params.failure_reward - 20.0);
  // The wait was cut at the timeout, not at the door's 100 000 s.
  EXPECT_LT(world().time(), 30.0 + 60.0);
  world().reset(6);
  clearRecording();
  const double via_a = executePlan({"approach(door_a)", "open_door(door_a)", "go_through(door_a)",
                                    "approach(door_ab)", "open_door(door_ab)", "go_through(door_ab)"},
                                   "west_end", params);
  EXPECT_GT(via_a, -120.0);
  EXPECT_TRUE(kit::ReachesRegionWithin(*this, "room_b", 120.0));
}

TEST_F(Faults, AnObstacleThatAppearsMidDriveIsSeenAndDrivenAround) {
  load("small", 3);
  planning::NavigatorConfig config;
  bool placed = false;
  config.on_tick = [&](sim::World& w, double elapsed) {
    if (!placed && elapsed >= 2.0) {
      w.addObstacle(box("crate", 6.0, 1.2, 0.6, 0.6));  // in the corridor, ahead of the robot
      placed = true;
    }
  };
  const planning::NavResult r = navigate(goalAt("east_end"), config);
  ASSERT_TRUE(placed);
  EXPECT_EQ(r.outcome, planning::NavOutcome::Reached);
  EXPECT_GE(r.replans, 1);
  EXPECT_TRUE(kit::NeverInContact(*this));
}

TEST_F(Faults, ACorridorBlockedMidDriveFailsCleanlyInBoundedTime) {
  load("small", 3);
  planning::NavigatorConfig config;
  bool placed = false;
  config.on_tick = [&](sim::World& w, double elapsed) {
    if (!placed && elapsed >= 2.0) {
      w.addObstacle(box("barrier", 6.0, 1.0, 0.2, 2.0));  // wall to wall across the corridor
      placed = true;
    }
  };
  const double t0 = world().time();
  const planning::NavResult r = navigate(goalAt("east_end"), config);
  ASSERT_TRUE(placed);
  EXPECT_NE(r.outcome, planning::NavOutcome::Reached);
  EXPECT_TRUE(r.outcome == planning::NavOutcome::NoPath || r.outcome == planning::NavOutcome::Stuck ||
              r.outcome == planning::NavOutcome::Blocked)
      << planning::toString(r.outcome);
  EXPECT_LT(world().time() - t0, 2.0 + config.stuck_timeout + 10.0);
  EXPECT_TRUE(kit::NeverInContact(*this));
}

TEST_F(Faults, ARobotHeldInPlaceIsStuckWithinBoundedTime) {
  load("small", 3);
  planning::NavigatorConfig config;
  std::optional<world::Pose2> held;
  // After a second of driving, something holds the robot where it is: every tick puts it back.
  config.on_tick = [&](sim::World& w, double elapsed) {
    if (elapsed < 1.0) return;
    if (!held) held = w.robotPose();
    w.teleportRobot(*held);
  };
  const double t0 = world().time();
  const planning::NavResult r = navigate(goalAt("east_end"), config);
  EXPECT_EQ(r.outcome, planning::NavOutcome::Stuck);
  EXPECT_LT(world().time() - t0, 1.0 + config.stuck_timeout + 1.0);
}

TEST_F(Faults, AMotionPlanningFailureFailsThatActionOnlyAndTheNextEpisodeSucceeds) {
  load("slow_door", 5);
  // Something stands on door_a's approach pose, so planning the approach has no valid goal.
  const world::Pose2 at = spec().doors[spec().doorIndex("door_a")].approach[0];
  const int handle = world().addObstacle(box("cart", at.position.x(), at.position.y(), 0.8, 0.8));
  world().stepFor(0.2);
  learning::ExecutionParams params;
  const std::vector<std::string> plan = {"approach(door_a)", "open_door(door_a)", "go_through(door_a)"};
  const double failed = executePlan(plan, "west_end", params);
  EXPECT_EQ(failed, params.failure_reward);  // the first action failed, and nothing ran after it
  EXPECT_LT(world().time(), 60.0);
  world().removeObstacle(handle);
  world().reset(6);
  clearRecording();
  const double ok = executePlan(plan, "west_end", params);
  EXPECT_GT(ok, -60.0);
  EXPECT_TRUE(kit::ReachesRegionWithin(*this, "room_a", 60.0));
}
