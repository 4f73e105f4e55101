#pragma once
// Ray marching through an occupancy grid itself (Amanatides and Woo): the reference the lidar
// is checked against on real maps, in the tests and in `tmprl bench realmap`.

#include "tmprl/world/ros_map.hpp"

namespace tmprl::reference {

/// The distance from `from` along `angle` to the first blocked cell (or the map's edge) that
/// the ray enters, visiting every cell it passes, capped at range_max. Zero when `from` is
/// off the map or in a blocked cell.
double marchRay(const world::OccupancyMap& map, const world::Vec2& from, double angle, double range_max);

}  // namespace tmprl::reference
