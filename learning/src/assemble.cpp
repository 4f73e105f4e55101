#include "assemble.hpp"

#include "files.hpp"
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
  std::vector<EpisodeRow> rows;
  for (int job = 0; job < c.jobs(); ++job) {
    const std::string name = c.jobName(job);
    if (!fs::exists(parts / (name + ".done"))) continue;
    streamDataLines(parts / (name + ".episodes.csv"), episodes.stream(),
                    [&](const std::string& line) { rows.push_back(decode(line)); });
    streamDataLines(parts / (name + ".actions.csv"), actions.stream(), [](const std::string&) {});
  }
  episodes.commit();
  actions.commit();
  writeAtomically(out / "summary.json", summaryJson(c, summarize(c, rows)));
}

}  // namespace tmprl::learning
