#include "people.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>

namespace tmprl::sim {

using world::Vec2;

namespace {

constexpr double kLatticeSpacing = 0.6;  // m between a crowd's roadmap points
constexpr int kMaxNodes = 1500;          // a bigger roadmap gets a wider lattice
constexpr double kNodeMargin = 0.05;     // m of clearance beyond a member's radius at a roadmap point
constexpr double kEdgeCheckStep = 0.1;   // m between checks along a roadmap edge
constexpr double kEntryGap = 1.5;        // s between members walking in through one crowd's exits
constexpr double kEnterRobotGap = 1.5;   // m: nobody steps into the world closer to the robot
constexpr double kStartRobotGap = 2.0;   // m: nor stands closer to it when a simulation starts
constexpr double kSpotMargin = 0.05;     // m between a newcomer and anyone present
constexpr double kResnapDistance = 2.5;  // m off its roadmap point: a pushed member finds its way again
constexpr double kNearZone = 1.5;        // m beyond touching the robot: a walker moves every physics step
constexpr double kRobotGap = 0.002;      // m a walker keeps from the robot's body: they never push it
constexpr double kWallReach = 1.0;       // m beyond a walker's radius: farther walls push nothing
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

// --- crowd roadmaps ---------------------------------------------------------------------------

int CrowdMap::nearestNode(const Vec2& p) const {
  int best = -1;
  double best_d = kInf;
  for (int i = 0; i < size(); ++i)
    if (const double d = (nodes[i] - p).squaredNorm(); d < best_d) {
      best_d = d;
      best = i;
    }
  return best;
}

namespace {

bool inCrowd(const world::CrowdSpec& crowd, const world::WorldSpec& spec, const Vec2& p) {
  const int r = spec.regionAt(p);
  return std::find(crowd.regions.begin(), crowd.regions.end(), r) != crowd.regions.end();
}

// Lattice points of the crowd's regions that a member stands clear at (doors closed).
std::map<std::pair<int, int>, int> latticeNodes(const world::CrowdSpec& crowd, const world::WorldSpec& spec,
                                                const BoxIndex& boxes, double spacing, CrowdMap& map) {
  Vec2 lo = Vec2::Constant(kInf), hi = Vec2::Constant(-kInf);
  for (int r : crowd.regions)
    for (const Vec2& q : spec.regions[r].polygon) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  std::map<std::pair<int, int>, int> index;
  const double need = crowd.body.radius + kNodeMargin;
  for (int iy = 0; lo.y() + (iy + 0.5) * spacing < hi.y(); ++iy)
    for (int ix = 0; lo.x() + (ix + 0.5) * spacing < hi.x(); ++ix) {
      const Vec2 p = lo + Vec2((ix + 0.5) * spacing, (iy + 0.5) * spacing);
      if (!inCrowd(crowd, spec, p) || boxes.clearance(p, {}, need) < need) continue;
      index[{ix, iy}] = map.size();
      map.nodes.push_back(p);
    }
  return index;
}

}  // namespace

CrowdMap buildCrowdMap(const world::CrowdSpec& crowd, const world::WorldSpec& spec, const BoxIndex& boxes) {
  CrowdMap map;
  double spacing = kLatticeSpacing;
  std::map<std::pair<int, int>, int> index;
  for (;;) {
    map = CrowdMap{};
    index = latticeNodes(crowd, spec, boxes, spacing, map);
    if (map.size() <= kMaxNodes) break;
    spacing *= 1.25;
  }
  const int n = map.size();
  // Edges to the eight lattice neighbours in free sight.
  std::vector<std::vector<std::pair<int, double>>> edges(n);
  const double radius = crowd.body.radius;
  for (const auto& [cell, a] : index)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const auto it = index.find({cell.first + dx, cell.second + dy});
        if (it == index.end() || it->second < a) continue;
        const Vec2 p = map.nodes[a], q = map.nodes[it->second];
        const double len = (q - p).norm();
        bool clear = true;
        for (double s = kEdgeCheckStep; s < len && clear; s += kEdgeCheckStep)
          clear = boxes.clearance(p + (s / len) * (q - p), {}, radius) >= radius;
        if (!clear) continue;
        edges[a].push_back({it->second, len});
        edges[it->second].push_back({a, len});
      }
  // All-pairs shortest paths: Dijkstra from every node; next[v][s] is v's parent toward s.
  map.next.assign(static_cast<std::size_t>(n) * n, -1);
  map.dist.assign(static_cast<std::size_t>(n) * n, kInf);
  using Item = std::pair<double, int>;
  for (int s = 0; s < n; ++s) {
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    map.dist[static_cast<std::size_t>(s) * n + s] = 0.0;
    open.push({0.0, s});
    while (!open.empty()) {
      const auto [d, u] = open.top();
      open.pop();
      if (d > map.dist[static_cast<std::size_t>(u) * n + s]) continue;
      for (const auto& [v, len] : edges[u]) {
        const double nd = d + len;
        double& dv = map.dist[static_cast<std::size_t>(v) * n + s];
        if (nd < dv) {
          dv = nd;
          map.next[static_cast<std::size_t>(v) * n + s] = u;
          open.push({nd, v});
        }
      }
    }
  }
  for (const Vec2& e : crowd.exits) map.exit_nodes.push_back(map.nearestNode(e));
  return map;
}

// --- People -----------------------------------------------------------------------------------

People::People(const world::WorldSpec& spec, const SocialForceParams& params)
    : spec_(&spec),
      params_(params),
      boxes_(spec),
      door_boxes_(spec, BoxIndex::Parts::Doors),
      walls_(spec, BoxIndex(spec, BoxIndex::Parts::Statics), door_boxes_, kWallReach),
      rng_(0) {
  for (const auto& crowd : spec.crowds) maps_.push_back(buildCrowdMap(crowd, spec, boxes_));
  for (std::size_t p = 0; p < spec.people.size(); ++p) {
    Walker w;
    w.name = spec.people[p].name;
    w.person = static_cast<int>(p);
    w.body = spec.people[p].body;
    w.speed = spec.people[p].speed;
    walkers_.push_back(w);
  }
  for (std::size_t c = 0; c < spec.crowds.size(); ++c)
    for (int k = 0; k < spec.crowds[c].count; ++k) {
      Walker w;
      w.name = spec.crowds[c].name + "." + std::to_string(k + 1);
      w.crowd = static_cast<int>(c);
      w.body = spec.crowds[c].body;
      walkers_.push_back(w);
    }
  was_active_.assign(spec.crowds.size(), 0);
  near_.assign(walkers_.size(), 0);
  double widest = 0.0;
  for (const auto& w : walkers_) widest = std::max(widest, w.body.radius);
  bucket_ = params_.cutoff + 2.0 * widest;
  const auto [lo, hi] = spec.bounds();
  bucket_origin_ = lo - Vec2::Constant(bucket_);
  bnx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - bucket_origin_.x()) / bucket_)) + 2);
  bny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - bucket_origin_.y()) / bucket_)) + 2);
  buckets_.assign(static_cast<std::size_t>(bnx_) * bny_, {});
}

