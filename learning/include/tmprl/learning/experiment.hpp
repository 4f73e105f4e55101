#pragma once
// The experiment runner: agents x runs x episodes, seeded, threaded and sharded.
//
// A config (YAML, see experiments/smoke.yaml and docs/experiments.md) names the world, the
// agents, the runs, the episodes, a base seed, the tasks and an optional schedule of tasks
// within a run, and the learning parameters. One *job* is one agent's one run; jobs are
// numbered agent-major in config order and are the unit of threads and shards.
//
// Seeds: episode e of run r uses deriveSeed(deriveSeed(seed, "episode"), r * 1e6 + e) for the
// world (the same door delays for every agent: common random numbers); the agent's exploration
// stream is derived from the seed, the agent and the run; the motion planner's roadmap from the
// seed alone. So results do not depend on threads, shards or the order jobs run in.
//
// Files in the output folder:
//   episodes.csv   agent,run,episode,task,seed,reward,sim_time,success,plan,n_actions,motion_length,...
//   actions.csv    one row per executed action with its outcome, reward and time
//   summary.json   per agent and episode: reward mean and standard deviation over runs,
//                  success rate, plan counts; per agent and task segment: convergence
//   config.yaml    a copy of the config
//   timing.json    wall-clock figures (never in the files above)
//   parts/         one episodes and one actions file per job, appended and flushed per episode,
//                  and a .done marker per finished job (what --resume and merge read)
//   trajectories/  the drive (t,x,y,yaw) of each plan's first execution in a job, and of each
//                  job's last episode
//   images/        maps drawn from those (renderExperimentImages)

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "tmprl/learning/agent.hpp"
#include "tmprl/learning/executor.hpp"
#include "tmprl/world/diagnostics.hpp"
#include "tmprl/render/renderer.hpp"

namespace tmprl::learning {

struct TaskSpec {
  std::string name;
  std::string from;  ///< landmark
  std::string to;    ///< region
  world::SourceLocation where;
};

struct ScheduleItem {
  std::string task;
  int episodes = 0;
  bool keep_values = true;  ///< keep what was learned when switching to this task
  world::SourceLocation where;
};

struct ExperimentConfig {
  std::string source_file;
  std::string source_text;  ///< copied to config.yaml
  std::string world;        ///< name or path (relative paths resolve against the config's folder)
  std::vector<AgentKind> agents{AgentKind::Tmp, AgentKind::TpRl, AgentKind::TmpRl};
  int runs = 1;
  int episodes = 10;        ///< per run, when there is no schedule
  std::uint64_t seed = 1;
  std::vector<TaskSpec> tasks;
  std::vector<ScheduleItem> schedule;  ///< empty: the first task for `episodes` episodes
  AgentParams agent;
  ExecutionParams execution;
  std::string planner = "native";  ///< task planner backend: native or clingo

  /// The schedule actually run (the explicit one, or the single-task default).
  std::vector<ScheduleItem> effectiveSchedule() const;
  int episodesPerRun() const;
  int jobs() const { return static_cast<int>(agents.size()) * runs; }
};

/// Loads and checks a config; throws world::LoadError with file:line:col diagnostics (the
/// world's landmarks and regions are checked too).
ExperimentConfig loadExperimentConfig(const std::string& path);
ExperimentConfig parseExperimentConfig(const std::string& text, const std::string& file_name);

struct RunOptions {
  std::string out_dir;
  int threads = 1;
  int shard = 0;   ///< this shard's index, 0 <= shard < shards
  int shards = 1;
  bool resume = false;
  bool progress = true;   ///< progress on stderr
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
  bool interrupted = false;
};

ExperimentReport runExperiment(const ExperimentConfig& config, const RunOptions& options);

/// Draws the experiment's maps into DIR/images/: per agent, the distinct plans its first run
/// executed (the first drive of each) and its first run's last episode; and a perspective
/// snapshot of the last agent's last episode. Returns the files written.
std::vector<std::string> renderExperimentImages(const ExperimentConfig& config, const std::string& dir);

/// The first recorded drive of each distinct plan an agent's run executed, labelled with how
/// the plan goes and how many episodes used it.
std::vector<render::Trajectory> planTrajectories(const ExperimentConfig& config, const std::string& dir, AgentKind agent, int run);
/// Where the trajectory of one episode is (or would be, had it been recorded).
std::string trajectoryFile(const ExperimentConfig& config, const std::string& dir, AgentKind agent, int run, int episode);

/// Joins shard folders into `out`: the same files one unsharded run writes. Refuses, with
/// std::runtime_error and before writing anything, when the folders hold different configs
/// (seed included) or when some job is finished in none of them.
void mergeShards(const std::vector<std::string>& dirs, const std::string& out);

}  // namespace tmprl::learning
