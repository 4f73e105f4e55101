#pragma once
// A robot's base as a part of sim::World (private to tmprl::sim): the differential drive and the
// body it moves, an upright cylinder in the plane (no gravity, no ground contact), whose velocity
// is set from the wheels each step; Bullet's contacts stop it at walls, closed doors and people.
// The body is the BulletWorld's; the part holds the drive and the pose it last read from it.

#include <optional>

#include "bullet_world.hpp"
#include "tmprl/sim/diff_drive.hpp"

namespace tmprl::sim::detail {

class RobotBase {
 public:
  explicit RobotBase(const world::RobotModel& model) : model_(model), drive_(model) {}

  /// Adds the robot's body to `bullet`, at rest at `start`; `index` is its number in the fleet
  /// (the body's user index 2).
  void build(BulletWorld& bullet, const world::Pose2& start, int index);
  DiffDriveBase& drive() { return drive_; }
  const DiffDriveBase& drive() const { return drive_; }
  /// The wheels after dt, and the body's velocity from them (before the physics step).
  void applyCommand(double dt);
  /// After a physics step: the pose is read from the body again, and whether the step left the
  /// body where it was, to the bit.
  void moved();
  /// The base stood still through the last step, its wheels stopped and commanded to stay so:
  /// the next step will leave it as it is (quiet time).
  bool atRest() const;
  /// Read from Bullet once per change of the body's transform: the Navigator and the world ask
  /// for it several times a step.
  world::Pose2 pose() const;
  /// The body's actual velocity after the last step (differs from the wheels' in contact).
  Twist twist() const;
  /// Puts the body at a pose, at rest, and the drive at rest.
  void teleport(BulletWorld& bullet, const world::Pose2& pose);
  btRigidBody* body() const { return body_; }
  const world::RobotModel& model() const { return model_; }

 private:
  const world::RobotModel& model_;
  DiffDriveBase drive_;
  btRigidBody* body_ = nullptr;  // the BulletWorld's
  mutable std::optional<world::Pose2> pose_;
  btTransform before_step_;   // the body's transform as the last step began
  bool stood_still_ = false;  // the last step left the transform as it was, bit for bit
};

}  // namespace tmprl::sim::detail
