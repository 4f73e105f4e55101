// NavigationRun's right of way (docs/fleet.md, "Driving among robots: the right of way"): the lane
// each goal of a fleet tells the others, who gives way to whom, the refuge, and going on once the
// other robot has passed.
#include <algorithm>
#include <cmath>
#include <limits>

#include "navigation_run.hpp"

namespace tmprl::planning::detail {

namespace {

constexpr double kGiveWayRange = 3.0;  // m: a robot before this one nearer than this may be given way
constexpr double kPassingGap = 0.15;   // m between two footprints for one to pass the other
constexpr double kRefugeGap = 0.5;     // m between a refuge's footprint and the other's path
constexpr double kRefugeRange = 12.0;  // m: how far a refuge is looked for
constexpr double kRefugeStep = 0.25;   // m between the refuges tried, on a grid
constexpr int kRefugeTries = 16;       // nearest refuges planned to, at most
constexpr double kSampleStep = 0.1;    // m: paths are compared at this spacing
constexpr double kWayPointStep = 0.5;  // m between the points of the way on tried as waypoints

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

bool NavigationRun::robotAt(const Vec2& at) const {
  for (int other = 0; other < world_.robotCount(); ++other) {
    if (other == robot_) continue;
    const double reach = world_.spec().robotModel(other).footprint_radius + config_.pursuit.footprint_radius +
                         config_.pursuit.safety_margin + kPassingGap;
    if ((world_.robotPose(other).position - at).norm() <= reach) return true;
  }
  return false;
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
  best_remaining_ = std::numeric_limits<double>::infinity();
  phase_ = Phase::Driving;
  give_way_to_ = -1;
  return std::nullopt;
}

}  // namespace tmprl::planning::detail
