#pragma once
// Shared helpers of the learning tests: scratch folders, configs on the slow-door world
// (worlds/slow_door.yaml), and reading results back through the schema.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tmprl/learning/experiment.hpp"
#include "tmprl/learning/merge.hpp"
#include "tmprl/learning/results.hpp"

namespace tmprl::test {
namespace fs = std::filesystem;

inline const char* kRoomA =
    "approach(door_a) open_door(door_a) go_through(door_a) approach(door_ab) open_door(door_ab) "
    "go_through(door_ab)";
inline const char* kDoorB = "approach(door_b) open_door(door_b) go_through(door_b)";

inline std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fresh folder under the system's temporary one, removed when the test program ends.
inline fs::path scratch(const std::string& name) {
  static const fs::path root = [] {
    const fs::path r = fs::temp_directory_path() / ("tmprl-test-learning-" + std::to_string(::getpid()));
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(fs::temp_directory_path() / ("tmprl-test-learning-" + std::to_string(::getpid())), ec);
    });
    return r;
  }();
  const fs::path p = root / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

inline std::string configText(const std::string& world, int runs, int episodes, std::uint64_t seed,
                              const std::string& agents = "[tmp, tp-rl, tmp-rl]",
                              const std::string& extra = "") {
  std::ostringstream s;
  s << "world: " << world << "\nagents: " << agents << "\nruns: " << runs << "\nepisodes: " << episodes
    << "\nseed: " << seed << "\ntasks:\n  - {name: into_room_b, from: west_end, to: room_b}\n"
    << extra;
  return s.str();
}

// The config is refused, and the error holds `want` (e.g. "bad.yaml:3:8: error: ...").
inline void expectConfigError(const std::string& text, const std::string& want) {
  try {
    learning::parseExperimentConfig(text, "bad.yaml");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const world::LoadError& e) {
    EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
  }
}

inline std::vector<learning::EpisodeRow> readEpisodes(const fs::path& dir) {
  return learning::readEpisodeRows(dir / "episodes.csv");
}

inline learning::RunOptions quiet(const fs::path& out) {
  learning::RunOptions o;
  o.out_dir = out.string();
  o.progress = false;
  return o;
}

// The config run on two threads into `out`.
inline void runOnTwoThreads(const learning::ExperimentConfig& config, const fs::path& out) {
  learning::RunOptions o = quiet(out);
  o.threads = 2;
  learning::runExperiment(config, o);
}

// The config run into `out`, killed after `episodes` episodes (the run says it was interrupted),
// then resumed to its end.
inline void runKilledAndResumed(const learning::ExperimentConfig& config, const fs::path& out, int episodes) {
  learning::RunOptions killed = quiet(out);
  killed.stop_after_episodes = episodes;
  EXPECT_TRUE(learning::runExperiment(config, killed).interrupted);
  learning::RunOptions resume = quiet(out);
  resume.resume = true;
  EXPECT_FALSE(learning::runExperiment(config, resume).interrupted);
}

// The config run as shard 0 of 2 into s0 and shard 1 into s1, merged into `merged`.
inline void runInTwoShardsAndMerge(const learning::ExperimentConfig& config, const fs::path& s0,
                                   const fs::path& s1, const fs::path& merged) {
  learning::RunOptions a = quiet(s0), b = quiet(s1);
  a.shards = b.shards = 2;
  b.shard = 1;
  learning::runExperiment(config, a);
  learning::runExperiment(config, b);
  learning::mergeShards({s0.string(), s1.string()}, merged.string());
}

}  // namespace tmprl::test
