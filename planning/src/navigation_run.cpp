#include "navigation_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

namespace tmprl::planning::detail {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kExtraObstacleRadius = 0.03;   // m: each unknown scan return, as a disc
constexpr double kKnownReturn = 0.06;           // m: returns this close to the map are the map
constexpr double kUnknownHorizon = 4.0;         // m: unknown returns farther away are ignored
constexpr double kReturnCell = 0.05;            // m: unknown returns are thinned to one per square
constexpr double kMovedDistance = 0.15;         // m a return must move to count as moving
constexpr int kMovedReturns = 5;                // returns that moved: the obstacles in the way move
constexpr double kDetourTolerance = 0.01;       // m: how taut a replan around unknown returns is pulled
constexpr double kMaxBrakeTime = 2.0;           // s: a goal ends once at rest, or after this long braking
constexpr double kSettleTurnRate = 0.05;        // rad/s: turning slower than this is at rest
constexpr double kWheelsAtRest = 1e-3;          // m/s the wheels still drive when at rest
constexpr double kMaxFacingTime = 5.0;          // s: the longest turn to face a closed door
constexpr double kHeadingProgressWeight = 0.3;  // m per rad: how heading left counts toward the goal
constexpr double kTimeoutBase = 30.0;           // s: the default time budget, plus ...
constexpr double kTimeoutPathFactor = 3.0;      // ... three times the plan's length at speed
constexpr double kTimeoutMinSpeed = 0.1;        // m/s: the slowest speed that budget assumes
constexpr double kContactThreshold = 0.005;     // m: World::robotInContact's
}  // namespace

NavigationRun::NavigationRun(sim::World& world, MotionPlanner& planner, const NavigatorConfig& config,
                             const NavGoal& goal, DoorSet open, int robot, Traffic* traffic)
    : world_(world),
      planner_(planner),
      config_(config),
      goal_(goal),
      open_(std::move(open)),
      robot_(robot),
      traffic_(traffic),
      field_(planner.field()),
      dt_(world.dt()),
      steps_per_tick_(std::max(1, static_cast<int>(std::lround(1.0 / (config.control_rate_hz * dt_))))),
      goal_yaw_(goal.use_heading ? std::optional<double>(goal.pose.yaw) : std::nullopt),
      t0_(world.time()),
      contacts0_(world.personContacts(robot)),
      last_position_(world.robotPose(robot).position) {
  one_off_.use_cache = false;  // from wherever the robot stands: never asked again
}

// After a physics step: the distance driven and the time in contact.
void NavigationRun::stepped() {
  if (!world_.robotContacts(robot_, kContactThreshold).empty()) result_.contact_time += dt_;
  const Vec2 p = world_.robotPose(robot_).position;
  result_.distance_driven += (p - last_position_).norm();
  last_position_ = p;
}

// Every command the run gives the robot goes through here.
void NavigationRun::send(double v, double omega) {
  world_.command(robot_, v, omega);
  if (config_.on_command) config_.on_command(world_, v, omega);
}

void NavigationRun::record() {
  if (config_.record_trajectory)
    result_.trajectory.push_back({world_.time() - t0_, world_.robotPose(robot_)});
}

// Ends the goal: brakes to rest (at most kMaxBrakeTime, step by step), then fills in the result.
std::optional<NavResult> NavigationRun::finish(NavOutcome outcome) {
  send(0.0, 0.0);
  outcome_ = outcome;
  phase_ = Phase::Braking;
  braked_ = 0;
  return brake();
}

std::optional<NavResult> NavigationRun::brake() {
  if (braked_ < static_cast<int>(kMaxBrakeTime / dt_)) {
    const Twist tw = world_.robotTwist(robot_);
    if (!(std::abs(tw.v) < config_.settle_speed && std::abs(tw.omega) < kSettleTurnRate &&
          std::abs(world_.base(robot_).twist().v) < kWheelsAtRest)) {
      ++braked_;
      wait_ = 1;
      return std::nullopt;
    }
  }
  record();
  if (traffic_) traffic_->lanes[robot_].driving = false;
  const sim::PersonContacts& contacts = world_.personContacts(robot_);
  result_.outcome = outcome_;
  result_.sim_time = world_.time() - t0_;
  result_.person_contacts.robot_moving = contacts.robot_moving - contacts0_.robot_moving;
  result_.person_contacts.robot_stopped = contacts.robot_stopped - contacts0_.robot_stopped;
  result_.final_pose = world_.robotPose(robot_);
  return result_;
}

