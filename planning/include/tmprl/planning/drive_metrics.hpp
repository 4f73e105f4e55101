#pragma once
// DriveMetrics: what a Navigator drive's navigation metrics (world/nav_metrics.hpp) need beyond
// the NavResult, gathered at the drive's control ticks: the people present, and the touches of
// walls, doors and furniture (each touch counted once, when it begins). Call tick() from the
// Navigator's on_tick and finish() with its result.
//
//   DriveMetrics watch;
//   config.record_trajectory = true;
//   config.on_tick = [&](sim::World& w, double elapsed) { watch.tick(w, elapsed); };
//   NavResult r = Navigator(world, planner, config).navigate(goal);
//   world::NavMetrics m = watch.finish(world, r, goal);

#include <string>

#include "tmprl/planning/navigator.hpp"
#include "tmprl/world/nav_metrics.hpp"

namespace tmprl::planning {

/// What the robot touches now other than a person ("wall", "door:NAME", "obstacle:NAME"), or
/// empty. People are left out: their touches are the world's contact events (PersonContacts).
std::string touchedObstacle(const sim::World& world);

class DriveMetrics {
 public:
  /// At a control tick, `elapsed` seconds into the drive (the clock of NavResult::trajectory).
  void tick(const sim::World& world, double elapsed);
  /// The drive's metrics: success is Reached, timeout is Timeout; the shortest path is the first
  /// plan's length (the planner's shortest way, 0 when there was none); person collisions are
  /// the drive's contact events with people; the record starts afresh.
  world::NavMetrics finish(const sim::World& world, const NavResult& result, const NavGoal& goal);

 private:
  world::PeopleRecord people_;
  int wall_touches_ = 0;
  bool touching_ = false;
};

}  // namespace tmprl::planning
