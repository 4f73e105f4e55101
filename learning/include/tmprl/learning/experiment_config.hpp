#pragma once
// An experiment's config: the world, the agents, the runs, the episodes, a base seed, the tasks
// and an optional schedule of tasks within a run, the learning and execution parameters. YAML
// (see experiments/smoke.yaml and docs/experiments.md), read strictly: unknown keys and bad
// values are file:line:col errors, and the tasks are checked against the world.

#include <cstdint>
#include <string>
#include <vector>

#include "tmprl/learning/agent.hpp"
#include "tmprl/learning/executor.hpp"
#include "tmprl/world/clock.hpp"
#include "tmprl/world/diagnostics.hpp"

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
  int episodes = 10;  ///< per run, when there is no schedule
  std::uint64_t seed = 1;
  std::vector<TaskSpec> tasks;
  std::vector<ScheduleItem> schedule;  ///< empty: the first task for `episodes` episodes
  AgentParams agent;
  ExecutionParams execution;
  std::string planner = "native";  ///< task planner backend: native or clingo
  /// When every episode starts, seconds since midnight (`time_of_day: "HH:MM"`, default 09:00).
  double start_of_day = world::kDefaultStartOfDay;

  /// The schedule actually run (the explicit one, or the single-task default).
  std::vector<ScheduleItem> effectiveSchedule() const;
  int episodesPerRun() const;
  /// Jobs are agent x run, numbered agent-major in config order: the unit of threads and shards.
  int jobs() const { return static_cast<int>(agents.size()) * runs; }
  /// "job0003-tmp-rl-run001": the name of a job's part files and trajectories.
  std::string jobName(int job) const;
};

/// Loads and checks a config; throws world::LoadError with file:line:col diagnostics (the
/// world's landmarks and regions are checked too).
ExperimentConfig loadExperimentConfig(const std::string& path);
ExperimentConfig parseExperimentConfig(const std::string& text, const std::string& file_name);

}  // namespace tmprl::learning
