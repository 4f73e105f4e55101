// The Navigator: one goal of one robot, driven to its end by a NavigationRun (navigation_run.cpp),
// stepping the world between the run's actions.
#include "tmprl/planning/navigator.hpp"

#include <algorithm>

#include "navigation_run.hpp"

namespace tmprl::planning {

const char* toString(NavOutcome outcome) {
  switch (outcome) {
    case NavOutcome::Reached:
      return "reached";
    case NavOutcome::Blocked:
      return "blocked";
    case NavOutcome::NoPath:
      return "no_path";
    case NavOutcome::Stuck:
      return "stuck";
    case NavOutcome::Timeout:
      return "timeout";
  }
  return "unknown";
}

Navigator::Navigator(sim::World& world, MotionPlanner& planner, NavigatorConfig config)
    : world_(world), planner_(planner), config_(config) {
  config_.pursuit.footprint_radius = world.spec().robot.footprint_radius;
  config_.pursuit.desired_speed =
      std::min(config_.pursuit.desired_speed, world.spec().robot.maxLinearSpeed());
}

DoorSet openDoorsNow(const sim::World& world) {
  DoorSet open = DoorSet::allClosed(world.spec().doors.size());
  for (int d = 0; d < static_cast<int>(open.size()); ++d) open.set(d, world.doorOpen(d));
  return open;
}

NavResult Navigator::navigate(const NavGoal& goal) {
  detail::NavigationRun run(world_, planner_, config_, goal, goal.open ? *goal.open : openDoorsNow(world_));
  std::optional<NavResult> result = run.begin();
  while (!result) {
    for (int k = 0; k < run.stepsToWait(); ++k) {
      world_.step();
      run.stepped();
    }
    result = run.act();
  }
  return *result;
}

}  // namespace tmprl::planning
