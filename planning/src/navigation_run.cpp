#include "navigation_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

namespace tmprl::planning::detail {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kExtraObstacleRadius = 0.03;  // m: each unknown scan return, as a disc
constexpr double kKnownReturn = 0.06;          // m: returns this close to the map are the map
constexpr double kUnknownHorizon = 4.0;        // m: unknown returns farther away are ignored
constexpr double kReturnCell = 0.05;
constexpr double kMovedDistance = 0.15;         // m a return must move to count as moving
constexpr int kMovedReturns = 5;                // returns that moved: the obstacles in the way move
constexpr double kDetourTolerance = 0.01;       // m: how taut a replan around unknown returns is pulled // m:
                                                // unknown returns are thinned to one per square
constexpr double kMaxBrakeTime = 2.0;           // s: a goal ends once at rest, or after this long braking
constexpr double kSettleTurnRate = 0.05;        // rad/s: turning slower than this is at rest
constexpr double kWheelsAtRest = 1e-3;          // m/s the wheels still drive when at rest
constexpr double kMaxFacingTime = 5.0;          // s: the longest turn to face a closed door
constexpr double kHeadingProgressWeight = 0.3;  // m per rad: how heading left counts toward the goal
constexpr double kTimeoutBase = 30.0;           // s: the default time budget, plus ...
constexpr double kTimeoutPathFactor = 3.0;      // ... three times the plan's length at speed
constexpr double kTimeoutMinSpeed = 0.1;        // m/s: the slowest speed that budget assumes
constexpr double kContactThreshold = 0.005;     // m: World::robotInContact's
// Right of way (docs/fleet.md).
constexpr double kGiveWayRange = 3.0;  // m: a robot before this one nearer than this may be given way
constexpr double kPassingGap = 0.15;   // m between two footprints for one to pass the other
constexpr double kRefugeGap = 0.5;     // m between a refuge's footprint and the other's path
constexpr double kRefugeRange = 12.0;  // m: how far a refuge is looked for
constexpr double kRefugeStep = 0.25;   // m between the refuges tried, on a grid
constexpr int kRefugeTries = 16;       // nearest refuges planned to, at most
constexpr double kSampleStep = 0.1;    // m: paths are compared at this spacing
constexpr double kWayPointStep = 0.5;  // m between the points of the way on tried as waypoints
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
  for (const Vec2& q :
       returns_.within(pose.position, config_.caution_distance + config_.pursuit.footprint_radius)) {
    const Vec2 d = q - pose.position;
    const double dist = d.norm();
    if (dist >= nearest_unknown_ || dist > config_.caution_distance + config_.pursuit.footprint_radius ||
        d.dot(heading) <= 0.0)
      continue;
    if (field_.clearance(q, open_, kKnownReturn) >= kKnownReturn) nearest_unknown_ = dist;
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
    if ((q - here).norm() >= kUnknownHorizon || field_.clearance(q, open_, kKnownReturn) < kKnownReturn)
      continue;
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
  // Waiting for obstacles that move (people) is progress; for a still one, it is not (Stuck, as
  // anywhere). A jam that lasts jam_timeout ends the goal Blocked.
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

// --- right of way (docs/fleet.md) ---------------------------------------------------------------

namespace {
// The path from arc length s on.
std::vector<Vec2> pathFrom(const PathTrack& track, double s) {
  std::vector<Vec2> out{track.at(s)};
  const auto& points = track.points();
  double along = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    along += (points[i] - points[i - 1]).norm();
    if (along > s) out.push_back(points[i]);
  }
  return out;
}
// The path up to arc length s.
std::vector<Vec2> pathUpTo(const PathTrack& track, double s) {
  std::vector<Vec2> out;
  const auto& points = track.points();
  double along = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) along += (points[i] - points[i - 1]).norm();
    if (along >= s) break;
    out.push_back(points[i]);
  }
  out.push_back(track.at(s));
  return out;
}
}  // namespace

