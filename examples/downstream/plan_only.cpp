// A program that uses only the planner and the physics: it links tmprl::planning and nothing
// of the renderer, so it needs neither OSMesa, FreeType nor assimp (the downstream test checks
// that it does not load them).
#include <cstdio>
#include <cstdlib>

#include "tmprl/planning/navigator.hpp"
#include "tmprl/world/world_loader.hpp"

using namespace tmprl;

int main() {
  const world::WorldSpec spec = world::loadWorld(world::resolveWorldPath("small"));
  sim::World world(spec, 3);
  planning::MotionPlanner planner(spec, 3);
  planning::Navigator navigator(world, planner);
  planning::NavGoal goal;
  goal.pose = spec.landmarks[spec.landmarkIndex("desk_b")].pose;
  world.teleportRobot(spec.landmarks[spec.landmarkIndex("west_end")].pose);
  world.stepFor(world.requestAllOpen() - world.time() + world.dt());  // every door open, in simulated time
  const planning::NavResult r = navigator.navigate(goal);
  std::printf("outcome: %s after %.1f simulated seconds\n", planning::toString(r.outcome), r.sim_time);
  return r.outcome == planning::NavOutcome::Reached ? EXIT_SUCCESS : EXIT_FAILURE;
}
