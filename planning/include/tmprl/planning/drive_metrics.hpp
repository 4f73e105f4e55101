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

/// What robot `robot` touches now other than a person or another robot ("wall", "door:NAME",
/// "obstacle:NAME"), or empty. People and robots are left out: their touches are the world's
/// contact events (PersonContacts, World::robotTouches).
std::string touchedObstacle(const sim::World& world, int robot = 0);

class DriveMetrics {
 public:
  /// At a control tick, `elapsed` seconds into the drive (the clock of NavResult::trajectory);
  /// `robot`: whose drive, in a fleet (docs/fleet.md).
  void tick(const sim::World& world, double elapsed, int robot = 0);
  /// The drive's metrics: success is Reached, timeout is Timeout; the shortest path is the first
  /// plan's length (the planner's shortest way, 0 when there was none); person collisions are
  /// the drive's contact events with people; the record starts afresh.
  world::NavMetrics finish(const sim::World& world, const NavResult& result, const NavGoal& goal,
                           int robot = 0);

 private:
  world::PeopleRecord people_;
  int wall_touches_ = 0;
  bool touching_ = false;
};

}  // namespace tmprl::planning
