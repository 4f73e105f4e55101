#pragma once
// Pure pursuit, regulated: the local controller that turns a planned path into (v, omega)
// commands for the differential-drive base. Modelled on what nav2's Regulated Pure Pursuit
// offers; the control laws are pure functions (tested one by one), and PurePursuit holds only
// the path and the progress along it.
//
//   lookahead       L = clamp(v * lookahead_time, min_lookahead, max_lookahead)
//   curvature       k = 2 y / (x^2 + y^2), with (x, y) the lookahead point in the robot frame
//   regulated speed v = min(v_desired,
//                           v_desired * min_turn_radius * |k|^-1      (tight curves),
//                           max(min_approach_speed, v_desired * s_goal / approach_distance),
//                           sqrt(2 a (s_goal)),                        (stop at the goal)
//                           sqrt(2 a max(0, s_free - stop_buffer)))    (stop before obstacles)
//                   and no lower than min_regulated_speed while curving (never below 0);
//                   then scaled by clamp((d - r) / proximity_distance, proximity_min_scale, 1)
//                   with d - r the gap between the footprint and the nearest scan return, and
//                   capped at v_desired (1 - turn_slowdown min(1, θ / (π/2))) for θ the path's
//                   total turning within turn_horizon ahead (so it slows before a doorway's
//                   corner instead of cutting it)
//   omega           = v * k
// Turning in place toward the path at the start, and toward the goal heading at the end, uses
//   omega = clamp(k_rot * e, -w_max, w_max), limited to sqrt(2 alpha |e|) so it stops on target.
//
// Safety comes from the lidar: s_free is how far the robot can go along the path before its
// footprint (plus a safety margin) meets a scan return. Within stop_buffer it stops and
// reports Blocked.

#include <optional>
#include <vector>

#include "tmprl/planning/scan_points.hpp"
#include "tmprl/sim/diff_drive.hpp"
#include "tmprl/world/geometry.hpp"

namespace tmprl::planning {

using sim::Twist;
using world::Pose2;
using world::Vec2;

struct PursuitParams {
  double desired_speed = 1.0;            ///< m/s on straight, open path
  double lookahead_time = 0.6;           ///< s: lookahead distance grows with speed
  double min_lookahead = 0.3;            ///< m
  double max_lookahead = 0.9;            ///< m
  double min_turn_radius = 0.9;          ///< m: below this the speed is scaled down
  double min_regulated_speed = 0.2;      ///< m/s: the curvature slow-down stops here
  double approach_distance = 0.8;        ///< m: slow down this close to the goal
  double min_approach_speed = 0.08;      ///< m/s
  double max_linear_accel = 1.2;         ///< m/s^2 the controller assumes when braking
  double rotate_to_heading_angle = 0.6;  ///< rad: turn in place if the path is further off
  double rotate_gain = 2.5;              ///< 1/s
  double max_rotate_speed = 1.8;         ///< rad/s
  double max_angular_accel = 3.0;        ///< rad/s^2 the controller assumes when stopping a turn
  double goal_tolerance_xy = 0.08;       ///< m
  double goal_tolerance_yaw = 0.08;      ///< rad
  double proximity_distance = 0.06;      ///< m of free space around the footprint below which it slows
  double turn_horizon = 1.5;             ///< m of path ahead whose turning slows the robot
  double turn_slowdown = 0.65;           ///< the speed lost for a quarter turn within the horizon
  double proximity_min_scale = 0.35;     ///< the slowest it goes near obstacles, as a fraction
  double safety_margin = 0.03;           ///< m beyond the footprint that scan returns must keep
  double stop_buffer = 0.2;              ///< m: stop when the free distance ahead falls to this
  double footprint_radius = 0.25;        ///< m; set from the robot model
};

// --- the control laws ------------------------------------------------------------------------

/// Lookahead distance for the current speed.
double lookaheadDistance(double speed, const PursuitParams& p);
/// Curvature of the arc from `pose` through `target`: 2 y / (x^2 + y^2) in the robot frame.
double pursuitCurvature(const Pose2& pose, const Vec2& target);
/// The regulated forward speed for a curvature, a distance left to the goal along the path,
/// and a free distance ahead (+inf if nothing is seen).
double regulatedSpeed(double curvature, double distance_to_goal, double free_distance,
                      const PursuitParams& p);
/// The slow-down factor near obstacles, for a gap (m) between the footprint and the nearest
/// scan return.
double proximityScale(double gap, const PursuitParams& p);
/// The speed cap for `turning` radians of path ahead.
double turnSpeedCap(double turning, const PursuitParams& p);
/// Angular speed for turning in place to cancel `heading_error`.
double rotateInPlaceSpeed(double heading_error, const PursuitParams& p);
/// Stopping distance from `speed` at the assumed deceleration.
double stoppingDistance(double speed, const PursuitParams& p);

// --- path geometry ---------------------------------------------------------------------------

/// A polyline with its cumulative arc length.
class PathTrack {
 public:
  PathTrack() = default;
  explicit PathTrack(std::vector<Vec2> points);
  const std::vector<Vec2>& points() const { return points_; }
  double length() const { return s_.empty() ? 0.0 : s_.back(); }
  bool empty() const { return points_.empty(); }
  /// The point at arc length s (clamped to the ends).
  Vec2 at(double s) const;
  /// Unit direction of the path at arc length s.
  Vec2 direction(double s) const;
  /// Projects p onto the path, searching arc lengths in [s_from, s_from + window]; returns the
  /// arc length of the nearest point and sets `lateral` to its distance.
  double project(const Vec2& p, double s_from, double window, double* lateral = nullptr) const;
  /// The first point at or after arc length s_robot that is `lookahead` away from p (the end
  /// of the path if none is).
  Vec2 lookaheadPoint(const Vec2& p, double s_robot, double lookahead) const;
  /// Total absolute turning (radians) of the path's vertices in (s, s + distance].
  double turningAhead(double s, double distance) const;
  /// How far along the path from s_robot the centre of a disc of radius `clearance` can go
  /// before it meets one of `obstacles`, looking at most `horizon` ahead (+inf if it never
  /// does). Returns that distance.
  double freeDistance(double s_robot, const std::vector<Vec2>& obstacles, double clearance,
                      double horizon) const;

