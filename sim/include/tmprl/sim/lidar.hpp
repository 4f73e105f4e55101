#pragma once
// The planar lidar. A scan is N rays over the field of view, centred on the robot's heading
// (a full circle starts at the heading itself), with Gaussian range noise.
//
// Ranges come from an exact planar caster: every collision object that cuts the scan plane is
// cut into 2D segments (boxes) or circles (upright cylinders) at its current pose, and each
// ray meets only the shapes whose angular span covers it. The world cross-checks it against
// Bullet's own rayTest in the tests. A sensor inside a box sees past that box (only faces
// turned toward the sensor are cast against); a robot's sensor is never inside one.

#include <vector>

#include "tmprl/sim/geometry.hpp"
#include "tmprl/sim/robot_model.hpp"
#include "tmprl/sim/rng.hpp"

namespace tmprl::sim {

struct LidarScan {
  double time = 0.0;   ///< simulated seconds at which it was taken
  Pose2 pose;          ///< sensor pose
  double angle_min = 0.0;       ///< relative to the heading, radians
  double angle_increment = 0.0; ///< radians
  double range_max = 0.0;
  std::vector<float> ranges;    ///< metres; range_max where nothing was hit

  double angleOf(int i) const { return angle_min + angle_increment * i; }
  /// World position of ray i's return.
  Vec2 point(int i) const;
};

/// The 2D shapes that one plane cut of the world holds.
struct PlanarScene {
  struct Segment {
    Vec2 a, b;
  };
  struct Circle {
    Vec2 c;
    double r;
  };
  std::vector<Segment> segments;
  std::vector<Circle> circles;
  void clear() {
    segments.clear();
    circles.clear();
  }
};

/// Ray geometry of a lidar: first ray angle and increment, relative to the heading.
void lidarAngles(const LidarSpec& spec, double& angle_min, double& increment);

/// The exact planar caster: a fan of rays at angles angle_min + i * increment relative to a
/// sensor's heading. It keeps the fan's directions and its scratch space between casts.
class PlanarCaster {
 public:
  PlanarCaster(double angle_min, double increment, int n);
  int rays() const { return n_; }
  /// Exact ranges from `sensor`; rays that hit nothing within range_max get range_max.
  void cast(const PlanarScene& scene, const Pose2& sensor, double range_max, std::vector<float>& out);

 private:
  double angle_min_, increment_;
  int n_;
  bool full_;
  std::vector<Vec2> relative_;  // unit directions relative to the heading
  std::vector<Vec2> dirs_;      // world directions of the current cast
  std::vector<double> best_;
};

/// Adds Gaussian noise to each finite return and clamps to [range_min, range_max].
void addRangeNoise(const LidarSpec& spec, Rng& rng, std::vector<float>& ranges);

}  // namespace tmprl::sim
