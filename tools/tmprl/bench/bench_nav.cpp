// bench nav: how close the motion planner's paths are to the exact optimum, how long a query
// takes, and how fast a whole navigation runs through physics.
//
// On the largest world in worlds/ (by the area of its bounds), for every pair of landmarks
// and door approach poses with every door open: the ratio of the planner's path length to the
// exact shortest path (TangentGraph), and the time of one uncached query. As a baseline, a
// grid Dijkstra at 5 cm (8-connected, like ROS global_planner) on the longest pair. Then one
// navigation between the two points farthest apart, with lidar and controller running, gives
// the real-time factor, and the same drive replayed without the navigator gives its ratio to
// the bare physics and lidar (rtf_over_bare_physics).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <queue>

#include "bench/bench.hpp"
#include "reference/exact_paths.hpp"
#include "tmprl/planning/motion_planner.hpp"
#include "tmprl/planning/navigator.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/occupancy.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::cli {
namespace {

using Clock = BenchClock;

// The largest world without people (bench crowd measures those; here a person walking by would
// make the figures depend on the day).
world::WorldSpec largestWorld() {
  world::WorldSpec best;
  double best_area = -1.0;
  for (const auto& file : world::worldFiles()) {
    try {
      world::WorldSpec w = world::loadWorld(file);
      if (w.hasPeople()) continue;
      auto [lo, hi] = w.bounds();
      const double area = (hi - lo).prod();
      if (area > best_area) {
        best_area = area;
        best = std::move(w);
      }
    } catch (const world::LoadError&) {
      // a broken world is not a benchmark; `tmprl check` reports it
    }
  }
  if (best_area < 0) throw std::runtime_error("bench nav: no loadable world in worlds/");
  return best;
}

// Shortest 8-connected path length on the grid of cells free for a disc of radius `radius`.
double gridDijkstra(const world::WorldSpec& spec, const world::Vec2& from, const world::Vec2& to,
                    double radius) {
  const world::GridMap g = world::rasterize(spec, world::Doorways::Open, 0.05, radius);
  auto cell = [&](const world::Vec2& p) {
    const int ix = static_cast<int>(std::floor((p.x() - g.origin.x()) / g.resolution));
    const int iy = static_cast<int>(std::floor((p.y() - g.origin.y()) / g.resolution));
    return g.index(ix, iy);
  };
  const int source = cell(from), target = cell(to);
  std::vector<double> dist(g.blocked.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[source] = 0.0;
  open.push({0.0, source});
  const double r = g.resolution, diag = r * std::sqrt(2.0);
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[u]) continue;
    if (u == target) break;
    const int ux = u % g.width, uy = u / g.width;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !g.contains(ux + dx, uy + dy)) continue;
        const int v = g.index(ux + dx, uy + dy);
        if (g.blocked[v]) continue;
        const double nd = d + (dx != 0 && dy != 0 ? diag : r);
        if (nd < dist[v]) {
          dist[v] = nd;
          open.push({nd, v});
        }
      }
  }
  return dist[target];
}

struct QueryPoint {
  std::string name;
  world::Pose2 pose;
};

// Every landmark and every door approach pose.
std::vector<QueryPoint> queryPoints(const world::WorldSpec& world) {
  std::vector<QueryPoint> points;
  for (const auto& l : world.landmarks) points.push_back({l.name, l.pose});
  for (const auto& d : world.doors)
    for (int k = 0; k < 2; ++k)
      points.push_back({d.name + "@" + world.regions[d.regions[k]].name, d.approach[k]});
  return points;
}

// The planner's paths over pairs of points against the exact optimum.
struct PairStats {
  std::vector<double> ratios, query_ms;
  double worst = 0.0, longest = 0.0;
  std::string worst_pair;
  int longest_i = 0, longest_j = 1, failures = 0;
};

