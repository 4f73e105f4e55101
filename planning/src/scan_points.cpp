#include "tmprl/planning/scan_points.hpp"

#include <cmath>

namespace tmprl::planning {
namespace {
constexpr double kSlack = 1e-6;  // m: rounding in r_i and in |p_s - c| is far below this
}  // namespace

void LazyScanPoints::reset(const world::LidarScan& scan) {
  scan_ = scan;
  points_.resize(scan_.ranges.size());
  known_.assign(scan_.ranges.size(), 0);
}

const std::vector<Vec2>& LazyScanPoints::within(const Vec2& centre, double radius) {
  out_.clear();
  const double offset = (scan_.pose.position - centre).norm();
  for (int i = 0; i < static_cast<int>(scan_.ranges.size()); ++i) {
    const double r = scan_.ranges[i];
    if (r >= scan_.range_max || std::abs(r - offset) > radius + kSlack) continue;
    if (!known_[i]) {
      points_[i] = scan_.point(i);
      known_[i] = 1;
    }
    if ((points_[i] - centre).norm() <= radius + kSlack) out_.push_back(points_[i]);
  }
  return out_;
}

}  // namespace tmprl::planning
