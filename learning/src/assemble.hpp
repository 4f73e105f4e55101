#pragma once
// The experiment's result files from its finished jobs' part files (private to tmprl::learning;
// used by the runner and by merge).

#include <filesystem>

#include "tmprl/learning/experiment_config.hpp"

namespace tmprl::learning {

/// Writes OUT/episodes.csv, actions.csv and summary.json from the finished jobs in PARTS, in job
/// order, each file atomically. Streamed line by line: memory stays flat however long the
/// experiment (bench soak), but for the summary's own rows.
void assembleResults(const ExperimentConfig& config, const std::filesystem::path& parts,
                     const std::filesystem::path& out);

}  // namespace tmprl::learning