BoxIndex::Box People::doorBox(int d) const {
  const auto& door = spec_->doors[d];
  return {door.center, door.axis(), 0.5 * door.width, 0.5 * door.thickness, d};
}

void People::fillBuckets() {
  for (auto& b : buckets_) b.clear();
  for (int i = 0; i < static_cast<int>(walkers_.size()); ++i) {
    const Walker& w = walkers_[i];
    if (!w.present()) continue;
    const int bx = std::clamp(static_cast<int>((w.position.x() - bucket_origin_.x()) / bucket_), 0, bnx_ - 1);
    const int by = std::clamp(static_cast<int>((w.position.y() - bucket_origin_.y()) / bucket_), 0, bny_ - 1);
    buckets_[static_cast<std::size_t>(by) * bnx_ + bx].push_back(i);
  }
}

// The social force on walker i (social_force.hpp): its goal, the others near it (from the
// neighbour buckets, in index order within each), the robot, its nearest wall and closed doors.
Vec2 People::acceleration(int i, const Vec2& goal, const RobotDiscs& robots,
                          const std::vector<char>& door_closed) {
  const Walker& w = walkers_[i];
  Vec2 a = drivingAcceleration(w.position, w.velocity, goal, w.speed, params_);
  const int bx = std::clamp(static_cast<int>((w.position.x() - bucket_origin_.x()) / bucket_), 0, bnx_ - 1);
  const int by = std::clamp(static_cast<int>((w.position.y() - bucket_origin_.y()) / bucket_), 0, bny_ - 1);
  for (int y = std::max(0, by - 1); y <= std::min(bny_ - 1, by + 1); ++y)
    for (int x = std::max(0, bx - 1); x <= std::min(bnx_ - 1, bx + 1); ++x)
      for (int j : buckets_[static_cast<std::size_t>(y) * bnx_ + x]) {
        const Walker& o = walkers_[j];
        if (j == i || !o.present()) continue;
        a += discRepulsion(w.position, w.velocity, w.body.radius, o.position, o.body.radius,
                           params_.person_strength, params_.person_range, params_);
      }
  for (const RobotDisc& r : robots)
    a += discRepulsion(w.position, w.velocity, w.body.radius, r.position, r.radius, params_.robot_strength,
                       params_.robot_range, params_);
  const BoxIndex::Box* near_walls[2];
  for (int k = walls_.boxesNear(w.position, near_walls); k-- > 0;)
    a += wallRepulsion(w.position, w.body.radius, near_walls[k]->nearest(w.position), params_);
  if (const int d = walls_.door(w.position); d >= 0 && door_closed[d])
    a += wallRepulsion(w.position, w.body.radius, doorBox(d).nearest(w.position), params_);
  return a;
}

