// bench sim: the real-time factor of headless stepping with the robot driving, 100 Hz
// physics, a 360-ray lidar at 10 Hz and every door of the world (half of them swinging open
// and shut again every 30 s; its commands replayed with the doors as written and with vanishing
// doors, for comparison, interleaved);
// µs per lidar scan against a naive loop of Bullet rayTest calls, and µs per physics step. Wall-clock time is
// read here only, never in the simulation.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "bench/bench.hpp"
#include "tmprl/seeds.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::cli {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// A lidar-reactive wander: full speed ahead, turning away when something is close in front.
void wanderStep(sim::World& world) {
  const world::LidarScan& scan = world.scan();
  const double vmax = world.spec().robot.maxLinearSpeed();
  if (scan.ranges.empty()) {
    world.command(vmax, 0.0);
    return;
  }
  double front = scan.range_max, left = 0.0, right = 0.0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a = world::wrapAngle(scan.angleOf(static_cast<int>(i)));
    const double r = scan.ranges[i];
    if (std::abs(a) < 0.5)
      front = std::min(front, r);
    else if (a > 0 && a < 1.6)
      left += r;
    else if (a < 0 && a > -1.6)
      right += r;
  }
  const double clearance = world.spec().robot.footprint_radius + 0.6;
  if (front < clearance)
    world.command(0.0, left > right ? 1.5 : -1.5);
  else
    world.command(vmax, 0.3 * std::sin(0.2 * world.time()));
}

struct DriveResult {
  double rtf;
  double sim_seconds;
  double distance;
  int contacts;                      // steps that ended in contact
  std::vector<sim::Twist> commands;  // the controller's, one per control tick
};

// A drive of `sim_seconds`: the lidar-reactive wander, or, given `replay`, the commands of an
// earlier drive at the same ticks (the same drive in another world, such as one whose doors
// vanish).
DriveResult drive(const world::WorldSpec& spec, std::uint64_t seed, sim::LidarBackend backend,
                  double sim_seconds, const std::vector<sim::Twist>* replay = nullptr) {
  sim::WorldConfig cfg;
  cfg.lidar_backend = backend;
  sim::World world(spec, seed, cfg);
  // Open half of the doors at once so the robot can wander through them; the rest stay shut.
  // Every kCycle seconds those doors are shut and asked open again, so hinged leaves swing.
  constexpr double kCycle = 30.0;
  for (int d = 0; d < static_cast<int>(spec.doors.size()); d += 2) world.requestOpen(d);
  const std::int64_t steps = std::llround(sim_seconds / world.dt());
  const std::int64_t cycle = std::llround(kCycle / world.dt());
  DriveResult r{0, 0, 0, 0, {}};
  r.commands.reserve(static_cast<std::size_t>(steps / 10 + 1));
  world::Vec2 last = world.robotPose().position;
  const auto t0 = Clock::now();
  for (std::int64_t i = 0; i < steps; ++i) {
    if (i % 10 == 0) {  // the controller at 10 Hz, on the latest scan
      if (replay)
        world.command((*replay)[static_cast<std::size_t>(i / 10)].v,
                      (*replay)[static_cast<std::size_t>(i / 10)].omega);
      else
        wanderStep(world);
      r.commands.push_back(world.base().commanded());
    }
    if (i > 0 && i % cycle == 0)
      for (int d = 0; d < static_cast<int>(spec.doors.size()); d += 2) {
        world.closeDoor(d);
        world.requestOpen(d);
      }
    world.step();
  }
  const double wall = secondsSince(t0);
  r.sim_seconds = world.time();
  r.rtf = r.sim_seconds / wall;
  r.distance = (world.robotPose().position - last).norm();
  return r;
}

// The same drive (the same commands at the same ticks) with every door vanishing as it opens
// (the first door model): what hinged leaves cost. The first drive's commands are replayed in
// the world as written and in the one whose doors vanish, three times each, interleaved, so that
// both meet the same machine and neither pays for the wander's own reading of the scans; the
// ratio is of the medians. The wander itself is timed too, three drives, for `rtf`.
struct DoorModels {
  int hinged = 0;                                   // doors with a leaf in the world as written
  std::vector<double> wander_rtfs;                  // the lidar-reactive drive, hinged doors
  std::vector<double> hinged_rtfs, vanishing_rtfs;  // its commands replayed
  bool same_commands = true;  // every replay was given the first drive's commands, and gave them
};

DoorModels compareDoorModels(const world::WorldSpec& spec, std::uint64_t seed, double sim_seconds,
                             const DriveResult& first) {
  DoorModels out;
  world::WorldSpec vanishing = spec;
  for (auto& d : vanishing.doors) {
    out.hinged += d.model == world::DoorModel::Hinge ? 1 : 0;
    d.model = world::DoorModel::Vanish;
  }
  auto same = [&](const DriveResult& r) {
    auto eq = [](const sim::Twist& a, const sim::Twist& b) { return a.v == b.v && a.omega == b.omega; };
    return r.commands.size() == first.commands.size() &&
           std::equal(r.commands.begin(), r.commands.end(), first.commands.begin(), eq);
  };
  out.wander_rtfs.push_back(first.rtf);
  for (int round = 0; round < 3; ++round) {
    const DriveResult h = drive(spec, seed, sim::LidarBackend::PlanarCaster, sim_seconds, &first.commands);
    const DriveResult v =
        drive(vanishing, seed, sim::LidarBackend::PlanarCaster, sim_seconds, &first.commands);
    out.hinged_rtfs.push_back(h.rtf);
    out.vanishing_rtfs.push_back(v.rtf);
    out.same_commands = out.same_commands && same(h) && same(v);
    if (round < 2)
      out.wander_rtfs.push_back(drive(spec, seed, sim::LidarBackend::PlanarCaster, sim_seconds).rtf);
  }
  return out;
}

}  // namespace

