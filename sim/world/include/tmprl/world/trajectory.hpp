#pragma once
// Recorded drives: poses at times (simulated seconds), and their CSV files (`t,x,y,yaw`, metres
// and radians), as `tmprl navigate --trajectory`, experiments and the renderer use them.

#include <string>
#include <vector>

#include "tmprl/world/geometry.hpp"

namespace tmprl::world {

/// A pose at a time, as trajectory files hold them.
struct TimedPose {
  double t = 0.0;
  Pose2 pose;
};
/// Reads a trajectory file: a `t,x,y,yaw` header, then one pose per line (metres, radians).
/// Throws LoadError with file:line:col on a bad line.
std::vector<TimedPose> readTrajectoryCsv(const std::string& path);
/// The points of a trajectory, for drawing.
std::vector<Vec2> positions(const std::vector<TimedPose>& trajectory);
/// The pose at time t (the nearest sample at or before it; the first or last outside).
Pose2 poseAt(const std::vector<TimedPose>& trajectory, double t);
/// Writes a trajectory file readTrajectoryCsv reads back. Throws std::runtime_error.
void writeTrajectoryCsv(const std::string& path, const std::vector<TimedPose>& trajectory);

}  // namespace tmprl::world