void NavigationRun::publish(double progress) {
  Traffic::Lane& lane = traffic_->lanes[robot_];
  lane.driving = true;
  lane.position = world_.robotPose(robot_).position;
  lane.radius = config_.pursuit.footprint_radius;
  lane.ahead = pathFrom(controller_->path(), progress);
}

int NavigationRun::mustGiveWayTo() const {
  const Vec2 here = world_.robotPose(robot_).position;
  for (int other = 0; other < robot_; ++other) {
    const Traffic::Lane& lane = traffic_->lanes[other];
    if (!lane.driving || (lane.position - here).norm() > kGiveWayRange) continue;
    const double gap = lane.radius + config_.pursuit.footprint_radius + kPassingGap;
    if (distanceToPolyline(here, lane.ahead) < gap) return other;
  }
  return -1;
}

// The refuge: first back along the way the robot came (free, since it came that way), the first
// point that keeps a passing gap from the other robot and the rest of its path; failing that,
// from where that way began, the nearest free point of the building (on a grid, inside a region)
// that keeps that gap, is not behind the other robot as the crow flies, and that the plan
// reaches without passing the other robot.
bool NavigationRun::startGivingWay(int other, double progress) {
  const Traffic::Lane& lane = traffic_->lanes[other];
  const double gap = lane.radius + config_.pursuit.footprint_radius + kPassingGap;
  const double clear = lane.radius + config_.pursuit.footprint_radius + kRefugeGap;
  const double free = planner_.radius();
  auto refuge = [&](const Vec2& p) {
    return world_.spec().regionAt(p) >= 0 && field_.clearance(p, open_, free) >= free &&
           (p - lane.position).norm() >= clear && distanceToPolyline(p, lane.ahead) >= clear;
  };
  std::vector<Vec2> way = pathUpTo(controller_->path(), progress);
  std::reverse(way.begin(), way.end());
  std::vector<Vec2> path{way.front()};
  bool found = false;
  for (std::size_t i = 0; i + 1 < way.size() && !found; ++i) {
    const Vec2 d = way[i + 1] - way[i];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / kSampleStep)));
    for (int k = 1; k <= n && !found; ++k) {
      const Vec2 q = way[i] + d * (static_cast<double>(k) / n);
      if (k == n) path.push_back(q);
      if (refuge(q)) {
        if (k < n) path.push_back(q);
        found = true;
      }
    }
  }
  if (!found) {
    const Vec2 from = path.back();
    std::vector<std::pair<double, Vec2>> refuges;
    const int n = static_cast<int>(kRefugeRange / kRefugeStep);
    for (int iy = -n; iy <= n; ++iy)
      for (int ix = -n; ix <= n; ++ix) {
        const Vec2 p = from + kRefugeStep * Vec2(ix, iy);
        const double d = (p - from).norm();
        if (d <= kRefugeRange && refuge(p) && world::distanceToSegment(lane.position, from, p) >= gap)
          refuges.push_back({d, p});
      }
    std::stable_sort(refuges.begin(), refuges.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (int k = 0; k < std::min<int>(kRefugeTries, static_cast<int>(refuges.size())) && !found; ++k) {
      const MotionPath on = planner_.plan(from, refuges[k].second, open_, one_off_);
      if (!on.ok() || distanceToPolyline(lane.position, on.points) < gap - kPassingGap) continue;
      path.insert(path.end(), on.points.begin() + 1, on.points.end());
      found = true;
    }
  }
  if (!found || path.size() < 2) return false;
  way_on_.assign(path.rbegin(), path.rend());
  const std::vector<Vec2> rest = pathFrom(controller_->path(), progress);
  way_on_.insert(way_on_.end(), rest.begin(), rest.end());
  controller_->setPath(path, std::nullopt);
  phase_ = Phase::Yielding;
  give_way_to_ = other;
  yield_since_ = world_.time();
  ++result_.gave_way;
  at_refuge_ = false;
  wait_ = steps_per_tick_;
  return true;
}

