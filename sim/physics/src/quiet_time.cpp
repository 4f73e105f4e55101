// sim::World's quiet time (docs/simulation.md, "Quiet time"): while nothing can move before the
// next event, the world skips the steps up to it instead of simulating them. A skipped stretch
// leaves the world exactly as the steps would have: the clock and the step count move on, the
// lidar's scans that fell in it are counted and the last of them is taken (each scan's noise is
// a stream of its own, by its number, so the others need not be drawn), and Bullet's counters
// move on (BulletWorld::skipRestingSteps).
#include <algorithm>
#include <cmath>

#include "bullet_world.hpp"
#include "door_leaves.hpp"
#include "fleet.hpp"
#include "tmprl/sim/world.hpp"

namespace tmprl::sim {

bool World::quiet() const {
  // People are not modelled as events (yet); nor are robots that wait for each other.
  if (!config_.quiet_jumps || people_ || fleet_->size() > 1) return false;
  if (!fleet_->atRest() || !doors_->quiet() || !bullet_->atRest()) return false;
  bool touching = false;  // a contact point, even one apart, is the solver's
  detail::forEachContact(
      bullet_->dispatcher, fleet_->base(0).body(),
      [&](const btCollisionObject*, double closest) { touching |= std::isfinite(closest); });
  return !touching;
}

std::int64_t World::skippable(std::int64_t max_steps) const {
  if (max_steps < 2 || !quiet()) return 0;
  std::int64_t n = max_steps;
  // The next event: the first step s whose time s * dt reaches a door's open time opens it (the
  // controller's test, DoorController::update). Every skipped step must end before it.
  const double next = doors_->controller().nextOpening();
  if (std::isfinite(next)) {
    std::int64_t before = std::max<std::int64_t>(0, std::llround(std::floor(next / config_.dt)) - steps_ + 1);
    while (before > 0 && static_cast<double>(steps_ + before) * config_.dt >= next) --before;
    n = std::min(n, before);
  }
  // Even: Bullet's broadphase alternates between two stages, step by step; an even jump leaves
  // them as they were (an odd one would only relabel them, but identical is the promise).
  return n - n % 2;
}

void World::skip(std::int64_t n) {
  const std::int64_t from = steps_;
  bullet_->skipRestingSteps(n);
  steps_ += n;
  skipped_ += n;
  if (!config_.lidar_enabled) return;
  const std::int64_t scans = steps_ / scan_period_steps_ - from / scan_period_steps_;
  if (scans == 0) return;
  // The last scan of the stretch, at its own step; the robot and everything it sees stood still
  // through the stretch, so every scan in it had the same ranges before their noise.
  const std::int64_t end = steps_;
  steps_ -= steps_ % scan_period_steps_;
  takeScan(scans_.front(), 0, robotPose(), config_.lidar_noise ? Noise::On : Noise::Off, scans - 1);
  steps_ = end;
  scan_count_ += scans;
}

std::int64_t World::advance(std::int64_t max_steps) {
  if (max_steps < 1) return 0;
  if (const std::int64_t n = skippable(max_steps); n > 0) {
    skip(n);
    return n;
  }
  step();
  return 1;
}

}  // namespace tmprl::sim
