// bench wait: what a 60 s wait at a closed door costs when the world jumps over quiet time,
// against stepping every second of it at 100 Hz with the lidar at 10 Hz (docs/performance.md).
// The robot stands at a door's approach in the office (no people); the door opens after exactly
// 60 s; the wait advances as the executor's does, with quiet_jumps on and off, interleaved, and
// the two worlds are compared after it, bit for bit. Wall-clock time is read here only.
#include <cmath>
#include <cstring>
#include <limits>

#include "bench/bench.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::cli {
namespace {

constexpr double kWait = 60.0;

struct Wait {
  double wall_ms = 0.0;
  std::int64_t steps = 0, skipped = 0, scans = 0;
  std::vector<double> end;  // the world after the wait: pose, clock, the last scan
};

Wait waitAtDoor(const world::WorldSpec& spec, int door, std::uint64_t seed, bool jumps) {
  sim::WorldConfig config;
  config.quiet_jumps = jumps;
  sim::World world(spec, seed, config);
  world.teleportRobot(spec.doors[door].approach[0]);
  world.stepFor(1.0);  // standing, the lidar running
  world.requestOpen(door);
  const std::int64_t from = world.steps(), scans = world.scanCount();
  const auto t0 = BenchClock::now();
  while (!world.doorOpen(door)) world.advance(std::numeric_limits<std::int32_t>::max());
  Wait w;
  w.wall_ms = msSince(t0);
  w.steps = world.steps() - from;
  w.skipped = world.stepsSkipped();
  w.scans = world.scanCount() - scans;
  const world::Pose2 p = world.robotPose();
  w.end = {world.time(), p.position.x(), p.position.y(), p.yaw, world.scan().time};
  for (float r : world.scan().ranges) w.end.push_back(r);
  return w;
}

}  // namespace

nlohmann::json benchWait(const BenchOptions& options) {
  world::WorldSpec spec =
      world::loadWorld(world::resolveWorldPath(options.world.empty() ? "office" : options.world));
  const int door = 0;
  spec.doors[door].open_time = {};
  spec.doors[door].open_time.mean = kWait;
  spec.doors[door].open_time.stddev = 0.0;
  spec.doors[door].open_windows.clear();
  spec.doors[door].model = world::DoorModel::Vanish;  // the wait ends at the opening itself
  const int rounds = std::max(3, static_cast<int>(std::lround(9 * options.scale)));
  std::vector<double> stepped_ms, jumped_ms;
  Wait stepped, jumped;
  bool same = true;
  for (int r = 0; r < rounds; ++r) {  // interleaved, so that both meet the same machine
    stepped = waitAtDoor(spec, door, options.seed, false);
    jumped = waitAtDoor(spec, door, options.seed, true);
    stepped_ms.push_back(stepped.wall_ms);
    jumped_ms.push_back(jumped.wall_ms);
    same = same && stepped.end.size() == jumped.end.size() &&
           std::memcmp(stepped.end.data(), jumped.end.data(), stepped.end.size() * sizeof(double)) == 0 &&
           stepped.steps == jumped.steps && stepped.scans == jumped.scans;
  }
  const double s = median(stepped_ms), j = median(jumped_ms);
  return {
      {"world", spec.name},
      {"door", spec.doors[door].name},
      {"wait_s", kWait},
      {"steps", stepped.steps},
      {"scans", stepped.scans},
      {"steps_skipped", jumped.skipped},
      {"stepped_ms", s},
      {"jumped_ms", j},
      {"stepped_ms_runs", stepped_ms},
      {"jumped_ms_runs", jumped_ms},
      {"cost_ratio", j / s},
      {"cost_ratio_target", 0.02},
      {"same_world_after", same},
  };
}

}  // namespace tmprl::cli
