#include "tmprl/planning/navigator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tmprl::planning {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kExtraObstacleRadius = 0.03;  // m: each unknown scan return, as a disc
constexpr double kKnownReturn = 0.06;          // m: returns this close to the map are the map
constexpr double kUnknownHorizon = 4.0;        // m: unknown returns farther away are ignored
}  // namespace

const char* toString(NavOutcome outcome) {
  switch (outcome) {
    case NavOutcome::Reached: return "reached";
    case NavOutcome::Blocked: return "blocked";
    case NavOutcome::NoPath: return "no_path";
    case NavOutcome::Stuck: return "stuck";
    case NavOutcome::Timeout: return "timeout";
  }
  return "unknown";
}

Navigator::Navigator(sim::World& world, MotionPlanner& planner, NavigatorConfig config)
    : world_(world), planner_(planner), config_(config) {
  config_.pursuit.footprint_radius = world.spec().robot.footprint_radius;
  config_.pursuit.desired_speed = std::min(config_.pursuit.desired_speed, world.spec().robot.maxLinearSpeed());
}

DoorSet Navigator::currentDoors() const {
  DoorSet open = DoorSet::allClosed(world_.spec().doors.size());
  for (int d = 0; d < static_cast<int>(open.size()); ++d) open.set(d, world_.doorOpen(d));
  return open;
}