// The scan's returns, for the controller's safety check (taken afresh only when a new scan has
// come in; each return's world point is computed when a query first reaches it).
void NavigationRun::readScan() {
  if (world_.scanCount() == scans_read_) return;
  scans_read_ = world_.scanCount();
  const sim::LidarScan& scan = world_.scan(robot_);
  returns_.reset(scan);
  // The nearest unknown return ahead (people, mostly): the robot slows near them. A scan from
  // before the goal began may show a door that has opened since: it is not looked at.
  nearest_unknown_ = kInf;
  if (scan.time < t0_) return;
  const Pose2 pose = world_.robotPose(robot_);
  const Vec2 heading = pose.heading();
  const double reach = config_.caution_distance + config_.pursuit.footprint_radius;
  for (const Vec2& q : returns_.withinAhead(pose.position, reach, pose.yaw)) {
    const Vec2 d = q - pose.position;
    const double dist = d.norm();
    if (dist >= nearest_unknown_ || dist > reach || d.dot(heading) <= 0.0) continue;
    if (field_.pointFree(q, kKnownReturn, open_)) nearest_unknown_ = dist;  // not the map
  }
}

double NavigationRun::cautionCap() const {
  if (!std::isfinite(nearest_unknown_)) return kInf;
  const double gap = nearest_unknown_ - config_.pursuit.footprint_radius;
  const double scale = std::clamp(gap / config_.caution_distance, config_.caution_min_scale, 1.0);
  return scale * config_.pursuit.desired_speed;
}

// The returns the map does not explain, nearby: what to replan around. One per kReturnCell
// square (in ray order) is enough to plan around: a person close by gives dozens of returns.
std::vector<Vec2> NavigationRun::unknownReturns() {
  std::vector<Vec2> unknown;
  std::unordered_set<std::int64_t> cells;
  const Vec2 here = world_.robotPose(robot_).position;
  for (const Vec2& q : returns_.within(here, kUnknownHorizon)) {
    if ((q - here).norm() >= kUnknownHorizon || !field_.pointFree(q, kKnownReturn, open_)) continue;
    const auto cx = static_cast<std::int64_t>(std::floor(q.x() / kReturnCell));
    const auto cy = static_cast<std::int64_t>(std::floor(q.y() / kReturnCell));
    if (cells.insert(cx * 1000003 + cy).second) unknown.push_back(q);
  }
  return unknown;
}

// Turns in place to face face_target_ (at most kMaxFacingTime), on the controller's clock; then
// the goal ends Blocked.
std::optional<NavResult> NavigationRun::face() {
  if (faced_ < kMaxFacingTime) {
    const Pose2 pose = world_.robotPose(robot_);
    const Vec2 d = face_target_ - pose.position;
    const double e = world::wrapAngle(std::atan2(d.y(), d.x()) - pose.yaw);
    if (std::abs(e) > config_.pursuit.goal_tolerance_yaw) {
      send(0.0, rotateInPlaceSpeed(e, config_.pursuit));
      wait_ = steps_per_tick_;
      faced_ += steps_per_tick_ * dt_;
      return std::nullopt;
    }
  }
  return finish(NavOutcome::Blocked);
}

// Replans from where the robot is, around the unknown returns; false if no path remains.
bool NavigationRun::replan() {
  last_replan_ = world_.time();
  ExtraObstacles extra{unknownReturns(), kExtraObstacleRadius};
  PlanOptions options = one_off_;
  options.extra = &extra;
  if (!extra.points.empty()) options.refine_tolerance = kDetourTolerance;
  const MotionPath p = planner_.plan(world_.robotPose(robot_).position, goal_.pose.position, open_, options);

  if (!p.ok()) return false;
  controller_->setPath(p.points, goal_yaw_);
  ++result_.replans;
  best_remaining_ = kInf;  // a detour may be longer: progress is measured afresh
  return true;
}

// How many of `now` lie farther than kMovedDistance from every return of `before`: the unknown
// obstacles moved (noise moves a return by centimetres).
int movedReturns(const std::vector<Vec2>& before, const std::vector<Vec2>& now) {
  int moved = 0;
  const double d2 = kMovedDistance * kMovedDistance;
  for (const Vec2& q : now)
    if (std::none_of(before.begin(), before.end(), [&](const Vec2& b) { return (b - q).squaredNorm() < d2; }))
      ++moved;
  return moved;
}

// Progress is the distance (and heading) left falling by progress_step; turning counts too.
void NavigationRun::noteProgress(const PursuitOutput& out, const Pose2& pose, double now) {
  const double heading_left = goal_yaw_ ? std::abs(world::wrapAngle(*goal_yaw_ - pose.yaw)) : 0.0;
  const double remaining = out.distance_to_goal + kHeadingProgressWeight * heading_left;
  if (remaining < best_remaining_ - config_.progress_step || out.state == PursuitState::RotatingToPath ||
      out.state == PursuitState::RotatingToGoal) {
    best_remaining_ = std::min(best_remaining_, remaining);
    last_progress_ = now;
  }
}