namespace {
bool activeAt(const std::vector<world::TimeWindow>& active, double time_of_day) {
  if (active.empty()) return true;
  return std::any_of(active.begin(), active.end(),
                     [&](const world::TimeWindow& a) { return a.contains(time_of_day); });
}
}  // namespace

bool People::shouldBeHere(const Walker& w, double time_of_day) const {
  return activeAt(w.crowd >= 0 ? spec_->crowds[w.crowd].active : spec_->people[w.person].active, time_of_day);
}

int People::presentCount() const {
  return static_cast<int>(
      std::count_if(walkers_.begin(), walkers_.end(), [](const Walker& w) { return w.present(); }));
}

bool People::spotFree(const Vec2& p, double radius, const RobotDiscs& robots, double robot_gap) const {
  for (const RobotDisc& r : robots)
    if ((p - r.position).norm() < robot_gap) return false;
  for (const Walker& o : walkers_)
    if (o.present() && (o.position - p).norm() < radius + o.body.radius + kSpotMargin) return false;
  return true;
}

void People::pickGoal(Walker& w) {
  const CrowdMap& map = maps_[w.crowd];
  if (map.size() < 2) {
    w.goal = w.at;
    return;
  }
  do {
    w.goal = static_cast<int>(rng_.below(static_cast<std::uint64_t>(map.size())));
  } while (w.goal == w.at || !std::isfinite(map.dist[static_cast<std::size_t>(w.at) * map.size() + w.goal]));
}

void People::reset(Rng rng, double time_of_day, const RobotDiscs& robots) {
  rng_ = rng;
  // Every draw in a fixed order: speeds first, then the walkers present at the start.
  for (Walker& w : walkers_) {
    w.state = Walker::State::Away;
    w.velocity = Vec2::Zero();
    w.waypoint = 0;
    w.step = 1;
    w.at = w.goal = -1;
    w.until = 0.0;
    if (w.crowd >= 0) {
      const auto& c = spec_->crowds[w.crowd];
      w.speed = rng_.uniform(c.speed_min, c.speed_max);
    }
  }
  for (std::size_t c = 0; c < spec_->crowds.size(); ++c) was_active_[c] = 0;
  for (Walker& w : walkers_) {
    if (!shouldBeHere(w, time_of_day)) continue;
    if (w.crowd >= 0) {
      const CrowdMap& map = maps_[w.crowd];
      was_active_[w.crowd] = 1;
      // Somewhere in the crowd's regions, away from the robot and from the others.
      for (int attempt = 0; attempt < 4 * map.size() && map.size() > 0; ++attempt) {
        const int node = static_cast<int>(rng_.below(static_cast<std::uint64_t>(map.size())));
        if (!spotFree(map.nodes[node], w.body.radius, robots, kStartRobotGap)) continue;
        w.at = node;
        w.position = map.nodes[node];
        w.state = Walker::State::Walking;
        pickGoal(w);
        break;
      }
    } else {
      // Somewhere along its route, away from the robot.
      const auto& route = spec_->people[w.person].route;
      const int n = static_cast<int>(route.size());
      const int first = static_cast<int>(rng_.below(static_cast<std::uint64_t>(n)));
      for (int k = 0; k < n; ++k) {
        const int i = (first + k) % n;
        if (!spotFree(route[i], w.body.radius, robots, kStartRobotGap)) continue;
        w.position = route[i];
        w.waypoint = (i + 1) % n;
        w.state = Walker::State::Walking;
        break;
      }
    }
  }
}

