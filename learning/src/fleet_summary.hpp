#pragma once
// What a fleet's deployment measures (docs/fleet.md, "Measures"), for summary.json: per agent,
// over each run's days, the makespan, the sum of task times, the seconds lost to other robots,
// the synergies and the touches between robots by who drove into whom (private to
// tmprl::learning; the report adds the regret and the adaptation lag, which need the oracle).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fleet_days.hpp"
#include "tmprl/learning/experiment_config.hpp"
#include "tmprl/learning/results.hpp"

namespace tmprl::learning {

/// A row of fleet.csv, as toCsv(FleetEpisodeRow) wrote it; throws std::runtime_error if malformed.
FleetEpisodeRow parseFleetCsv(const std::string& line);

/// summary.json's "fleet": per agent, each figure the mean over (run, day) pairs.
nlohmann::json fleetSummaryJson(const ExperimentConfig& config, const std::vector<EpisodeRow>& episodes,
                                const std::vector<FleetEpisodeRow>& fleet);

}  // namespace tmprl::learning
