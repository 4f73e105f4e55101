#pragma once
// The experiment runner: agents x runs x episodes, seeded, threaded and sharded.
//
// A config (experiment_config.hpp) names the world, the agents, the runs, the episodes and the
// tasks. One *job* is one agent's one run; jobs are handed to threads in order, and a shard
// I/N runs jobs I, I + N, ... Every random draw of a job comes from the config's seed, the
// agent and the run (job.hpp), so results do not depend on threads, shards or the order jobs
// finish in.
//
// Files in the output folder (docs/experiments.md has every column):
//   episodes.csv   one EpisodeRow per episode (results.hpp), in job order
//   actions.csv    one ActionRow per executed action
//   summary.json   the summary statistics (summary.hpp)
//   config.yaml    a copy of the config
//   timing.json    wall-clock figures (never in the files above)
//   parts/         one episodes and one actions file per job, appended and flushed per episode,
//                  and a .done marker per finished job (what --resume and merge read)
//   trajectories/  the drive (t,x,y,yaw) of each plan's first execution in a job, and of each
//                  job's last episode; the program draws its pictures from these
//
//   const ExperimentConfig config = loadExperimentConfig("experiments/smoke.yaml");
//   RunOptions options;
//   options.out_dir = "results/smoke";
//   options.threads = 2;
//   runExperiment(config, options);

#include <atomic>
#include <cstdint>
#include <string>

#include "tmprl/learning/experiment_config.hpp"
#include "tmprl/learning/results.hpp"

namespace tmprl::learning {

struct RunOptions {
  std::string out_dir;
  int threads = 1;
  int shard = 0;  ///< this shard's index, 0 <= shard < shards
  int shards = 1;
  bool resume = false;
  bool progress = true;          ///< progress on stderr
  int stop_after_episodes = -1;  ///< for tests: stop (as if killed) after this many episodes
  /// When set (by a SIGINT or SIGTERM handler, say), every job stops before its next episode;
  /// what is finished stays on disk and --resume completes the rest.
  const std::atomic<bool>* stop = nullptr;
};

struct ExperimentReport {
  int jobs_run = 0;
  int jobs_skipped = 0;  ///< already done (resume)
  int episodes = 0;
  double wall_seconds = 0.0;
  int threads = 1;  ///< threads used
  bool interrupted = false;
};

ExperimentReport runExperiment(const ExperimentConfig& config, const RunOptions& options);

/// Where the trajectory of one episode is (or would be, had it been recorded).
/// `agent` is its name in the results ("tmp-rl", "tmp-rl-t4").
std::string trajectoryFile(const ExperimentConfig& config, const std::string& dir, const std::string& agent,
                           int run, int episode);
/// Where the recording of one episode is (or would be): recordings/ beside trajectories/.
std::string recordingFile(const ExperimentConfig& config, const std::string& dir, const std::string& agent,
                          int run, int episode);
/// The people file recorded beside a trajectory file (worlds with people only):
/// "…-ep0003.csv" -> "…-ep0003-people.csv".
std::string peopleFile(const std::string& trajectory_file);

}  // namespace tmprl::learning
