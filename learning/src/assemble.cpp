#include "assemble.hpp"

#include <optional>

#include "files.hpp"
#include "fleet_summary.hpp"
#include "tmprl/learning/results.hpp"
#include "tmprl/learning/summary.hpp"

namespace tmprl::learning {
namespace fs = std::filesystem;

void assembleResults(const ExperimentConfig& c, const fs::path& parts, const fs::path& out) {
  AtomicFile episodes(out / "episodes.csv"), actions(out / "actions.csv");
  const std::string header = episodeCsvHeader();
  episodes.stream() << header << '\n';
  actions.stream() << actionCsvHeader() << '\n';
  const CsvDecoder<EpisodeRow> decode(header);
  // A fleet's deployment: what each episode met of the other robots (docs/fleet.md).
  const bool fleet = c.deployment.robots > 1;
  std::optional<AtomicFile> fleet_file;
  if (fleet) {
    fleet_file.emplace(out / "fleet.csv");
    fleet_file->stream() << fleetCsvHeader() << '\n';
  }
  std::vector<EpisodeRow> rows;
  std::vector<FleetEpisodeRow> fleet_rows;
  for (int job = 0; job < c.jobs(); ++job) {
    const std::string name = c.jobName(job);
    if (!fs::exists(parts / (name + ".done"))) continue;
    streamDataLines(parts / (name + ".episodes.csv"), episodes.stream(),
                    [&](const std::string& line) { rows.push_back(decode(line)); });
    streamDataLines(parts / (name + ".actions.csv"), actions.stream(), [](const std::string&) {});
    if (fleet)
      streamDataLines(parts / (name + ".fleet.csv"), fleet_file->stream(),
                      [&](const std::string& line) { fleet_rows.push_back(parseFleetCsv(line)); });
  }
  episodes.commit();
  actions.commit();
  if (fleet) fleet_file->commit();
  std::string summary = summaryJson(c, summarize(c, rows));
  if (fleet) {
    nlohmann::json j = nlohmann::json::parse(summary);
    j["fleet"] = fleetSummaryJson(c, rows, fleet_rows);
    summary = j.dump(2) + "\n";
  }
  writeAtomically(out / "summary.json", summary);
}

}  // namespace tmprl::learning
