// bench realmap: BWI's real 3NE floor (worlds/bwi-3ne.yaml, static geometry from a ROS
// map_server map). How long the map and its annotations take to load into a world, how many
// boxes the occupancy merge makes, what a lidar scan costs against Bullet's own ray tests, and
// the real-time factor of a navigation across the floor with the lidar and controller running.
#include <algorithm>
#include <chrono>

#include "bench/bench.hpp"
#include "commands.hpp"
#include "tmprl/planning/navigator.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/ros_map.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::cli {
namespace {

using Clock = BenchClock;

}  // namespace

std::pair<world::Pose2, std::string> farthestApproach(const world::WorldSpec& spec) {
  world::Pose2 goal = spec.start;
  std::string name;
  for (const auto& d : spec.doors)
    for (int k = 0; k < 2; ++k)
      if ((d.approach[k].position - spec.start.position).norm() >
          (goal.position - spec.start.position).norm()) {
        goal = d.approach[k];
        name = d.name + "@" + spec.regions[d.regions[k]].name;
      }
  return {goal, name};
}

std::vector<double> navigationRtfs(const world::WorldSpec& spec, planning::MotionPlanner& planner,
                                   const world::Pose2& goal, int runs, std::uint64_t seed,
                                   planning::NavResult& last, double& last_wall_s) {
  std::vector<double> rtfs;
  for (int run = 0; run < runs; ++run) {
    sim::World world(spec, seed);
    world.stepFor(world.requestAllOpen() - world.time() + world.dt());
    world.teleportRobot(spec.start);
    planning::Navigator navigator(world, planner);
    planning::NavGoal g;
    g.pose = goal;
    const auto t0 = BenchClock::now();
    last = navigator.navigate(g);
    last_wall_s = msSince(t0) / 1e3;
    rtfs.push_back(last.sim_time / std::max(last_wall_s, 1e-9));
  }
  return rtfs;
}

nlohmann::json benchRealmap(const BenchOptions& options) {
  const auto path = world::resolveWorldPath(options.world.empty() ? "bwi-3ne" : options.world);
  // Loading: the whole world (map, merge, annotations, validation), and the map alone.
  std::vector<double> load_ms, map_ms;
  world::WorldSpec spec;
  for (int i = 0; i < 5; ++i) {
    auto t0 = Clock::now();
    spec = world::loadWorld(path);
    load_ms.push_back(msSince(t0));
  }
  if (spec.map_file.empty()) throw ExitError(2, "bench realmap: world '" + path.string() + "' has no map:");
  std::size_t boxes = 0;
  for (int i = 0; i < 5; ++i) {
    auto t0 = Clock::now();
    const world::OccupancyMap m = world::loadOccupancyMap(spec.map_file);
    boxes = world::mergeBlockedCells(m).size();
    map_ms.push_back(msSince(t0));
  }

  // The longest drive: from the start to the door approach pose farthest from it, every door open.
  const auto [goal_pose, goal_name] = farthestApproach(spec);
  planning::MotionPlanner planner(spec, options.seed);
  planning::NavResult nav;
  double wall_s = 0.0;
  const std::vector<double> rtfs = navigationRtfs(
      spec, planner, goal_pose, std::max(1, static_cast<int>(3 * options.scale)), options.seed, nav, wall_s);

  // One scan: the planar caster against Bullet's rayTest, ray by ray, at the start.
  sim::World world(spec, options.seed);
  const int scans = std::max(1, static_cast<int>(200 * options.scale));
  auto t0 = Clock::now();
  for (int i = 0; i < scans; ++i) world.scanFrom(spec.start);
  const double scan_us = 1e3 * msSince(t0) / scans;
  const auto& lidar = spec.robot.lidar;
  t0 = Clock::now();
  const int bullet_scans = std::max(1, scans / 10);
  for (int i = 0; i < bullet_scans; ++i) {
    const world::LidarScan s = world.scanFrom(spec.start);
    for (int r = 0; r < lidar.rays; ++r)
      world.bulletRayRange(spec.start.position, spec.start.yaw + s.angleOf(r), lidar.range_max);
  }
  const double bullet_scan_us = 1e3 * msSince(t0) / bullet_scans - scan_us;

  nlohmann::json f;
  f["world"] = spec.name;
  f["map"] = spec.map_file;
  f["boxes"] = boxes;
  f["walls"] = spec.walls.size();
  f["regions"] = spec.regions.size();
  f["doors"] = spec.doors.size();
  f["load_ms"] = median(load_ms);
  f["load_ms_runs"] = load_ms;
  f["map_and_merge_ms"] = median(map_ms);
  f["scan_us"] = scan_us;
  f["bullet_scan_us"] = bullet_scan_us;
  f["scan_speedup_vs_bullet"] = bullet_scan_us / std::max(scan_us, 1e-9);
  f["navigation"] = {{"goal", goal_name},         {"outcome", planning::toString(nav.outcome)},
                     {"sim_s", nav.sim_time},     {"wall_s", wall_s},
                     {"path_m", nav.path_length}, {"contact_s", nav.contact_time},
                     {"lidar_hz", lidar.rate_hz}, {"lidar_rays", lidar.rays}};
  f["rtf"] = median(rtfs);
  f["rtf_runs"] = rtfs;
  f["rtf_over_target"] = median(rtfs) / 1000.0;
  f["targets"] = {{"rtf", 1000.0}};
  return f;
}

}  // namespace tmprl::cli
