#include "tmprl/planning/pure_pursuit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tmprl::planning {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kGoalSpeedFloor = 0.02;      // m/s above the braking curve, so the goal is reached
constexpr double kStartHeadingError = 0.15;   // rad: at the start, turn in place until this well aimed
constexpr double kLookAheadBeyondStop = 1.0;  // m of path watched beyond the stopping distance
constexpr double kBlockedSpeed = 1e-3;        // m/s: a regulated speed below this is blocked
constexpr double kMinProjectionWindow = 1.0;  // m of path searched ahead for the robot's projection
}  // namespace

double lookaheadDistance(double speed, const PursuitParams& p) {
  return std::clamp(std::abs(speed) * p.lookahead_time, p.min_lookahead, p.max_lookahead);
}

double pursuitCurvature(const Pose2& pose, const Vec2& target) {
  const Vec2 d = target - pose.position;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const double x = c * d.x() + s * d.y(), y = -s * d.x() + c * d.y();
  const double l2 = x * x + y * y;
  return l2 > 1e-12 ? 2.0 * y / l2 : 0.0;
}

double stoppingDistance(double speed, const PursuitParams& p) {
  return speed * speed / (2.0 * p.max_linear_accel);
}

double regulatedSpeed(double curvature, double distance_to_goal, double free_distance,
                      const PursuitParams& p) {
  double v = p.desired_speed;
  const double k = std::abs(curvature);
  if (k > 1e-9 && 1.0 / k < p.min_turn_radius)
    v = std::max(std::min(v, p.min_regulated_speed), p.desired_speed * (1.0 / k) / p.min_turn_radius);
  if (distance_to_goal < p.approach_distance)
    v = std::min(v, std::max(p.min_approach_speed, p.desired_speed * distance_to_goal / p.approach_distance));
  v = std::min(v, std::sqrt(2.0 * p.max_linear_accel * std::max(0.0, distance_to_goal)) + kGoalSpeedFloor);
  if (std::isfinite(free_distance))
    v = std::min(v, std::sqrt(2.0 * p.max_linear_accel * std::max(0.0, free_distance - p.stop_buffer)));
  return std::max(0.0, v);
}

double proximityScale(double gap, const PursuitParams& p) {
  return std::clamp(gap / p.proximity_distance, p.proximity_min_scale, 1.0);
}

double turnSpeedCap(double turning, const PursuitParams& p) {
  return p.desired_speed * (1.0 - p.turn_slowdown * std::min(1.0, turning / (0.5 * world::kPi)));
}

double rotateInPlaceSpeed(double heading_error, const PursuitParams& p) {
  const double e = world::wrapAngle(heading_error);
  const double w = std::min(
      {p.rotate_gain * std::abs(e), p.max_rotate_speed, std::sqrt(2.0 * p.max_angular_accel * std::abs(e))});
  return std::copysign(w, e);
}

// --- PathTrack -------------------------------------------------------------------------------

PathTrack::PathTrack(std::vector<Vec2> points) : points_(std::move(points)) {
  s_.resize(points_.size(), 0.0);
  for (std::size_t i = 1; i < points_.size(); ++i) s_[i] = s_[i - 1] + (points_[i] - points_[i - 1]).norm();
  // The turn at each inner vertex, once: turningAhead sums them every control step.
  turn_.resize(points_.size(), 0.0);
  for (std::size_t i = 1; i + 1 < points_.size(); ++i) {
    const Vec2 a = points_[i] - points_[i - 1], b = points_[i + 1] - points_[i];
    if (a.squaredNorm() < 1e-18 || b.squaredNorm() < 1e-18) continue;  // a repeated point turns nothing
    turn_[i] = std::abs(std::atan2(world::cross(a, b), a.dot(b)));
  }
}

Vec2 PathTrack::at(double s) const {
  if (points_.empty()) return Vec2::Zero();
  if (s <= 0.0) return points_.front();
  if (s >= length()) return points_.back();
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - s_.begin());  // s_[i-1] <= s < s_[i]
  const double seg = s_[i] - s_[i - 1];
  const double t = seg > 0.0 ? (s - s_[i - 1]) / seg : 0.0;
  return points_[i - 1] + t * (points_[i] - points_[i - 1]);
}

Vec2 PathTrack::direction(double s) const {
  if (points_.size() < 2) return Vec2(1, 0);
  std::size_t i = static_cast<std::size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin());
  i = std::clamp<std::size_t>(i, 1, points_.size() - 1);
  // Skip zero-length segments.
  while (i + 1 < points_.size() && s_[i] - s_[i - 1] < 1e-12) ++i;
  const Vec2 d = points_[i] - points_[i - 1];
  return d.norm() > 1e-12 ? Vec2(d.normalized()) : Vec2(1, 0);
}

