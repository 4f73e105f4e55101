#pragma once
// A robot as the world's other parts see it (private to tmprl::sim): a disc where it stands. The
// pedestrian model walks round these, the door leaves keep their sweeps clear of them.
#include <vector>

#include "tmprl/world/geometry.hpp"

namespace tmprl::sim {

struct RobotDisc {
  world::Vec2 position = world::Vec2::Zero();
  double radius = 0.25;
  world::Vec2 velocity = world::Vec2::Zero();  ///< m/s, as its wheels drive it
};
/// Every robot of a world, in fleet order (one in a world of one robot).
using RobotDiscs = std::vector<RobotDisc>;

}  // namespace tmprl::sim