PairStats measurePairs(planning::MotionPlanner& planner, const reference::TangentGraph& exact,
                       const std::vector<QueryPoint>& points, const planning::DoorSet& open,
                       std::size_t max_pairs) {
  PairStats st;
  for (std::size_t i = 0; i < points.size() && st.ratios.size() < max_pairs; ++i) {
    std::vector<world::Vec2> targets;
    for (std::size_t j = i + 1; j < points.size(); ++j) targets.push_back(points[j].pose.position);
    const std::vector<double> optimum = exact.shortestLengths(points[i].pose.position, targets);
    for (std::size_t j = i + 1; j < points.size() && st.ratios.size() < max_pairs; ++j) {
      const auto q0 = Clock::now();
      const planning::MotionPath path = planner.plan(points[i].pose.position, points[j].pose.position, open);
      st.query_ms.push_back(msSince(q0));
      const double best = optimum[j - i - 1];
      if (!path.ok() || !std::isfinite(best)) {
        ++st.failures;
        continue;
      }
      const double ratio = path.length / best;
      st.ratios.push_back(ratio);
      if (ratio > st.worst) {
        st.worst = ratio;
        st.worst_pair = points[i].name + " -> " + points[j].name;
      }
      if (best > st.longest) {
        st.longest = best;
        st.longest_i = static_cast<int>(i);
        st.longest_j = static_cast<int>(j);
      }
    }
  }
  return st;
}

// One whole navigation across the world through physics, three times over (the same seed, so
// the same drive); the real-time factor is the median of the three. Each run is followed by the
// same drive without the navigator: the same world, seed and doors, and the commands the
// navigator gave, at the same steps (bare physics and lidar). The ratio of the two rtfs is what
// planning and control cost on top of the physics.
struct NavRuns {
  planning::NavResult nav;
  std::vector<double> rtfs, bare_rtfs;
  double wall_s = 0.0;
  bool same_drive = true;  ///< every bare drive ended at the navigation's final pose, to the bit
};

// The commands of a drive: commands[k] given at step steps[k], the drive ending at step `end`.
struct CommandLog {
  std::vector<std::int64_t> steps;
  std::vector<sim::Twist> commands;
  std::int64_t end = 0;
};

std::unique_ptr<sim::World> startedWorld(const world::WorldSpec& world, const world::Pose2& from,
                                         std::uint64_t seed) {
  auto w = std::make_unique<sim::World>(world, seed);
  w->teleportRobot(from);
  w->stepFor(w->requestAllOpen() - w->time() + w->dt());  // every door open first
  return w;
}

// The logged drive again, without the navigator; returns its rtf and whether it ended at `end`.
std::pair<double, bool> bareDrive(const world::WorldSpec& world, const world::Pose2& from, std::uint64_t seed,
                                  const CommandLog& log, const world::Pose2& end) {
  const std::unique_ptr<sim::World> owned = startedWorld(world, from, seed);
  sim::World& w = *owned;
  const double t_start = w.time();
  const auto t0 = Clock::now();
  for (std::size_t k = 0; k < log.steps.size(); ++k) {
    while (w.steps() < log.steps[k]) w.step();
    w.command(log.commands[k].v, log.commands[k].omega);
  }
  while (w.steps() < log.end) w.step();
  const double wall_s = msSince(t0) / 1e3;
  const world::Pose2 p = w.robotPose();
  return {(w.time() - t_start) / std::max(wall_s, 1e-9), p.position == end.position && p.yaw == end.yaw};
}

NavRuns timeNavigation(const world::WorldSpec& world, planning::MotionPlanner& planner,
                       const world::Pose2& from, const world::Pose2& to, const planning::DoorSet& open,
                       std::uint64_t seed) {
  NavRuns out;
  for (int run = 0; run < 3; ++run) {
    const std::unique_ptr<sim::World> started = startedWorld(world, from, seed);
    sim::World& sim_world = *started;
    CommandLog log;
    planning::NavigatorConfig config;
    config.on_command = [&log](sim::World& w, double v, double omega) {
      log.steps.push_back(w.steps());
      log.commands.push_back({v, omega});
    };
    planning::Navigator navigator(sim_world, planner, config);
    planning::NavGoal goal;
    goal.pose = to;
    goal.open = open;
    const auto t0 = Clock::now();
    out.nav = navigator.navigate(goal);
    out.wall_s = msSince(t0) / 1e3;
    out.rtfs.push_back(out.nav.sim_time / std::max(out.wall_s, 1e-9));
    log.end = sim_world.steps();
    const auto [bare_rtf, same] = bareDrive(world, from, seed, log, sim_world.robotPose());
    out.bare_rtfs.push_back(bare_rtf);
    out.same_drive = out.same_drive && same;
  }
  return out;
}

}  // namespace

