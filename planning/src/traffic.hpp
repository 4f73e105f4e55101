#pragma once
// What the robots of a fleet that drive at once tell each other (private to tmprl::planning;
// docs/fleet.md, "Right of way"): where each stands and the path it still means to drive. Each
// NavigationRun of the FleetNavigator writes its own lane at every control tick and reads the
// others' when it is blocked.

#include <vector>

#include "tmprl/world/geometry.hpp"

namespace tmprl::planning::detail {

using world::Vec2;

struct Traffic {
  struct Lane {
    bool driving = false;  ///< a goal in progress
    Vec2 position = Vec2::Zero();
    double radius = 0.25;     ///< the footprint's
    std::vector<Vec2> ahead;  ///< the path still to drive, from where the robot is
  };
  std::vector<Lane> lanes;  ///< by robot
};

/// The distance from p to a polyline (+inf for an empty one; a single point is a point).
double distanceToPolyline(const Vec2& p, const std::vector<Vec2>& line);
/// The least distance between two polylines, each sampled every `step` metres along it.
double distanceBetween(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double step);

}  // namespace tmprl::planning::detail
