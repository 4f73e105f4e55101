#pragma once
// The robot model: footprint, differential-drive kinematics and limits, mass, and lidar.
// Loaded from a YAML file in models/; every field has a default here.

#include <filesystem>
#include <string>

#include "tmprl/world/geometry.hpp"

namespace tmprl::world {

struct LidarSpec {
  int rays = 360;
  double fov = 2.0 * kPi;      ///< radians; 2*pi is a full circle
  double range_min = 0.05;     ///< metres
  double range_max = 20.0;     ///< metres; a ray that hits nothing returns range_max
  double noise_stddev = 0.01;  ///< metres, Gaussian on each range
  double rate_hz = 10.0;
  double height = 0.3;  ///< height of the scan plane above the floor, metres
};

struct RobotModel {
  std::string name = "robot";
  std::string source_file;         ///< where it was loaded from, if anywhere
  double footprint_radius = 0.25;  ///< metres; the base is a disc of this radius
  double height = 0.6;             ///< metres
  double wheel_base = 0.46;        ///< metres between the wheels
  double wheel_radius = 0.1;       ///< metres
  double mass = 30.0;              ///< kg
  double max_wheel_speed = 12.0;   ///< rad/s at each wheel
  double max_wheel_accel = 20.0;   ///< rad/s^2 at each wheel
  LidarSpec lidar;
  std::string mesh;  ///< visual mesh, relative to the model file; may be empty

  /// Top linear speed, m/s, when both wheels turn at their limit.
  double maxLinearSpeed() const { return max_wheel_speed * wheel_radius; }
  /// Top turn rate in place, rad/s.
  double maxAngularSpeed() const { return 2.0 * max_wheel_speed * wheel_radius / wheel_base; }
};

/// Loads a robot model file. Throws LoadError with file:line:col diagnostics.
RobotModel loadRobotModel(const std::filesystem::path& file);

}  // namespace tmprl::world
