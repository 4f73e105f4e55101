#pragma once
// Recorded drives: poses at times (simulated seconds), and their CSV files (`t,x,y,yaw`, metres
// and radians), as `tmprl navigate --trajectory`, experiments and the renderer use them.

#include <string>
#include <vector>

#include "tmprl/world/geometry.hpp"

namespace tmprl::world {

/// The robot's pose at a time: the one sample type of every recorded drive (the Navigator's,
/// the executor's, experiments', the testing kit's and the renderer's).
struct TrajectorySample {
  double t = 0.0;  ///< simulated seconds
  Pose2 pose;
};
/// A recorded drive, samples in time order.
using Trajectory = std::vector<TrajectorySample>;
/// Reads a trajectory file: a `t,x,y,yaw` header, then one pose per line (metres, radians).
/// Throws LoadError with file:line:col on a bad line.
Trajectory readTrajectoryCsv(const std::string& path);
/// The points of a trajectory, for drawing.
std::vector<Vec2> positions(const Trajectory& trajectory);
/// The pose at time t (the nearest sample at or before it; the first or last outside).
Pose2 poseAt(const Trajectory& trajectory, double t);
/// Writes a trajectory file readTrajectoryCsv reads back. Throws std::runtime_error.
void writeTrajectoryCsv(const std::string& path, const Trajectory& trajectory);

}  // namespace tmprl::world
