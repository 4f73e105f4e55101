#pragma once
// Summary statistics of an experiment, from its episode rows alone (no physics): per agent and
// episode the reward's mean and standard deviation over runs, the success rate and the plans
// used; per agent and task segment, when the runs converged. summary.json is their JSON form.
//
// Convergence of one run on one task segment: the first episode from which the executed plan
// never changes again within the segment, provided that holds for at least the segment's last
// min(3, length) episodes; otherwise the run has not converged.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tmprl/learning/experiment_config.hpp"
#include "tmprl/learning/results.hpp"

namespace tmprl::learning {

/// One episode index of one agent, over its runs.
struct EpisodeStats {
  int episode = 0;
  std::string task;
  std::size_t runs = 0;
  double reward_mean = 0.0;
  double reward_sd = 0.0;  ///< sample standard deviation; 0 for one run
  double sim_time_mean = 0.0;
  double success_rate = 0.0;
  std::map<std::string, int> plans;  ///< runs per executed plan
};

/// One task segment of the schedule, for one agent.
struct SegmentStats {
  std::string task;
  int first_episode = 0;
  int episodes = 0;
  int runs = 0;
  int runs_converged = 0;
  std::optional<double> convergence_mean;  ///< over the converged runs
  std::optional<double> convergence_median;
};

struct AgentSummary {
  std::string agent;
  std::vector<EpisodeStats> episodes;  ///< by episode index
  std::vector<SegmentStats> segments;  ///< in schedule order
};

struct ExperimentSummary {
  std::vector<AgentSummary> agents;  ///< in config order
};

/// The episode from which `plans` (one run's executed plans over a segment that starts at
/// `first_episode`) never change again, if they hold for the last min(3, length) of them.
std::optional<int> convergence(const std::vector<std::string>& plans, int first_episode);

ExperimentSummary summarize(const ExperimentConfig& config, const std::vector<EpisodeRow>& rows);

/// summary.json: the summary with the config's world, runs, seed and learning parameters, and
/// the build that wrote it (build_info.hpp).
std::string summaryJson(const ExperimentConfig& config, const ExperimentSummary& summary);

}  // namespace tmprl::learning
