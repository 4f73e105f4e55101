#pragma once
// The people as a part of sim::World (private to tmprl::sim; docs/people.md): the pedestrian
// model (people.hpp) that walks everyone, and its bridge into Bullet. A walker near a robot is a
// collision object where the model has it, so that the robots' contacts and lidars meet it;
// farther, only the lidars see it, from the model. Each new robot-person touch is counted, and
// blamed on whoever moved into whom. The collision objects are the BulletWorld's.

#include <memory>
#include <vector>

#include "bullet_world.hpp"
#include "people.hpp"
#include "tmprl/sim/world.hpp"

namespace tmprl::sim::detail {

/// What the walkers' step needs of the rest of the world.
struct WalkContext {
  BulletWorld& bullet;
  const RobotDiscs& robots;                       ///< where each robot stands, by robot
  const std::vector<const btRigidBody*>& bodies;  ///< each robot's body, by robot
  std::int64_t steps;                             ///< steps taken before this one
  double time_of_day;                             ///< seconds since the first midnight
  double dt;
};

class PeopleBridge {
 public:
  PeopleBridge(const world::WorldSpec& spec, const SocialForceParams& params, double dt, Rng rng);

  /// A collision object per walker, not yet in the world.
  void build(BulletWorld& bullet) const;
  const People& people() const { return people_; }
  /// Every robot's touches with people, and robot r's.
  const PersonContacts& contacts() const { return total_; }
  const PersonContacts& contacts(int robot) const { return contacts_.at(robot); }
  /// Before the physics step: at the first step everyone takes their place; at the steering
  /// rate each walker steers; every step each moves, and those near a robot are put in Bullet.
  void before(const WalkContext& at, const std::vector<char>& door_closed);
  /// After it: each robot's new touches with people, each blamed.
  void after(const WalkContext& at);
  /// Episodes: the touches forgotten, the stream going on (reset) or derived afresh (reseed).
  void reset();
  void reseed(Rng rng) { rng_ = std::move(rng); }

 private:
  People people_;
  Rng rng_;
  std::int64_t steer_period_steps_ = 10;
  std::vector<PersonContacts> contacts_;  // by robot
  PersonContacts total_;
  std::vector<std::vector<char>> touching_;  // by robot, by walker: touching after the last step
  std::vector<char> now_;                    // scratch
  std::vector<int> entered_, left_;          // scratch
};

}  // namespace tmprl::sim::detail
