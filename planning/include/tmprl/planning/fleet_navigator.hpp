#pragma once
// FleetNavigator: drives one navigation goal per robot of a fleet at once, in one world, in
// lockstep on its clock (docs/fleet.md, "Driving among robots"). Each robot's goal is driven as
// the Navigator drives one (plan, pure pursuit through the robot's own lidar, slowing near what
// the map does not know, waiting at doors); the robots see each other through their lidars.
// Right of way goes by number: a robot blocked by a robot before it (a lower number) whose path
// comes through where it stands gives way, driving to the nearest refuge clear of that robot's
// path and waiting there until it has passed, then goes on. Giving way for longer than the jam
// timeout ends the goal Blocked.
//
//   FleetNavigator fleet(world, planner);
//   fleet.start(0, {alpha_goal});
//   fleet.start(1, {beta_goal});
//   while (fleet.driving()) for (auto& [robot, result] : fleet.step()) ...;

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "tmprl/planning/navigator.hpp"

namespace tmprl::planning {

namespace detail {
class NavigationRun;
struct Traffic;
}  // namespace detail

class FleetNavigator {
 public:
  /// Every robot drives with `config`, its footprint and top speed taken from its own model.
  FleetNavigator(sim::World& world, MotionPlanner& planner, NavigatorConfig config = {});
  ~FleetNavigator();
  FleetNavigator(const FleetNavigator&) = delete;
  FleetNavigator& operator=(const FleetNavigator&) = delete;

  /// Starts robot `robot` on `goal` now (its plan and first command); it must have none in
  /// progress. A goal that ends at once (no path) is reported by the next step().
  void start(int robot, const NavGoal& goal);
  bool driving(int robot) const;
  /// Whether any robot has a goal in progress (or one ended and not yet reported).
  bool driving() const;
  /// One physics step of the world, each goal acting first where it is due (robot by robot, in
  /// fleet order); the goals that ended, with their robots.
  std::vector<std::pair<int, NavResult>> step();
  /// Every robot's goal at once (unset: the robot stands), until all have ended; by robot.
  std::vector<std::optional<NavResult>> navigate(const std::vector<std::optional<NavGoal>>& goals);

 private:
  struct Goal;
  sim::World& world_;
  MotionPlanner& planner_;
  std::vector<NavigatorConfig> configs_;  // by robot
  std::unique_ptr<detail::Traffic> traffic_;
  std::vector<std::unique_ptr<Goal>> goals_;  // by robot; null while the robot stands
};

}  // namespace tmprl::planning