// The way on to the goal once the other robot has passed, clear of the fleet's robots that stand
// (their goals ended): the plan on the map if it keeps a passing gap from them; else through a
// point of the way back (way_on_), reached with the standing robots as obstacles, and on from
// there. (A plan around them from here alone can fail where the roadmap is sparse, in a corridor
// one robot wide.)
std::optional<std::vector<Vec2>> NavigationRun::wayOn(const Vec2& here) {
  ExtraObstacles standing{{}, 0.0};
  for (int r = 0; r < static_cast<int>(traffic_->lanes.size()); ++r)
    if (r != robot_ && !traffic_->lanes[r].driving) {
      standing.points.push_back(world_.robotPose(r).position);
      standing.radius = std::max(standing.radius, world_.spec().robotModel(r).footprint_radius);
    }
  const double gap = standing.radius + config_.pursuit.footprint_radius + kPassingGap;
  auto clear = [&](const std::vector<Vec2>& path) {
    for (const Vec2& p : standing.points)
      if (distanceToPolyline(p, path) < gap) return false;
    return true;
  };
  const MotionPath direct = planner_.plan(here, goal_.pose.position, open_, one_off_);
  if (direct.ok() && clear(direct.points)) return direct.points;
  PlanOptions around = one_off_;
  around.extra = &standing;
  double along = 0.0;
  for (std::size_t i = 0; i + 1 < way_on_.size(); ++i) {
    along += (way_on_[i + 1] - way_on_[i]).norm();
    if (along < kWayPointStep) continue;
    along = 0.0;
    const MotionPath first = planner_.plan(here, way_on_[i + 1], open_, around);
    if (!first.ok()) continue;
    const MotionPath then = planner_.plan(way_on_[i + 1], goal_.pose.position, open_, one_off_);
    if (!then.ok() || !clear(then.points)) continue;
    std::vector<Vec2> path = first.points;
    path.insert(path.end(), then.points.begin() + 1, then.points.end());
    return path;
  }
  return std::nullopt;
}

bool NavigationRun::passed(int other) const {
  const Traffic::Lane& lane = traffic_->lanes[other];
  if (!lane.driving) return true;
  const double gap = lane.radius + config_.pursuit.footprint_radius + kPassingGap;
  std::vector<Vec2> its = lane.ahead;
  its.insert(its.begin(), lane.position);
  return distanceBetween(way_on_, its, kSampleStep) >= gap;
}

// One control tick while giving way: to the refuge, then still until the other robot no longer
// needs the way on; then the goal again, from here. Giving way is not being stuck.
std::optional<NavResult> NavigationRun::giveWay() {
  const double now = world_.time();
  last_progress_ = now;
  if (now - yield_since_ > config_.jam_timeout) {
    result_.giving_way_time += now - yield_since_;
    return finish(NavOutcome::Blocked);
  }
  readScan();
  const Pose2 pose = world_.robotPose(robot_);
  double progress = 0.0;
  if (at_refuge_) {
    send(0.0, 0.0);
  } else {
    const PursuitOutput out = controller_->computeFromScan(pose, world_.robotTwist(robot_), returns_);
    progress = out.progress;
    if (out.state == PursuitState::Reached) {
      at_refuge_ = true;
      send(0.0, 0.0);
    } else if (out.state == PursuitState::Blocked) {
      send(0.0, 0.0);
    } else {
      const double cap = cautionCap();
      send(std::min(out.command.v, cap),
           out.command.v > cap ? out.command.omega * cap / out.command.v : out.command.omega);
    }
  }
  record();
  publish(progress);
  wait_ = steps_per_tick_;
  if (!passed(give_way_to_)) return std::nullopt;

  if (now - last_replan_ < config_.replan_wait) return std::nullopt;
  last_replan_ = now;
  const std::optional<std::vector<Vec2>> on = wayOn(pose.position);
  if (!on) return std::nullopt;  // wait on, up to the jam timeout
  controller_->setPath(*on, goal_yaw_);
  ++result_.replans;
  result_.giving_way_time += now - yield_since_;
  best_remaining_ = kInf;
  phase_ = Phase::Driving;
  give_way_to_ = -1;
  return std::nullopt;
}

}  // namespace tmprl::planning::detail