void People::enterOrLeave(double time_of_day, const RobotDiscs& robots, std::vector<int>& entered) {
  // A crowd's window opening schedules its members' entries, one every kEntryGap.
  for (std::size_t c = 0; c < spec_->crowds.size(); ++c) {
    const bool active = activeAt(spec_->crowds[c].active, time_of_day);
    if (active && !was_active_[c]) {
      int k = 0;
      for (Walker& w : walkers_)
        if (w.crowd == static_cast<int>(c) && !w.present()) w.until = time_of_day + kEntryGap * k++;
    }
    was_active_[c] = active;
  }
  for (int i = 0; i < static_cast<int>(walkers_.size()); ++i) {
    Walker& w = walkers_[i];
    const bool here = shouldBeHere(w, time_of_day);
    if (w.present()) {
      if (!here && w.state != Walker::State::Leaving) {
        w.state = Walker::State::Leaving;
        if (w.crowd >= 0) {
          // The exit nearest along the roadmap.
          const CrowdMap& map = maps_[w.crowd];
          double best = kInf;
          for (int e : map.exit_nodes)
            if (const double d = map.dist[static_cast<std::size_t>(w.at) * map.size() + e]; d < best) {
              best = d;
              w.goal = e;
            }
        }
      }
      continue;
    }
    if (!here || time_of_day < w.until) continue;
    Vec2 door;
    int node = -1;
    if (w.crowd >= 0) {
      const CrowdMap& map = maps_[w.crowd];
      if (map.exit_nodes.empty()) continue;
      const int ordinal = i - static_cast<int>(spec_->people.size());
      node = map.exit_nodes[static_cast<std::size_t>(ordinal) % map.exit_nodes.size()];
      door = map.nodes[node];
    } else {
      door = spec_->people[w.person].route.front();
    }
    if (!spotFree(door, w.body.radius, robots, kEnterRobotGap)) continue;  // wait for the way to clear
    w.position = door;
    w.velocity = Vec2::Zero();
    w.state = Walker::State::Walking;
    if (w.crowd >= 0) {
      w.at = node;
      pickGoal(w);
    } else {
      w.waypoint = 1;
      w.step = 1;
    }
    entered.push_back(i);
  }
}

Vec2 People::target(Walker& w, double time_of_day, const RobotDiscs& robots) {
  if (w.crowd < 0) {
    const auto& person = spec_->people[w.person];
    const int n = static_cast<int>(person.route.size());
    if ((person.route[w.waypoint] - w.position).norm() < params_.arrival_distance) {
      if (w.state == Walker::State::Leaving && w.waypoint == 0) return w.position;  // out: see steer
      if (person.loop) {
        w.waypoint = (w.waypoint + 1) % n;
      } else {
        if (w.waypoint + w.step < 0 || w.waypoint + w.step >= n) w.step = -w.step;
        w.waypoint += w.step;
      }
    }
    return person.route[w.waypoint];
  }
  const CrowdMap& map = maps_[w.crowd];
  const int n = map.size();
  if ((map.nodes[w.at] - w.position).norm() > kResnapDistance) w.at = map.nearestNode(w.position);
  if (w.state == Walker::State::Pausing) {
    if (time_of_day < w.until) return w.position;
    w.state = Walker::State::Walking;
    pickGoal(w);
  }
  auto nextHop = [&] {
    return w.at == w.goal ? w.at : map.next[static_cast<std::size_t>(w.at) * n + w.goal];
  };
  int hop = nextHop();
  // A member whose next point is where a robot stands goes elsewhere: people walk round a
  // robot in their way, they do not lean on it until it leaves.
  auto robotAt = [&](const Vec2& point) {
    for (const RobotDisc& r : robots)
      if ((point - r.position).norm() < w.body.radius + r.radius + params_.arrival_distance) return true;
    return false;
  };
  if (w.state == Walker::State::Walking && hop >= 0 && robotAt(map.nodes[hop])) {
    pickGoal(w);
    hop = nextHop();
  }
  if (hop < 0) {  // no way from here: head for the goal itself
    return map.nodes[w.goal];
  }
  if ((map.nodes[hop] - w.position).norm() < params_.arrival_distance) {
    w.at = hop;
    if (w.at == w.goal && w.state == Walker::State::Walking) {
      w.state = Walker::State::Pausing;
      w.until = time_of_day + rng_.uniform(0.0, spec_->crowds[w.crowd].max_pause);
      return w.position;
    }
  }
  return map.nodes[hop];
}