 private:
  std::vector<Vec2> points_;
  std::vector<double> s_;     // cumulative arc length at each point
  std::vector<double> turn_;  // |turn| at each inner vertex, rad (0 at the ends)
};

// --- the controller --------------------------------------------------------------------------

enum class PursuitState { RotatingToPath, Following, RotatingToGoal, Reached, Blocked };
const char* toString(PursuitState state);

struct PursuitOutput {
  Twist command;
  PursuitState state = PursuitState::Following;
  double progress = 0.0;          ///< arc length of the robot's projection on the path
  double lateral_error = 0.0;     ///< m from the path
  double free_distance = 0.0;     ///< m ahead along the path before an obstacle (+inf if none)
  double distance_to_goal = 0.0;  ///< m along the path
};

/// What the Navigator drives with: anything that follows a path. Plug in your own (see
/// docs/api.md); PurePursuit is the default. The Navigator reads `state`, `progress`,
/// `lateral_error`, `free_distance` and `distance_to_goal` of each output: report Blocked when
/// an obstacle stops you, Reached when at the goal.
class LocalController {
 public:
  virtual ~LocalController() = default;
  /// A new path to follow (world metres); `goal_yaw` is the heading to end at, if any.
  virtual void setPath(std::vector<Vec2> points, std::optional<double> goal_yaw) = 0;
  /// The path being followed, as given (for progress and for where a blockage is).
  virtual const PathTrack& path() const = 0;
  /// One control step from the robot's pose and actual speed (m/s, rad/s), with the latest
  /// scan's returns as world points.
  virtual PursuitOutput compute(const Pose2& pose, const Twist& twist,
                                const std::vector<Vec2>& obstacles) = 0;
  /// The same step with the scan's returns asked for by area (what the Navigator calls). A
  /// controller that looks only near the robot overrides it and asks for less; by default it
  /// asks for every return.
  virtual PursuitOutput computeFromScan(const Pose2& pose, const Twist& twist, ScanPoints& scan);
};

class PurePursuit : public LocalController {
 public:
  explicit PurePursuit(PursuitParams params = {}) : params_(params) {}
  const PursuitParams& params() const { return params_; }

  void setPath(std::vector<Vec2> points, std::optional<double> goal_yaw) override;
  const PathTrack& path() const override { return track_; }
  PursuitOutput compute(const Pose2& pose, const Twist& twist, const std::vector<Vec2>& obstacles) override;
  /// Asks for the returns near the stretch of path it checks and near the footprint only.
  PursuitOutput computeFromScan(const Pose2& pose, const Twist& twist, ScanPoints& scan) override;

 private:
  PursuitParams params_;
  PathTrack track_;
  std::optional<double> goal_yaw_;
  double progress_ = 0.0;
  bool started_ = false;  // has left the initial turn in place
  bool at_goal_ = false;  // within the position tolerance; only the heading is left
};

}  // namespace tmprl::planning
