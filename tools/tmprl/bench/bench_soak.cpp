// bench soak: a long experiment in one process, with its resident memory sampled as it runs.
// 3 agents x 85 runs x 40 episodes (10 200 episodes; the paper's shape of run) on the
// slow-door world, one thread; the resident set size is read from /proc/self/statm ten times
// a second. Growth is measured from
// the end of the warm-up (the first 10% of the wall time) to the end: `rss_growth` is
// (max after warm-up - RSS at warm-up) / RSS at warm-up, against a bound of 5%.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "bench/bench.hpp"
#include "tmprl/learning/experiment.hpp"

namespace tmprl::cli {
namespace {

double rssMiB() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

}  // namespace

nlohmann::json benchSoak(const BenchOptions& options) {
  namespace fs = std::filesystem;
  using Clock = BenchClock;
  const int runs = std::max(2, static_cast<int>(std::lround(85 * options.scale)));
  const int episodes = 40;
  const std::string world = options.world.empty() ? "slow_door" : options.world;
  const auto config =
      learning::parseExperimentConfig(slowDoorExperimentText(options, runs, episodes), "bench-soak.yaml");
  const fs::path out = fs::temp_directory_path() / ("tmprl-bench-soak-" + std::to_string(::getpid()));

  std::vector<std::pair<double, double>> samples;  // (wall s, RSS MiB)
  std::atomic<bool> done{false};
  const auto t0 = Clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  std::thread sampler([&] {
    while (!done.load()) {
      samples.push_back({seconds(), rssMiB()});
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  learning::RunOptions o;
  o.out_dir = out.string();
  o.threads = 1;
  o.progress = false;
  const learning::ExperimentReport r = learning::runExperiment(config, o);
  done = true;
  sampler.join();
  samples.push_back({seconds(), rssMiB()});
  std::error_code ec;
  fs::remove_all(out, ec);

  const double warm_t = 0.1 * samples.back().first;
  double at_warm = samples.front().second, max_after = 0.0, min_after = 1e300;
  for (const auto& [t, rss] : samples) {
    if (t <= warm_t)
      at_warm = rss;
    else {
      max_after = std::max(max_after, rss);
      min_after = std::min(min_after, rss);
    }
  }
  nlohmann::json curve = nlohmann::json::array();
  const std::size_t stride = std::max<std::size_t>(1, samples.size() / 20);
  for (std::size_t i = 0; i < samples.size(); i += stride)
    curve.push_back({samples[i].first, samples[i].second});
  nlohmann::json f;
  f["world"] = world;
  f["episodes"] = r.episodes;
  f["runs_per_agent"] = runs;
  f["episodes_per_run"] = episodes;
  f["wall_s"] = r.wall_seconds;
  f["episodes_per_s"] = r.episodes / std::max(r.wall_seconds, 1e-9);
  f["rss_mib_at_warmup"] = at_warm;
  f["rss_mib_max_after_warmup"] = max_after;
  f["rss_mib_min_after_warmup"] = min_after;
  f["rss_mib_end"] = samples.back().second;
  f["rss_growth"] = (max_after - at_warm) / std::max(at_warm, 1e-9);
  f["rss_curve_s_mib"] = curve;
  f["targets"] = {{"episodes", 10000}, {"rss_growth", 0.05}};
  return f;
}

}  // namespace tmprl::cli
