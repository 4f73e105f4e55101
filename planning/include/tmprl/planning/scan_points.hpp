#pragma once
// A scan's returns as world points, asked for by area. A local controller needs only the
// returns near the robot and near the stretch of path ahead; a 360-ray scan in an office has
// most of its returns metres away. LazyScanPoints computes a return's world point (its sine
// and cosine) the first time a query reaches it, and to the bit as world::LidarScan::point
// does, so a controller that asks by area sees exactly what it would have seen in the full
// list.
//
// The area test needs no trigonometry: ray i's return lies at distance r_i from the sensor,
// so its distance from a centre c is within |p_s - c| of r_i (the triangle inequality):
//
//   | r_i - |p_s - c| |  <=  |q_i - c|  <=  r_i + |p_s - c|
//
// A return whose lower bound exceeds the radius (with a micrometre of slack for rounding) is
// skipped without its point being computed; the others are computed and kept if within reach.

#include <cstdint>
#include <vector>

#include "tmprl/world/geometry.hpp"
#include "tmprl/world/scan.hpp"

namespace tmprl::planning {

using world::Vec2;

/// The latest scan's returns, by area (see above).
class ScanPoints {
 public:
  virtual ~ScanPoints() = default;
  /// Every return within `radius` of `centre`, in ray order, as world::LidarScan::point gives
  /// it (and none more than a micrometre farther). The reference is valid until the next call.
  virtual const std::vector<Vec2>& within(const Vec2& centre, double radius) = 0;
  /// As within(), for a caller that keeps only the returns q ahead of a robot at `centre` facing
  /// `yaw` ((q - centre) . (cos yaw, sin yaw) > 0): it may leave out returns behind it.
  virtual const std::vector<Vec2>& withinAhead(const Vec2& centre, double radius, double) {
    return within(centre, radius);
  }
};

/// Points given outright (tests, other sensors): every query gets them all.
class PointList final : public ScanPoints {
 public:
  explicit PointList(const std::vector<Vec2>& points) : points_(points) {}
  const std::vector<Vec2>& within(const Vec2&, double) override { return points_; }

 private:
  const std::vector<Vec2>& points_;
};

/// One scan's returns, each computed the first time a query reaches it.
class LazyScanPoints final : public ScanPoints {
 public:
  /// Starts over on `scan` (copied): no point is computed yet.
  void reset(const world::LidarScan& scan);
  const std::vector<Vec2>& within(const Vec2& centre, double radius) override;
  /// Seen from the scan's own pose, the rays clearly behind it (cos of their angle below
  /// -1e-6) are left out before their points are computed: such a return's
  /// (q - p) . heading is r cos(angle) < -r 1e-6, far beyond the rounding of q = p + r u, so the
  /// caller's test would drop it. From any other pose, within().
  const std::vector<Vec2>& withinAhead(const Vec2& centre, double radius, double yaw) override;

 private:
  const std::vector<Vec2>& collect(const Vec2& centre, double radius, bool ahead_only);
  world::LidarScan scan_;
  std::vector<Vec2> points_;  // per ray, valid where known_
  std::vector<char> known_;
  int words_ = 0, bins_ = 0;          // 64-ray words per mask, range bins
  std::vector<std::uint64_t> masks_;  // per range bin, a bit per ray whose return is in it
  std::vector<std::uint64_t> candidates_;
  std::vector<std::uint64_t> ahead_;                // a bit per ray not clearly behind the scan's heading
  double ahead_min_ = 0.0, ahead_increment_ = 0.0;  // the ray angles ahead_ was made for
  std::size_t ahead_rays_ = 0;
  std::vector<Vec2> out_;
};

}  // namespace tmprl::planning