nlohmann::json benchNav(const BenchOptions& options) {
  const world::WorldSpec world =
      options.world.empty() ? largestWorld() : world::loadWorld(world::resolveWorldPath(options.world));
  const planning::DoorSet open = planning::DoorSet::allOpen(world.doors.size());
  const std::vector<QueryPoint> points = queryPoints(world);

  auto t0 = Clock::now();
  planning::MotionPlannerConfig config;
  config.cache = false;
  planning::MotionPlanner planner(world, options.seed, config);
  const double build_ms = msSince(t0);
  t0 = Clock::now();
  const reference::TangentGraph exact(planner.field(), planner.radius(), open);
  const double exact_build_ms = msSince(t0);

  // Pairs up to the scale: all of them at scale 1.
  const std::size_t max_pairs =
      static_cast<std::size_t>(std::max(4.0, options.scale * points.size() * points.size()));
  const PairStats st = measurePairs(planner, exact, points, open, max_pairs);

  // The grid baseline on the longest pair.
  const QueryPoint &from = points[st.longest_i], &to = points[st.longest_j];
  t0 = Clock::now();
  const double grid_length = gridDijkstra(world, from.pose.position, to.pose.position, planner.radius());
  const double grid_ms = msSince(t0);
  t0 = Clock::now();
  const planning::MotionPath ours = planner.plan(from.pose.position, to.pose.position, open);
  const double ours_ms = msSince(t0);
  const NavRuns runs = timeNavigation(world, planner, from.pose, to.pose, open, options.seed);

  nlohmann::json f;
  f["world"] = world.name;
  f["points"] = points.size();
  f["pairs"] = st.ratios.size() + st.failures;
  f["failures"] = st.failures;
  f["ratio_max"] = st.worst;
  f["ratio_median"] = median(st.ratios);
  f["worst_pair"] = st.worst_pair;
  f["query_ms_median"] = median(st.query_ms);
  f["query_ms_max"] = st.query_ms.empty() ? 0.0 : *std::max_element(st.query_ms.begin(), st.query_ms.end());
  f["roadmap_build_ms"] = build_ms;
  f["milestones"] = planner.milestones();
  f["roadmap_edges"] = planner.roadmapEdges();
  f["exact_graph_build_ms"] = exact_build_ms;
  f["baseline"] = {{"name", "grid Dijkstra, 5 cm, 8-connected"},
                   {"pair", from.name + " -> " + to.name},
                   {"optimum_m", st.longest},
                   {"grid_ratio", grid_length / st.longest},
                   {"grid_ms", grid_ms},
                   {"ours_ratio", ours.length / st.longest},
                   {"ours_ms", ours_ms},
                   {"speedup", grid_ms / std::max(ours_ms, 1e-6)}};
  f["navigation"] = {{"outcome", planning::toString(runs.nav.outcome)},
                     {"sim_s", runs.nav.sim_time},
                     {"wall_s", runs.wall_s},
                     {"distance_m", runs.nav.distance_driven},
                     {"contact_s", runs.nav.contact_time},
                     {"path_m", runs.nav.path_length}};
  f["rtf"] = median(runs.rtfs);
  f["rtf_runs"] = runs.rtfs;
  f["rtf_bare_physics"] = median(runs.bare_rtfs);
  f["rtf_bare_physics_runs"] = runs.bare_rtfs;
  f["rtf_over_bare_physics"] = median(runs.rtfs) / std::max(median(runs.bare_rtfs), 1e-9);
  f["bare_physics_same_drive"] = runs.same_drive;
  f["targets"] = {{"ratio_max", 1.02},
                  {"ratio_median", 1.01},
                  {"query_ms_median", 10.0},
                  {"rtf", 3000.0},
                  {"rtf_over_bare_physics", 0.85}};
  return f;
}

}  // namespace tmprl::cli
