#pragma once
// Benchmarks of `tmprl bench NAME`. Each returns one JSON object of figures; ratios are
// measured within the one run (ours against a baseline, or against the bound).

#include <nlohmann/json.hpp>

#include <string>

namespace tmprl::cli {

struct BenchOptions {
  std::string world;   ///< world name or path; empty for the benchmark's default
  double scale = 1.0;  ///< multiplies the amount of work (smaller for smoke runs)
  std::uint64_t seed = 1;
};

/// The machine the figures were taken on: host name, CPU model, core count.
nlohmann::json machineInfo();

nlohmann::json benchSim(const BenchOptions& options);
nlohmann::json benchPlan(const BenchOptions& options);
nlohmann::json benchNav(const BenchOptions& options);
nlohmann::json benchExperiment(const BenchOptions& options);
nlohmann::json benchRender(const BenchOptions& options);
nlohmann::json benchRealmap(const BenchOptions& options);
nlohmann::json benchSoak(const BenchOptions& options);

}  // namespace tmprl::cli