double PathTrack::project(const Vec2& p, double s_from, double window, double* lateral) const {
  if (points_.size() < 2) {
    if (lateral) *lateral = points_.empty() ? 0.0 : (p - points_.front()).norm();
    return 0.0;
  }
  const double s_to = s_from + window;
  double best_s = s_from, best_d = kInf;
  for (std::size_t i = 1; i < points_.size(); ++i) {
    if (s_[i] < s_from) continue;
    if (s_[i - 1] > s_to) break;
    const Vec2 a = points_[i - 1], b = points_[i];
    const Vec2 d = b - a;
    const double len2 = d.squaredNorm();
    double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    double s = s_[i - 1] + t * (s_[i] - s_[i - 1]);
    s = std::clamp(s, s_from, s_to);
    const double dist = (at(s) - p).norm();
    if (dist < best_d) {
      best_d = dist;
      best_s = s;
    }
  }
  if (lateral) *lateral = best_d;
  return best_s;
}

Vec2 PathTrack::lookaheadPoint(const Vec2& p, double s_robot, double lookahead) const {
  if (points_.empty()) return p;
  // The first segment (after s_robot) whose far end is at least `lookahead` away holds the
  // crossing; solve |a + t (b - a) - p| = lookahead for the larger root there.
  std::size_t i = static_cast<std::size_t>(std::upper_bound(s_.begin(), s_.end(), s_robot) - s_.begin());
  Vec2 a = at(s_robot);
  for (; i < points_.size(); ++i) {
    const Vec2 b = points_[i];
    if ((b - p).norm() >= lookahead) {
      const Vec2 d = b - a, f = a - p;
      const double qa = d.squaredNorm(), qb = 2.0 * f.dot(d), qc = f.squaredNorm() - lookahead * lookahead;
      const double disc = qb * qb - 4.0 * qa * qc;
      if (qa < 1e-18 || disc < 0.0) return b;
      const double t = std::clamp((-qb + std::sqrt(disc)) / (2.0 * qa), 0.0, 1.0);
      return a + t * d;
    }
    a = b;
  }
  return points_.back();
}

double PathTrack::turningAhead(double s, double distance) const {
  double total = 0.0;
  const auto from = static_cast<std::size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin());
  for (std::size_t i = std::max<std::size_t>(1, from); i + 1 < points_.size(); ++i) {
    if (s_[i] <= s) continue;
    if (s_[i] > s + distance) break;
    total += turn_[i];
  }
  return total;
}

double PathTrack::freeDistance(double s_robot, const std::vector<Vec2>& obstacles, double clearance,
                               double horizon) const {
  if (points_.size() < 2) return kInf;
  const double s_end = std::min(length(), s_robot + horizon);
  // The stretch of path to look along, and a disc around it that culls far returns.
  const std::size_t first = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::upper_bound(s_.begin(), s_.end(), s_robot) - s_.begin()));
  const Vec2 origin = at(s_robot);
  // The stretch's bounding box grown by the clearance: returns outside it cannot meet the disc.
  Vec2 lo = origin, hi = origin;
  for (std::size_t i = first; i < points_.size() && s_[i - 1] <= s_end; ++i) {
    const Vec2 p = s_[i] <= s_end ? points_[i] : at(s_end);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  lo.array() -= clearance;
  hi.array() += clearance;
  double best = kInf;
  const double c2 = clearance * clearance;
  for (const Vec2& q : obstacles) {
    if (q.x() < lo.x() || q.y() < lo.y() || q.x() > hi.x() || q.y() > hi.y()) continue;
    // Where along [s_robot, s_end] the disc centred on the path first comes within
    // `clearance` of q: on each segment, the smallest t with |a + t d - q| <= c.
    for (std::size_t i = first; i < points_.size(); ++i) {
      const double seg_from = std::max(s_robot, s_[i - 1]);
      if (seg_from > s_end || seg_from - s_robot >= best) break;
      const Vec2 a = i == first ? origin : points_[i - 1], b = points_[i];
      const Vec2 d = b - a, f = a - q;
      const double qa = d.squaredNorm();
      const double qb = 2.0 * f.dot(d), qc = f.squaredNorm() - c2;
      double t_hit;
      if (qc <= 0.0) {
        t_hit = 0.0;  // already within reach at this segment's start
      } else {
        if (qa < 1e-18) continue;
        const double disc = qb * qb - 4.0 * qa * qc;
        if (disc < 0.0) continue;
        t_hit = (-qb - std::sqrt(disc)) / (2.0 * qa);
        if (t_hit < 0.0 || t_hit > 1.0) continue;
      }
      const double s_hit = seg_from + t_hit * std::sqrt(qa);
      if (s_hit <= s_end) best = std::min(best, s_hit - s_robot);
      break;
    }
  }
  return best;
}

