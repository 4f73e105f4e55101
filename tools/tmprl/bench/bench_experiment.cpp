// bench experiment: wall time and episodes per second of an experiment of 3 agents x 10 runs x
// 40 episodes on the slow-door test world, with one thread and with two, and the speed-up. The
// two runs must write the same episodes.csv (`identical`).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/bench.hpp"
#include "tmprl/learning/experiment.hpp"

namespace tmprl::cli {

std::string slowDoorExperimentText(const BenchOptions& options, int runs, int episodes) {
  std::ostringstream text;
  text << "world: " << (options.world.empty() ? "slow_door" : options.world)
       << "\nagents: [tmp, tp-rl, tmp-rl]\nruns: " << runs << "\nepisodes: " << episodes
       << "\nseed: " << options.seed << "\ntasks:\n  - {from: west_end, to: room_b}\n";
  return text.str();
}

nlohmann::json benchExperiment(const BenchOptions& options) {
  namespace fs = std::filesystem;
  const int runs = std::max(1, static_cast<int>(std::lround(10 * options.scale)));
  const int episodes = std::max(2, static_cast<int>(std::lround(40 * options.scale)));
  const std::string world = options.world.empty() ? "slow_door" : options.world;
  const auto config = learning::parseExperimentConfig(slowDoorExperimentText(options, runs, episodes),
                                                      "bench-experiment.yaml");

  const fs::path root = fs::temp_directory_path() / ("tmprl-bench-experiment-" + std::to_string(::getpid()));
  nlohmann::json f;
  std::string csv[2];
  double rate[2] = {0, 0};
  for (int threads = 1; threads <= 2; ++threads) {
    learning::RunOptions o;
    o.out_dir = (root / std::to_string(threads)).string();
    o.threads = threads;
    o.progress = false;
    const learning::ExperimentReport r = learning::runExperiment(config, o);
    rate[threads - 1] = r.episodes / std::max(r.wall_seconds, 1e-9);
    f[threads == 1 ? "wall_s_1thread" : "wall_s_2threads"] = r.wall_seconds;
    f[threads == 1 ? "episodes_per_s_1thread" : "episodes_per_s_2threads"] = rate[threads - 1];
    std::ifstream in(fs::path(o.out_dir) / "episodes.csv", std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    csv[threads - 1] = ss.str();
  }
  std::error_code ec;
  fs::remove_all(root, ec);
  f["world"] = world;
  f["agents"] = 3;
  f["runs"] = runs;
  f["episodes_per_run"] = episodes;
  f["episodes"] = 3 * runs * episodes;
  f["speedup"] = rate[1] / std::max(rate[0], 1e-9);
  f["identical"] = csv[0] == csv[1];
  return f;
}

}  // namespace tmprl::cli
