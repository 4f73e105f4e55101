#pragma once
// Benchmarks of `tmprl bench NAME`. Each returns one JSON object of figures; ratios are
// measured within the one run (ours against a baseline, or against the bound).

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "tmprl/planning/navigator.hpp"

namespace tmprl::cli {

struct BenchOptions {
  std::string world;   ///< world name or path; empty for the benchmark's default
  double scale = 1.0;  ///< multiplies the amount of work (smaller for smoke runs)
  std::uint64_t seed = 1;
  std::string dir;  ///< a folder of inputs (bench segmentation)
};

/// The machine the figures were taken on: host name, CPU model, core count.
nlohmann::json machineInfo();

using BenchClock = std::chrono::steady_clock;
/// Wall milliseconds since t0.
inline double msSince(BenchClock::time_point t0) {
  return 1e3 * std::chrono::duration<double>(BenchClock::now() - t0).count();
}
/// The median; 0 for none.
inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// The door approach pose farthest from the world's start, and its name "DOOR@REGION": the
/// longest drive of bench realmap and bench floor.
std::pair<world::Pose2, std::string> farthestApproach(const world::WorldSpec& spec);

/// `runs` drives from the world's start to `goal` with every door open, each in a fresh world:
/// their real-time factors; `last` and `last_wall_s` get the last drive's result and seconds.
std::vector<double> navigationRtfs(const world::WorldSpec& spec, planning::MotionPlanner& planner,
                                   const world::Pose2& goal, int runs, std::uint64_t seed,
                                   planning::NavResult& last, double& last_wall_s);

/// The three agents on the slow-door world (or options.world), from west_end into room_b: the
/// experiment that bench experiment and bench soak run, at their own sizes.
std::string slowDoorExperimentText(const BenchOptions& options, int runs, int episodes);

nlohmann::json benchSim(const BenchOptions& options);
nlohmann::json benchPlan(const BenchOptions& options);
nlohmann::json benchNav(const BenchOptions& options);
nlohmann::json benchExperiment(const BenchOptions& options);
nlohmann::json benchRender(const BenchOptions& options);
nlohmann::json benchRealmap(const BenchOptions& options);
nlohmann::json benchSoak(const BenchOptions& options);
nlohmann::json benchFleet(const BenchOptions& options);
nlohmann::json benchCrowd(const BenchOptions& options);
nlohmann::json benchFloor(const BenchOptions& options);
nlohmann::json benchReplay(const BenchOptions& options);
nlohmann::json benchSegmentation(const BenchOptions& options);
nlohmann::json benchWait(const BenchOptions& options);

}  // namespace tmprl::cli