// --- PurePursuit -----------------------------------------------------------------------------

const char* toString(PursuitState state) {
  switch (state) {
    case PursuitState::RotatingToPath:
      return "rotating_to_path";
    case PursuitState::Following:
      return "following";
    case PursuitState::RotatingToGoal:
      return "rotating_to_goal";
    case PursuitState::Reached:
      return "reached";
    case PursuitState::Blocked:
      return "blocked";
  }
  return "unknown";
}

void PurePursuit::setPath(std::vector<Vec2> points, std::optional<double> goal_yaw) {
  track_ = PathTrack(std::move(points));
  goal_yaw_ = goal_yaw;
  progress_ = 0.0;
  started_ = false;
  at_goal_ = false;
}

PursuitOutput LocalController::computeFromScan(const Pose2& pose, const Twist& twist, ScanPoints& scan) {
  return compute(pose, twist, scan.within(pose.position, kInf));
}

PursuitOutput PurePursuit::compute(const Pose2& pose, const Twist& twist,
                                   const std::vector<Vec2>& obstacles) {
  PointList all(obstacles);
  return computeFromScan(pose, twist, all);
}

// Only two things look at the returns: the free distance along [progress, progress + horizon]
// (returns within the clearance of that stretch, hence within horizon + clearance of its
// start, the path being no shorter than its chord) and the gap to the nearest return (which
// matters only below proximity_distance: above it the scale is 1).
PursuitOutput PurePursuit::computeFromScan(const Pose2& pose, const Twist& twist, ScanPoints& scan) {
  PursuitOutput out;
  const PursuitParams& p = params_;
  if (track_.empty()) {
    out.state = PursuitState::Reached;
    return out;
  }
  double lateral = 0.0;
  // The robot is searched for on the path no further ahead than it can have got since last time.
  progress_ = track_.project(pose.position, progress_, std::max(kMinProjectionWindow, 2.0 * p.max_lookahead),
                             &lateral);
  out.progress = progress_;
  out.lateral_error = lateral;
  const Vec2 goal = track_.points().back();
  out.distance_to_goal = std::max(track_.length() - progress_, (goal - pose.position).norm());

  // At the goal: only the heading is left (and once in tolerance, it stays reached).
  if (at_goal_ || (goal - pose.position).norm() <= p.goal_tolerance_xy) {
    at_goal_ = true;
    if (goal_yaw_) {
      const double e = world::wrapAngle(*goal_yaw_ - pose.yaw);
      if (std::abs(e) > p.goal_tolerance_yaw) {
        out.state = PursuitState::RotatingToGoal;
        out.command = {0.0, rotateInPlaceSpeed(e, p)};
        return out;
      }
    }
    out.state = PursuitState::Reached;
    return out;
  }

  // What the lidar leaves free along the path ahead.
  const double clearance = p.footprint_radius + p.safety_margin;
  const double horizon =
      stoppingDistance(std::max(p.desired_speed, twist.v), p) + p.stop_buffer + kLookAheadBeyondStop;
  out.free_distance = track_.freeDistance(progress_, scan.within(track_.at(progress_), horizon + clearance),
                                          clearance, horizon);

  const double speed = std::max(0.0, twist.v);
  const Vec2 target = track_.lookaheadPoint(pose.position, progress_, lookaheadDistance(speed, p));
  const Vec2 to_target = target - pose.position;
  const double heading_error = world::wrapAngle(std::atan2(to_target.y(), to_target.x()) - pose.yaw);

  // Turn toward the path first (at the start, or whenever it has swung far off).
  if (std::abs(heading_error) > p.rotate_to_heading_angle ||
      (!started_ && std::abs(heading_error) > kStartHeadingError)) {
    out.state = PursuitState::RotatingToPath;
    out.command = {0.0, rotateInPlaceSpeed(heading_error, p)};
    return out;
  }
  started_ = true;

  if (out.free_distance <= p.stop_buffer) {
    out.state = PursuitState::Blocked;
    out.command = {0.0, 0.0};
    return out;
  }
  const double k = pursuitCurvature(pose, target);
  double nearest = kInf;
  for (const Vec2& q : scan.within(pose.position, p.footprint_radius + p.proximity_distance))
    nearest = std::min(nearest, (q - pose.position).squaredNorm());
  const double gap = std::sqrt(nearest) - p.footprint_radius;
  const double v = std::min(
      regulatedSpeed(k, out.distance_to_goal, out.free_distance, p) * proximityScale(gap, p),
      std::max(p.min_regulated_speed, turnSpeedCap(track_.turningAhead(progress_, p.turn_horizon), p)));
  out.state = PursuitState::Following;
  out.command = {v, v * k};
  if (v < kBlockedSpeed) out.state = PursuitState::Blocked;
  return out;
}

}  // namespace tmprl::planning
