#include "carrot_controller.hpp"

#include <algorithm>
#include <cmath>

using namespace tmprl;

void CarrotController::setPath(std::vector<world::Vec2> points, std::optional<double>) {
  track_ = planning::PathTrack(std::move(points));
  progress_ = 0.0;
}

planning::PursuitOutput CarrotController::compute(const world::Pose2& pose, const sim::Twist&,
                                                  const std::vector<world::Vec2>& obstacles) {
  planning::PursuitOutput out;
  double lateral = 0.0;
  progress_ = track_.project(pose.position, progress_, 2.0, &lateral);
  out.progress = progress_;
  out.lateral_error = lateral;
  out.distance_to_goal = track_.length() - progress_;
  if ((track_.points().back() - pose.position).norm() < 0.1) {
    out.state = planning::PursuitState::Reached;
    return out;
  }
  out.free_distance = track_.freeDistance(progress_, obstacles, 0.3, 1.5);
  if (out.free_distance < 0.3) {
    out.state = planning::PursuitState::Blocked;
    return out;
  }
  const world::Vec2 carrot = track_.at(progress_ + 0.6);
  const world::Vec2 d = carrot - pose.position;
  const double error = world::wrapAngle(std::atan2(d.y(), d.x()) - pose.yaw);
  const double speed = std::abs(error) > 0.8 ? 0.0 : 0.6 * std::min(1.0, out.distance_to_goal / 0.5 + 0.2);
  out.command = {speed, std::clamp(2.0 * error, -1.5, 1.5)};
  out.state = speed > 0 ? planning::PursuitState::Following : planning::PursuitState::RotatingToPath;
  return out;
}