nlohmann::json benchSim(const BenchOptions& options) {
  const world::WorldSpec spec =
      world::loadWorld(world::resolveWorldPath(options.world.empty() ? "office" : options.world));
  const double scale = options.scale;

  // 1. Real-time factor, robot driving, lidar on: ours and the naive rayTest lidar.
  const DriveResult ours = drive(spec, options.seed, sim::LidarBackend::PlanarCaster, 600.0 * scale);
  const DriveResult naive = drive(spec, options.seed, sim::LidarBackend::BulletRayTest, 60.0 * scale);
  const DoorModels doors = compareDoorModels(spec, options.seed, 600.0 * scale, ours);
  const double hinged_rtf = median(doors.wander_rtfs);
  const double replayed_rtf = median(doors.hinged_rtfs), vanishing_rtf = median(doors.vanishing_rtfs);

  // 2. µs per physics step, lidar off, driving in circles.
  double step_us;
  {
    sim::WorldConfig cfg;
    cfg.lidar_enabled = false;
    sim::World world(spec, options.seed, cfg);
    world.command(0.5, 0.5);
    const std::int64_t steps = std::max<std::int64_t>(100, std::llround(50000 * scale));
    const auto t0 = Clock::now();
    for (std::int64_t i = 0; i < steps; ++i) world.step();
    step_us = 1e6 * secondsSince(t0) / static_cast<double>(steps);
  }

  // 3. µs per scan at random free poses, planar caster against Bullet rayTest at the same poses.
  sim::World world(spec, options.seed, {});
  Rng rng = seeds::bench(options.seed, "poses");
  std::vector<world::Pose2> poses;
  auto [lo, hi] = spec.bounds();
  const int n_poses = std::max(20, static_cast<int>(std::lround(2000 * scale)));
  while (static_cast<int>(poses.size()) < n_poses) {
    const world::Vec2 p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
    if (spec.regionAt(p) >= 0) poses.push_back({p, rng.uniform(-world::kPi, world::kPi)});
  }
  std::vector<world::LidarScan> scans;
  scans.reserve(poses.size());
  auto t0 = Clock::now();
  for (const auto& p : poses) scans.push_back(world.scanFrom(p));
  const double planar_us = 1e6 * secondsSince(t0) / poses.size();

  const world::LidarSpec& lidar = spec.robot.lidar;
  const int naive_poses = std::max(5, n_poses / 10);
  std::vector<double> diffs;
  diffs.reserve(static_cast<std::size_t>(naive_poses) * lidar.rays);
  t0 = Clock::now();
  for (int k = 0; k < naive_poses; ++k) {
    const world::LidarScan& s = scans[k];
    for (int i = 0; i < lidar.rays; ++i) {
      const double r = world.bulletRayRange(s.pose.position, s.pose.yaw + s.angleOf(i), lidar.range_max);
      diffs.push_back(std::abs(r - s.ranges[i]));
    }
  }
  const double naive_us = 1e6 * secondsSince(t0) / naive_poses;
  // Bullet's rayTest on convex shapes (a subsimplex convex cast) is itself approximate to about
  // a centimetre across the surface, which grows along grazing rays; so report how close the
  // two are, not the worst grazing ray.
  std::sort(diffs.begin(), diffs.end());
  const double within_1cm =
      static_cast<double>(std::lower_bound(diffs.begin(), diffs.end(), 0.01) - diffs.begin()) / diffs.size();

  return {
      {"world", spec.name},
      {"doors", spec.doors.size()},
      {"physics_hz", 1.0 / world.dt()},
      {"lidar_rays", lidar.rays},
      {"lidar_hz", lidar.rate_hz},
      {"rtf", hinged_rtf},
      {"rtf_naive_raytest", naive.rtf},
      {"rtf_speedup_vs_naive", hinged_rtf / naive.rtf},
      {"rtf_target", 1500.0},
      {"rtf_vs_target", hinged_rtf / 1500.0},
      {"hinged_doors", doors.hinged},
      {"rtf_hinged_target", 2000.0},
      {"rtf_vs_hinged_target", hinged_rtf / 2000.0},
      {"rtf_runs", doors.wander_rtfs},
      {"rtf_hinged_doors", replayed_rtf},
      {"rtf_hinged_doors_runs", doors.hinged_rtfs},
      {"rtf_vanishing_doors", vanishing_rtf},
      {"rtf_vanishing_doors_runs", doors.vanishing_rtfs},
      {"rtf_hinged_over_vanishing", replayed_rtf / vanishing_rtf},
      {"rtf_hinged_over_vanishing_target", 0.85},
      {"vanishing_same_commands", doors.same_commands},
      {"sim_seconds", ours.sim_seconds},
      {"step_us", step_us},
      {"lidar_us_per_scan", planar_us},
      {"lidar_naive_us_per_scan", naive_us},
      {"lidar_speedup", naive_us / planar_us},
      {"lidar_vs_raytest_median_abs_diff_m", diffs[diffs.size() / 2]},
      {"lidar_vs_raytest_within_1cm", within_1cm},
      {"scans_compared", naive_poses},
  };
}

}  // namespace tmprl::cli