NavResult Navigator::navigate(const NavGoal& goal) {
  NavResult result;
  const double t0 = world_.time();
  const DoorSet open = goal.open ? *goal.open : currentDoors();
  const ObstacleField& field = planner_.field();
  const double dt = world_.dt();
  const int steps_per_tick = std::max(1, static_cast<int>(std::lround(1.0 / (config_.control_rate_hz * dt))));
  const std::optional<double> goal_yaw = goal.use_heading ? std::optional<double>(goal.pose.yaw) : std::nullopt;

  Vec2 last_position = world_.robotPose().position;
  auto advance = [&](int steps) {
    for (int k = 0; k < steps; ++k) {
      world_.step();
      if (world_.robotInContact()) result.contact_time += dt;
      const Vec2 p = world_.robotPose().position;
      result.distance_driven += (p - last_position).norm();
      last_position = p;
    }
  };
  auto record = [&] {
    if (config_.record_trajectory) result.trajectory.push_back({world_.time() - t0, world_.robotPose()});
  };
  // Ends the goal: brakes to rest (at most two seconds) and fills in the result.
  auto finish = [&](NavOutcome outcome) {
    world_.command(0.0, 0.0);
    for (int k = 0; k < static_cast<int>(2.0 / dt); ++k) {
      const Twist tw = world_.robotTwist();
      if (std::abs(tw.v) < config_.settle_speed && std::abs(tw.omega) < 0.05 && std::abs(world_.base().twist().v) < 1e-3) break;
      advance(1);
    }
    record();
    result.outcome = outcome;
    result.sim_time = world_.time() - t0;
    result.final_pose = world_.robotPose();
    return result;
  };

  // The scan's returns as world points, for the controller's safety check (read again only
  // when a new scan has come in).
  std::vector<Vec2> returns;
  std::int64_t scans_read = -1;
  auto readScan = [&] {
    if (world_.scanCount() == scans_read) return;
    scans_read = world_.scanCount();
    returns.clear();
    const world::LidarScan& scan = world_.scan();
    for (int i = 0; i < static_cast<int>(scan.ranges.size()); ++i)
      if (scan.ranges[i] < scan.range_max) returns.push_back(scan.point(i));
  };
  // The returns the map does not explain, nearby: what to replan around.
  auto unknownReturns = [&] {
    std::vector<Vec2> unknown;
    const Vec2 here = world_.robotPose().position;
    for (const Vec2& q : returns)
      if ((q - here).norm() < kUnknownHorizon && field.clearance(q, open, kKnownReturn) >= kKnownReturn)
        unknown.push_back(q);
    return unknown;
  };

  // Turns in place to face `target` (at most five seconds), on the controller's clock.
  auto faceTowards = [&](const Vec2& target, auto&& step) {
    for (double waited = 0.0; waited < 5.0; waited += steps_per_tick * dt) {
      const Pose2 pose = world_.robotPose();
      const Vec2 d = target - pose.position;
      const double e = world::wrapAngle(std::atan2(d.y(), d.x()) - pose.yaw);
      if (std::abs(e) <= config_.pursuit.goal_tolerance_yaw) break;
      world_.command(0.0, rotateInPlaceSpeed(e, config_.pursuit));
      step(steps_per_tick);
    }
  };

  PlanOptions one_off;
  one_off.use_cache = false;  // from wherever the robot stands: never asked again
  MotionPath plan = planner_.plan(world_.robotPose().position, goal.pose.position, open, one_off);
  result.plan_status = plan.status;
  if (!plan.ok()) return finish(NavOutcome::NoPath);
  result.path_length = plan.length;
  result.path = plan.points;
  const double timeout = config_.timeout > 0.0 ? config_.timeout
                                               : 30.0 + 3.0 * plan.length / std::max(0.1, config_.pursuit.desired_speed);

  std::shared_ptr<LocalController> controller =
      config_.controller ? config_.controller : std::make_shared<PurePursuit>(config_.pursuit);
  LocalController& pursuit = *controller;
  pursuit.setPath(plan.points, goal_yaw);
  double best_remaining = kInf, last_progress = world_.time(), last_replan = -kInf;
  std::int64_t blocked_at_scan = -1;  // the scan count when the robot last stopped for an obstacle

  // Replans from where the robot is, around the unknown returns; false if no path remains.
  auto replan = [&] {
    last_replan = world_.time();
    ExtraObstacles extra{unknownReturns(), kExtraObstacleRadius};
    PlanOptions options = one_off;
    options.extra = &extra;
    const MotionPath p = planner_.plan(world_.robotPose().position, goal.pose.position, open, options);
    if (!p.ok()) return false;
    pursuit.setPath(p.points, goal_yaw);
    ++result.replans;
    best_remaining = kInf;  // a detour may be longer: progress is measured afresh
    return true;
  };

  for (;;) {
    const double now = world_.time();
    if (now - t0 > timeout) return finish(NavOutcome::Timeout);
    if (config_.on_tick) {
      config_.on_tick(world_, now - t0);
      last_position = world_.robotPose().position;  // a push is not driving
    }
    readScan();
    const Pose2 pose = world_.robotPose();
    const PursuitOutput out = pursuit.compute(pose, world_.robotTwist(), returns);
    record();

    const double remaining = out.distance_to_goal + 0.3 * std::abs(goal_yaw ? world::wrapAngle(*goal_yaw - pose.yaw) : 0.0);
    if (remaining < best_remaining - config_.progress_step || out.state == PursuitState::RotatingToPath ||
        out.state == PursuitState::RotatingToGoal) {
      best_remaining = std::min(best_remaining, remaining);
      last_progress = now;
    }
    if (now - last_progress > config_.stuck_timeout) return finish(NavOutcome::Stuck);

    switch (out.state) {
      case PursuitState::Reached:
        return finish(NavOutcome::Reached);
      case PursuitState::Blocked: {
        world_.command(0.0, 0.0);
        // Judge only on a scan taken after the stop began: the one that stopped the robot may
        // predate a door's opening.
        if (blocked_at_scan < 0) blocked_at_scan = world_.scanCount();
        if (world_.scanCount() <= blocked_at_scan) break;
        // A door the plan went through, closed: stop in front of it and say so.
        const Vec2 at = pursuit.path().at(out.progress + (std::isfinite(out.free_distance) ? out.free_distance : 0.0));
        const double reach = config_.pursuit.footprint_radius + config_.pursuit.safety_margin + config_.door_match;
        for (const Core& c : field.cores())
          if (c.door >= 0 && open.size() > 0 && open.open(c.door) && c.distance(at) <= reach) {
            result.blocked_door = c.door;
            faceTowards(c.centre, advance);
            return finish(NavOutcome::Blocked);
          }
        // Something the map does not know: go round it if there is a way.
        if (now - last_replan >= config_.replan_wait) replan();
        break;
      }
      default:
        blocked_at_scan = -1;
        world_.command(out.command.v, out.command.omega);
        if (out.lateral_error > config_.replan_deviation && now - last_replan >= config_.replan_wait) replan();
        break;
    }
    advance(steps_per_tick);
  }
}

}  // namespace tmprl::planning
