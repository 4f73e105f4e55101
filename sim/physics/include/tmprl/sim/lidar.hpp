#pragma once
// The planar lidar. A scan is N rays over the field of view, centred on the robot's heading
// (a full circle starts at the heading itself), with Gaussian range noise.
//
// Ranges come from an exact planar caster (src/planar_caster.hpp): every collision object that
// cuts the scan plane is cut into 2D segments (boxes) or circles (upright cylinders) at its
// current pose, and each ray meets only the shapes whose angular span covers it. The world
// cross-checks it against Bullet's own rayTest in the tests. A sensor inside a box sees past that
// box (only faces turned toward the sensor are cast against); a robot's sensor is never inside one.

#include <cstdint>
#include <vector>

#include "tmprl/rng.hpp"
#include "tmprl/world/robot_model.hpp"
#include "tmprl/world/scan.hpp"

namespace tmprl::sim {

using world::LidarScan;
using world::LidarSpec;
using world::Pose2;
using world::Vec2;

/// Ray geometry of a lidar: first ray angle and increment, relative to the heading.
void lidarAngles(const LidarSpec& spec, double& angle_min, double& increment);

/// Adds Gaussian noise to each finite return and clamps to [range_min, range_max].
void addRangeNoise(const LidarSpec& spec, Rng& rng, std::vector<float>& ranges);

}  // namespace tmprl::sim