// Stopped for something on the path: a closed door the plan goes through ends the goal
// Blocked, in front of the door and facing it; anything else is replanned around.
std::optional<NavResult> NavigationRun::whenBlocked(const PursuitOutput& out, double now) {
  send(0.0, 0.0);
  // Judge only on a scan taken after the stop began: the one that stopped the robot may
  // predate a door's opening.
  if (blocked_at_scan_ < 0) blocked_at_scan_ = world_.scanCount();
  if (world_.scanCount() <= blocked_at_scan_) return std::nullopt;
  const Vec2 at =
      controller_->path().at(out.progress + (std::isfinite(out.free_distance) ? out.free_distance : 0.0));
  const double reach = config_.pursuit.footprint_radius + config_.pursuit.safety_margin + config_.door_match;
  for (const Core& c : field_.cores())
    if (c.door >= 0 && !c.when_open && open_.size() > 0 && open_.open(c.door) && c.distance(at) <= reach) {
      // A hinged door's doorway may be closing, still swinging open, or crossed by its leaf's
      // sweep: the robot waits for the lidar to show it clear (the controller drives on by
      // itself then), up to doorway_wait, before giving up on it.
      if (world_.spec().doors[c.door].model == world::DoorModel::Hinge) {
        if (doorway_since_ < 0.0) doorway_since_ = now;
        if (now - doorway_since_ < config_.doorway_wait) {
          last_progress_ = now;  // waiting at a doorway is not being stuck
          return std::nullopt;
        }
      }
      result_.blocked_door = c.door;
      face_target_ = c.centre;
      faced_ = 0.0;
      phase_ = Phase::Facing;
      return face();
    }
  // A robot of the fleet before this one, coming this way: give way to it (docs/fleet.md).
  if (traffic_)
    if (const int other = mustGiveWayTo(); other >= 0 && startGivingWay(other, out.progress))
      return std::nullopt;
  // Something the map does not know: go round it if there is a way, else wait for it to clear.
  // Waiting for obstacles that move (people) is progress, and so is waiting behind another robot
  // of the fleet (it may stand at a door, working); for a still one, it is not (Stuck, as
  // anywhere). A jam that lasts jam_timeout ends the goal Blocked.
  if (traffic_ && robotAt(at)) last_progress_ = now;
  if (waiting_since_ < 0.0) {
    waiting_since_ = now;
    waited_on_ = unknownReturns();
  } else if (world_.scanCount() != waited_scan_) {
    std::vector<Vec2> seen = unknownReturns();
    if (movedReturns(waited_on_, seen) >= kMovedReturns) {
      last_progress_ = now;
      waited_on_ = std::move(seen);
    }
  }
  waited_scan_ = world_.scanCount();
  if (now - waiting_since_ > config_.jam_timeout) return finish(NavOutcome::Blocked);
  if (now - last_replan_ >= config_.replan_wait) replan();
  return std::nullopt;
}

std::optional<NavResult> NavigationRun::begin() {
  MotionPath plan = planner_.plan(world_.robotPose(robot_).position, goal_.pose.position, open_, one_off_);
  result_.plan_status = plan.status;
  if (!plan.ok()) return finish(NavOutcome::NoPath);
  result_.path_length = plan.length;
  result_.path = plan.points;
  timeout_ = config_.timeout > 0.0
                 ? config_.timeout
                 : kTimeoutBase + kTimeoutPathFactor * plan.length /
                                      std::max(kTimeoutMinSpeed, config_.pursuit.desired_speed);
  controller_ = config_.controller ? config_.controller : std::make_shared<PurePursuit>(config_.pursuit);
  controller_->setPath(plan.points, goal_yaw_);
  last_progress_ = world_.time();
  return drive();
}

std::optional<NavResult> NavigationRun::act() {
  switch (phase_) {
    case Phase::Driving:
      return drive();
    case Phase::Facing:
      return face();
    case Phase::Yielding:
      return giveWay();
    case Phase::Braking:
      return brake();
  }
  return brake();
}

// One control tick: the scan, the controller's command, progress, and what to do when blocked.
std::optional<NavResult> NavigationRun::drive() {
  const double now = world_.time();
  if (now - t0_ > timeout_) return finish(NavOutcome::Timeout);
  if (config_.on_tick) {
    config_.on_tick(world_, now - t0_);
    last_position_ = world_.robotPose(robot_).position;  // a push is not driving
  }
  readScan();
  const Pose2 pose = world_.robotPose(robot_);
  const PursuitOutput out = controller_->computeFromScan(pose, world_.robotTwist(robot_), returns_);
  record();
  if (traffic_) publish(out.progress);
  noteProgress(out, pose, now);
  if (now - last_progress_ > config_.stuck_timeout) return finish(NavOutcome::Stuck);
  switch (out.state) {
    case PursuitState::Reached:
      return finish(NavOutcome::Reached);
    case PursuitState::Blocked:
      if (auto done = whenBlocked(out, now)) return done;
      break;
    default:
      blocked_at_scan_ = -1;
      waiting_since_ = -1.0;
      doorway_since_ = -1.0;
      if (const double cap = cautionCap(); out.command.v > cap) {
        // Slow near people, on the same arc.
        send(cap, out.command.omega * cap / out.command.v);
      } else {
        send(out.command.v, out.command.omega);
      }
      if (out.lateral_error > config_.replan_deviation && now - last_replan_ >= config_.replan_wait) replan();
      break;
  }
  if (phase_ == Phase::Driving) wait_ = steps_per_tick_;
  return std::nullopt;
}

}  // namespace tmprl::planning::detail