void People::steer(double time_of_day, double period, const RobotDiscs& robots,
                   const std::vector<char>& door_closed, std::vector<int>& entered, std::vector<int>& left) {
  enterOrLeave(time_of_day, robots, entered);
  fillBuckets();
  for (int i = 0; i < static_cast<int>(walkers_.size()); ++i) {
    Walker& w = walkers_[i];
    if (!w.present()) continue;
    const Vec2 goal = target(w, time_of_day, robots);
    // Out through its door: a crowd member at its exit, a person back at its first waypoint.
    const bool out =
        w.state == Walker::State::Leaving &&
        (w.crowd >= 0
             ? w.at == w.goal && (maps_[w.crowd].nodes[w.at] - w.position).norm() < params_.arrival_distance
             : w.waypoint == 0 && (goal - w.position).norm() < params_.arrival_distance);
    if (out) {
      w.state = Walker::State::Away;
      w.velocity = Vec2::Zero();
      left.push_back(i);
      continue;
    }
    const Vec2 a = acceleration(i, goal, robots, door_closed);
    w.velocity = integrateVelocity(w.velocity, a, period, w.speed, params_);
  }
  for (std::size_t i = 0; i < walkers_.size(); ++i) {
    Walker& w = walkers_[i];
    near_[i] = w.present() && near(static_cast<int>(i), robots, kNearZone);
    if (w.present() && !near_[i]) moveOne(w, period, robots, door_closed);
  }
}

// Moves p out of the disc of radius `clear` around q, if it is inside.
namespace {
bool pushOutOf(Vec2& p, const Vec2& q, double clear) {
  const Vec2 d = p - q;
  const double n = d.norm();
  if (n >= clear) return false;
  p = q + (n > 1e-9 ? Vec2(d / n) : Vec2(1, 0)) * clear;
  return true;
}
}  // namespace

bool People::near(int i, const RobotDiscs& robots, double zone) const {
  const Walker& w = walkers_[i];
  for (const RobotDisc& r : robots)
    if ((w.position - r.position).norm() < w.body.radius + r.radius + zone) return true;
  return false;
}

void People::moveOne(Walker& w, double dt, const RobotDiscs& robots, const std::vector<char>& door_closed) {
  const Vec2 from = w.position;
  Vec2 p = from + dt * w.velocity;
  // Walls and obstacles (again after a push, for corners), closed doors, then the robot: a
  // walker yields.
  const BoxIndex::Box* near_walls[2];
  const int n = walls_.boxesNear(p, near_walls);
  for (int pass = 0; pass < 2; ++pass) {
    bool pushed = false;
    for (int k = 0; k < n; ++k) pushed |= pushOutOf(p, near_walls[k]->nearest(p), w.body.radius);
    if (!pushed) break;
  }
  if (const int d = walls_.door(p); d >= 0 && door_closed[d])
    pushOutOf(p, doorBox(d).nearest(p), w.body.radius);
  for (const RobotDisc& r : robots) pushOutOf(p, r.position, w.body.radius + r.radius + kRobotGap);
  w.position = p;
  w.velocity = (p - from) / dt;
}

void People::move(double dt, const RobotDiscs& robots, const std::vector<char>& door_closed) {
  for (std::size_t i = 0; i < walkers_.size(); ++i)
    if (walkers_[i].present() && near_[i]) moveOne(walkers_[i], dt, robots, door_closed);
}

}  // namespace tmprl::sim
