#pragma once
// A deliberately simple local controller: chase a carrot 0.6 m ahead along the path with a
// proportional heading law, and stop for anything the lidar shows on the path ahead.
#include "tmprl/planning/pure_pursuit.hpp"

class CarrotController : public tmprl::planning::LocalController {
 public:
  void setPath(std::vector<tmprl::world::Vec2> points, std::optional<double> goal_yaw) override;
  const tmprl::planning::PathTrack& path() const override { return track_; }
  tmprl::planning::PursuitOutput compute(const tmprl::world::Pose2& pose, const tmprl::sim::Twist& twist,
                                         const std::vector<tmprl::world::Vec2>& obstacles) override;

 private:
  tmprl::planning::PathTrack track_;
  double progress_ = 0.0;
};
