#pragma once
// A lidar scan as a record: where it was taken, its ray geometry and its ranges; and scan files
// (`tmprl navigate --scans`), one scan per line. The simulator's lidar (tmprl::sim) fills these
// in; the renderer draws them; neither needs the other.

#include <string>
#include <vector>

#include "tmprl/world/geometry.hpp"

namespace tmprl::world {

struct LidarScan {
  double time = 0.0;             ///< simulated seconds at which it was taken
  Pose2 pose;                    ///< sensor pose
  double angle_min = 0.0;        ///< relative to the heading, radians
  double angle_increment = 0.0;  ///< radians
  double range_max = 0.0;
  std::vector<float> ranges;  ///< metres; range_max where nothing was hit

  double angleOf(int i) const { return angle_min + angle_increment * i; }
  /// World position of ray i's return.
  Vec2 point(int i) const;
};

/// Scan files: a `t,x,y,yaw,angle_min,angle_increment,range_max,ranges` header, then one scan
/// per line with its ranges separated by ';'.
std::string scanCsvHeader();
std::string scanCsvLine(const LidarScan& scan);
/// Throws LoadError with file:line:col on a bad line.
std::vector<LidarScan> readScansCsv(const std::string& path);

}  // namespace tmprl::world
