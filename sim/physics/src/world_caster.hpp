#pragma once
// sim::World's lidar caster (private to tmprl::sim): the exact planar caster and the scene it
// casts against, rebuilt for each scan (world_lidar.cpp).
#include "planar_caster.hpp"
#include "tmprl/sim/world.hpp"

namespace tmprl::sim {

struct World::Caster {
  PlanarCaster caster;
  PlanarScene scene;
};

}  // namespace tmprl::sim
