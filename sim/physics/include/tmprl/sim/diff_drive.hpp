#pragma once
// The differential-drive base's motor model, free of Bullet so it can be tested alone.
// A commanded body twist (v, omega) becomes target wheel speeds; targets are clamped to the
// wheel-speed limit (both wheels scaled together, so the path's curvature is kept), and the
// actual wheel speeds move toward them no faster than the acceleration limit allows.
//
//   omega_left  = (v - omega * b / 2) / r        omega_right = (v + omega * b / 2) / r
//   v = r (omega_right + omega_left) / 2         omega = r (omega_right - omega_left) / b

#include "tmprl/world/robot_model.hpp"

namespace tmprl::sim {

using world::RobotModel;

struct WheelSpeeds {
  double left = 0.0;   ///< rad/s
  double right = 0.0;  ///< rad/s
};

struct Twist {
  double v = 0.0;      ///< m/s forward
  double omega = 0.0;  ///< rad/s counter-clockwise
};

/// Inverse kinematics with the speed limit: the wheel speeds that realise (v, omega), scaled
/// down together if either exceeds `max_wheel_speed`.
WheelSpeeds wheelTargets(const Twist& command, const RobotModel& model);
/// Forward kinematics.
Twist bodyTwist(const WheelSpeeds& wheels, const RobotModel& model);

class DiffDriveBase {
 public:
  explicit DiffDriveBase(const RobotModel& model) : model_(model) {}

  /// Sets the command, held until the next one.
  void command(double v, double omega) { command_ = {v, omega}; }
  void command(const Twist& t) { command_ = t; }
  const Twist& commanded() const { return command_; }

  /// Advances the motors by dt seconds toward the command.
  void update(double dt);
  /// What the wheels now drive: the twist the physics body is given each step.
  Twist twist() const { return bodyTwist(wheels_, model_); }
  const WheelSpeeds& wheels() const { return wheels_; }
  /// Stops the wheels at once and clears the command (used on reset).
  void reset() {
    wheels_ = {};
    command_ = {};
  }

 private:
  RobotModel model_;
  Twist command_;
  WheelSpeeds wheels_;
};

}  // namespace tmprl::sim
