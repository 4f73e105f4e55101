#include "tmprl/seeds.hpp"

#include "splitmix.hpp"

namespace tmprl::seeds {
namespace {

// Episode e of run r draws its world from index r * kRunStride + e (docs/experiments.md).
constexpr std::uint64_t kRunStride = 1000000u;

}  // namespace

std::uint64_t derive(std::uint64_t seed, std::string_view name) {
  std::uint64_t h = 0xCBF29CE484222325ull;  // FNV-1a offset basis
  for (unsigned char c : name) {
    h ^= c;
    h *= 0x100000001B3ull;
  }
  std::uint64_t state = seed ^ h;
  return detail::splitmix64(state);
}

std::uint64_t derive(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t state = seed ^ (index * 0xD1B54A32D192ED03ull + 0x8CB92BA72F3D8DD7ull);
  return detail::splitmix64(state);
}

Rng doors(std::uint64_t world_seed) {
  return Rng(derive(world_seed, "doors"));
}
std::uint64_t lidar(std::uint64_t world_seed, int robot) {
  const std::uint64_t first = derive(world_seed, "lidar");
  return robot == 0 ? first : derive(first, static_cast<std::uint64_t>(robot));
}
Rng lidarScan(std::uint64_t lidar_seed, std::uint64_t scan) {
  return Rng(derive(lidar_seed, scan));
}
Rng people(std::uint64_t world_seed) {
  return Rng(derive(world_seed, "people"));
}

std::uint64_t roadmap(std::uint64_t planner_seed) {
  return derive(planner_seed, "motion_planner");
}

std::uint64_t episode(std::uint64_t experiment_seed, int run, int episode) {
  return derive(derive(experiment_seed, "episode"),
                static_cast<std::uint64_t>(run) * kRunStride + static_cast<std::uint64_t>(episode));
}
std::uint64_t motion(std::uint64_t experiment_seed) {
  return derive(experiment_seed, "motion");
}
std::uint64_t exploration(std::uint64_t experiment_seed, const std::string& agent, int run) {
  return derive(experiment_seed, "explore/" + agent + "/" + std::to_string(run));
}
std::uint64_t deploymentTasks(std::uint64_t experiment_seed, int run) {
  return derive(experiment_seed, "deployment/" + std::to_string(run));
}
std::uint64_t fleetDay(std::uint64_t experiment_seed, int run, int day) {
  return derive(experiment_seed, "fleet-day/" + std::to_string(run) + "/" + std::to_string(day));
}
std::uint64_t oracle(std::uint64_t experiment_seed, const std::string& task, int window) {
  return derive(experiment_seed, "oracle/" + task + "/" + std::to_string(window));
}
std::uint64_t oracle(std::uint64_t experiment_seed, const std::string& task, int day, int window) {
  return derive(experiment_seed,
                "oracle/" + task + "/day" + std::to_string(day) + "/" + std::to_string(window));
}
std::uint64_t table2(std::uint64_t measure_seed, int execution) {
  return derive(derive(measure_seed, "table2"), static_cast<std::uint64_t>(execution));
}

std::uint64_t navEpisode(std::uint64_t env_seed, std::uint64_t episode) {
  return derive(derive(env_seed, "nav-episode"), episode);
}
Rng navScenario(std::uint64_t episode_seed) {
  return Rng(derive(episode_seed, "nav-scenario"));
}

Rng bench(std::uint64_t seed, std::string_view name) {
  return Rng(derive(seed, "bench-" + std::string(name)));
}

}  // namespace tmprl::seeds
