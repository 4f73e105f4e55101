#include "tmprl/sim/diff_drive.hpp"

#include <algorithm>
#include <cmath>

namespace tmprl::sim {

WheelSpeeds wheelTargets(const Twist& c, const RobotModel& m) {
  const double half_b = 0.5 * m.wheel_base;
  WheelSpeeds w{(c.v - c.omega * half_b) / m.wheel_radius, (c.v + c.omega * half_b) / m.wheel_radius};
  const double peak = std::max(std::abs(w.left), std::abs(w.right));
  if (peak > m.max_wheel_speed) {
    const double k = m.max_wheel_speed / peak;
    w.left *= k;
    w.right *= k;
  }
  return w;
}

Twist bodyTwist(const WheelSpeeds& w, const RobotModel& m) {
  return {0.5 * m.wheel_radius * (w.right + w.left), m.wheel_radius * (w.right - w.left) / m.wheel_base};
}

void DiffDriveBase::update(double dt) {
  const WheelSpeeds target = wheelTargets(command_, model_);
  const double dl = target.left - wheels_.left, dr = target.right - wheels_.right;
  const double max_step = model_.max_wheel_accel * dt;
  // Both wheels reach their targets together so the base does not swerve while it ramps.
  const double peak = std::max(std::abs(dl), std::abs(dr));
  const double k = peak > max_step ? max_step / peak : 1.0;
  wheels_.left += k * dl;
  wheels_.right += k * dr;
}

}  // namespace tmprl::sim
