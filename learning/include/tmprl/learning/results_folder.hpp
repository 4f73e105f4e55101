#pragma once
// A results folder that is never silently replaced. A folder holds results once a run has
// written its record there, at its start (the config that describes the run: config.yaml for an
// experiment, reproduce.yaml for a reproduction). Pointed at such a folder, a new run:
//
//   Refuse   stops before writing anything: with the same config it suggests --resume, with
//            another it says how the configs differ, and in both cases names --force;
//   Resume   goes on in the folder (same config only);
//   Replace  writes everything into DIR/.tmprl-staging first and, once the run has finished,
//            moves its files over the old ones. Only files that tmprl wrote are replaced or
//            removed (the folder's manifest, DIR/.tmprl-files, lists them); a file that the
//            user put there is left alone. A failed or interrupted run leaves the old results
//            as they were.
//
// An empty or new folder is used as it is, in every mode.
//
//   ResultsFolder folder(out, "config.yaml", config.source_text, Existing::Refuse);
//   options.out_dir = folder.writeTo().string();
//   runExperiment(config, options);
//   folder.commit();

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace tmprl::learning {

/// What a run does with a folder that already holds results.
enum class Existing { Refuse, Resume, Replace };
/// Whether the command can resume (its refusal then suggests --resume).
enum class Resumable { Yes, No };

/// The folder holds results that this run may not touch; what() says why and what to do.
class ResultsExist : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How two configs differ, one line per differing key ("runs: 2 in the folder, 3 now"), keys in
/// document order; YAML is compared by value, so layout and comments do not count. Text that is
/// not YAML is compared line by line.
std::vector<std::string> configDifferences(const std::string& before, const std::string& after);

class ResultsFolder {
 public:
  /// Checks `dir` against a run described by `record_text`, which the run writes as
  /// DIR/`record_file` when it starts. Throws ResultsExist when `mode` does not allow what the
  /// folder holds.
  ResultsFolder(std::filesystem::path dir, std::string record_file, std::string record_text, Existing mode,
                Resumable resumable = Resumable::Yes);
  /// Without commit() (a failed or interrupted run), the manifest still lists what was written.
  ~ResultsFolder();
  ResultsFolder(const ResultsFolder&) = delete;
  ResultsFolder& operator=(const ResultsFolder&) = delete;

  /// Where the run writes: the folder itself, or its staging folder when replacing.
  const std::filesystem::path& writeTo() const { return write_to_; }
  /// True when the folder held results of the same run (resumed or replaced).
  bool heldResults() const { return held_; }

  /// After the run: when replacing, moves the new files into place (old files of tmprl's that
  /// the new run did not write are removed); then writes the manifest.
  void commit();

 private:
  void writeManifest();

  std::filesystem::path dir_, write_to_;
  Existing mode_;
  bool held_ = false;
  bool committed_ = false;
  std::vector<std::string> before_;  // the folder's entries when the run began
};

}  // namespace tmprl::learning
