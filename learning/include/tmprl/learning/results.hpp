#pragma once
// The results schema: the rows an experiment writes. episodes.csv holds one EpisodeRow per
// episode and actions.csv one ActionRow per executed action. Each column's name, order, text
// form and reading are defined once, in results.cpp, and documented once, in
// docs/experiments.md. Readers find columns by the header's names, so a file with columns added
// or moved still reads.
//
//   out << episodeCsvHeader() << '\n' << toCsv(row) << '\n';
//   const CsvDecoder<EpisodeRow> decode(header_line);
//   const EpisodeRow back = decode(line);

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tmprl/world/nav_metrics.hpp"

namespace tmprl::learning {

/// How an executed action ended: the Navigator's outcomes for the driving actions, and the
/// door's for open_door.
enum class ActionStatus { Reached, Opened, Blocked, NoPath, Stuck, Timeout, DoorTimeout };
/// "reached", "opened", "blocked", "no_path", "stuck", "timeout", "door_timeout".
const char* toString(ActionStatus status);
std::optional<ActionStatus> parseActionStatus(std::string_view text);
inline bool succeeded(ActionStatus s) {
  return s == ActionStatus::Reached || s == ActionStatus::Opened;
}

/// One episode of one agent's run (a row of episodes.csv).
struct EpisodeRow {
  std::string agent;
  int run = 0;
  int episode = 0;  ///< within the run, from 0, across all task segments
  std::string task;
  std::uint64_t seed = 0;      ///< the world's seed for this episode
  double reward = 0.0;         ///< minus simulated seconds, or with the failure reward
  double sim_time = 0.0;       ///< simulated seconds of the whole episode
  bool success = false;        ///< the goal region was reached
  std::string plan;            ///< the executed plan's actions, space-separated
  int n_actions = 0;           ///< in the plan (the executed prefix may be shorter)
  double motion_length = 0.0;  ///< metres, as Algorithm 1 measures the plan
  bool explored = false;       ///< an exploration plan
  double quality = 0.0;        ///< the plan's quality when it was chosen
  int tmp_iterations = 0;      ///< Algorithm 1 iterations in this episode's planning
  int day = 1;                 ///< the working day, from 1 (a deployment's; else 1)
  double time_of_day = 0.0;    ///< when the episode started, seconds since midnight
};

/// One executed action (a row of actions.csv).
struct ActionRow {
  std::string agent;
  int run = 0;
  int episode = 0;
  int step = 0;        ///< index in the plan
  std::string action;  ///< e.g. "approach(door_a)"
  ActionStatus outcome = ActionStatus::Reached;
  double reward = 0.0;
  double sim_time = 0.0;  ///< simulated seconds the action took
  double distance = 0.0;  ///< metres driven
  /// A drive's (approach, go_through) navigation metrics; none for open_door (empty fields).
  std::optional<world::NavMetrics> metrics;
};

std::string episodeCsvHeader();
std::string actionCsvHeader();
/// One row, without its newline. Numbers have four decimals ("inf" and "-inf" as such).
std::string toCsv(const EpisodeRow& row);
std::string toCsv(const ActionRow& row);

/// Decodes rows of a file by the names in its header line. Throws std::runtime_error naming
/// the column when the header lacks one, or a row has too few fields or a bad value.
template <class Row>
class CsvDecoder {
 public:
  explicit CsvDecoder(const std::string& header);
  Row operator()(const std::string& line) const;

 private:
  std::vector<int> field_of_;  // per schema column, its field in the file
};
extern template class CsvDecoder<EpisodeRow>;
extern template class CsvDecoder<ActionRow>;

/// Every row of an episodes.csv.
std::vector<EpisodeRow> readEpisodeRows(const std::filesystem::path& file);
/// Every row of an actions.csv.
std::vector<ActionRow> readActionRows(const std::filesystem::path& file);

/// Splits a CSV line at commas (fields never hold commas: the config refuses task names with
/// them, and action names have none).
std::vector<std::string> splitCsvLine(const std::string& line);

}  // namespace tmprl::learning
