#pragma once
// The exact planar caster behind the lidar (private to tmprl::sim and its tests). See
// planar_caster.cpp for the method.

#include <vector>

#include "tmprl/sim/lidar.hpp"

namespace tmprl::sim {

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

/// A fan of rays at angles angle_min + i * increment relative to a sensor's heading. It keeps
/// the fan's directions and its scratch space between casts.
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

}  // namespace tmprl::sim
