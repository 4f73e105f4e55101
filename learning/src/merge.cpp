#include "tmprl/learning/merge.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "assemble.hpp"
#include "files.hpp"
#include "tmprl/learning/experiment_config.hpp"

namespace tmprl::learning {
namespace fs = std::filesystem;

void mergeShards(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw std::invalid_argument("merge needs at least one folder");
  const std::string text = readFile(fs::path(dirs.front()) / "config.yaml");
  for (const auto& d : dirs)
    if (readFile(fs::path(d) / "config.yaml") != text)
      throw std::runtime_error("refusing to merge: " + d + " holds a different experiment config than " +
                               dirs.front() +
                               " (another config, seed or world); shards of one experiment share one config");
  // The config as the first shard ran it; its world path was resolved there.
  ExperimentConfig c = parseExperimentConfig(text, (fs::path(dirs.front()) / "config.yaml").string());
  const fs::path out = out_dir, parts = out / "parts";
  std::vector<fs::path> part_dirs;
  for (const auto& d : dirs) part_dirs.push_back(fs::path(d) / "parts");
  // Every job must be finished in some folder before anything is written: a partial merge
  // would look like a result.
  std::vector<std::string> missing_jobs;
  for (int job = 0; job < c.jobs(); ++job) {
    const std::string name = c.jobName(job);
    if (std::none_of(part_dirs.begin(), part_dirs.end(),
                     [&](const fs::path& pd) { return fs::exists(pd / (name + ".done")); }))
      missing_jobs.push_back(name);
  }
  if (!missing_jobs.empty()) {
    const std::size_t shown = std::min<std::size_t>(missing_jobs.size(), 5);
    throw std::runtime_error(fmt::format(
        "refusing to merge: {} of {} jobs are finished in none of the folders ({}{}); run or resubmit the "
        "shards "
        "that hold them (`--resume` finishes a killed one) and merge again",
        missing_jobs.size(), c.jobs(), fmt::join(missing_jobs.begin(), missing_jobs.begin() + shown, ", "),
        missing_jobs.size() > shown ? ", ..." : ""));
  }
  fs::create_directories(parts);
  fs::create_directories(out / "trajectories");
  for (const auto& d : dirs) {
    const fs::path t = fs::path(d) / "trajectories";
    if (fs::exists(t) && fs::absolute(t) != fs::absolute(out / "trajectories"))
      for (const auto& entry : fs::directory_iterator(t))
        fs::copy_file(entry.path(), out / "trajectories" / entry.path().filename(),
                      fs::copy_options::overwrite_existing);
  }
  for (int job = 0; job < c.jobs(); ++job) {
    const std::string name = c.jobName(job);
    for (const auto& pd : part_dirs)
      if (fs::exists(pd / (name + ".done"))) {
        if (fs::absolute(pd) != fs::absolute(parts))
          for (const char* ext : {".episodes.csv", ".actions.csv", ".fleet.csv", ".done"})
            if (fs::exists(pd / (name + ext)))  // .fleet.csv: a fleet's only
              fs::copy_file(pd / (name + ext), parts / (name + ext), fs::copy_options::overwrite_existing);
        break;
      }
  }
  writeAtomically(out / "config.yaml", text);
  assembleResults(c, parts, out);
}

}  // namespace tmprl::learning
