#pragma once
// The doors as a part of sim::World (private to tmprl::sim; docs/simulation.md, "Doors"): the door
// controller that decides when each door opens, and each door's body. A vanishing door is a box
// that drops out of reach once open; a hinged door's leaf is a box that a torque-limited motor
// swings about its hinge (a kinematic body, moved along the motor's profile), that stops short of
// the robot or a person ahead of it and moves on once its sweep is clear, and that a closer
// swings shut behind the robot. A leaf that is held still is a static body, as rigid as a wall.
// The bodies are the BulletWorld's.

#include <vector>

#include "bullet_world.hpp"
#include "people.hpp"
#include "tmprl/sim/door_controller.hpp"
#include "tmprl/sim/world.hpp"

namespace tmprl::sim::detail {

/// What a leaf's step needs of the rest of the world.
struct LeafContext {
  BulletWorld& bullet;
  const RobotDiscs& robots;                       ///< where each robot stands, by robot
  const std::vector<const btRigidBody*>& bodies;  ///< each robot's body, by robot
  const People* people;                           ///< null in a world without people
  double time;                                    ///< simulated seconds
};

class DoorLeaves {
 public:
  DoorLeaves(const world::WorldSpec& spec, Rng rng) : spec_(spec), controller_(spec.doors, std::move(rng)) {}

  /// Adds every door's body to `bullet`: a vanishing door's box, a leaf shut and static with its
  /// hinge (not yet in the world).
  void build(BulletWorld& bullet);
  /// Each vanishing door where the controller's state puts it.
  void applyAllVanishing(BulletWorld& bullet);
  /// Each leaf's motor profile, shut, and each robot's side of each door from its start.
  void buildProfiles(const std::vector<Vec2>& starts);
  DoorController& controller() { return controller_; }
  const DoorController& controller() const { return controller_; }

  /// Before the physics step: each moving leaf turned on by its motor's profile (or blocked).
  void drive(const LeafContext& at, double dt);
  /// After it: the doors the controller opens now start to open, then each hinged leaf's step.
  void update(const LeafContext& at, std::vector<int>& opened);

  /// Whether no leaf can move before the controller's next opening: none swings, and none is
  /// open behind the robot with its closer counting (quiet time).
  bool quiet() const;

  bool open(int door) const;
  LeafState state(int door) const;
  double angle(int door) const;
  Pose2 pose(const BulletWorld& bullet, int door) const;
  /// Opens a door at once and holds it open: a vanishing door drops away, a hinged leaf is put at
  /// its open angle, and its closer leaves it be. Until close() or a reset.
  void propOpen(BulletWorld& bullet, int door, double now);
  /// Shuts a door now: a hinged leaf swings shut, a vanishing door is back at once.
  void close(BulletWorld& bullet, int door);

 private:
  struct Leaf {
    LeafState state = LeafState::Shut;
    double angle = 0.0;           // rad from shut, toward open
    double target = 0.0;          // the angle the motor drives to (while moving or blocked)
    double speed = 0.0;           // rad/s it turns at now, toward open (while moving)
    double accel = 0.0;           // rad/s^2 the motor's torque can change that by
    double cruise = 0.0;          // rad/s the motor turns the leaf at
    double brake = 0.0;           // rad/s^2 it slows down with, near the target
    std::vector<int> robot_side;  // by robot: the side of the door's line it was on (closers)
    bool passed = false;          // a robot went through since the leaf last opened
    int passed_by = -1;           // the robot that went through last
    double clear_since = -1.0;    // when the robots and people last left the sweep, or -1
    bool propped = false;         // held open (propOpen): the closer leaves it be
  };
  const world::WorldSpec& spec_;
  DoorController controller_;
  std::vector<Leaf> leaves_;  // by door; used for hinged doors only

  void applyVanishing(BulletWorld& bullet, int door);
  void stepLeaf(const LeafContext& at, int door);
  bool touchedAhead(const LeafContext& at, int door) const;
  bool blockedAhead(const LeafContext& at, int door, double next) const;
  bool turnsToward(int door, const Vec2& p) const;
  void closer(const LeafContext& at, int door);
  void startSwing(BulletWorld& bullet, int door, double target);
  void putOnHinge(BulletWorld& bullet, int door);
  void holdLeaf(BulletWorld& bullet, int door, LeafState state, double angle);
  bool sweepClear(const LeafContext& at, int door, double from, double to) const;
  bool robotComing(const LeafContext& at, int door) const;
};

}  // namespace tmprl::sim::detail
