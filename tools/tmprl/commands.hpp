#pragma once
// The subcommands of the tmprl program. Each registers itself on the app and runs from its
// callback; errors in user input surface as tmprl::cli::ExitError with exit code 2.

#include <CLI/CLI.hpp>

#include <functional>
#include <stdexcept>
#include <string>

#include "tmprl/learning/experiment.hpp"
#include "tmprl/learning/results_folder.hpp"

namespace tmprl::cli {

/// Raised by a subcommand to end the program with a message and an exit code.
struct ExitError : std::runtime_error {
  ExitError(int code, const std::string& message) : std::runtime_error(message), code(code) {}
  int code;
};

void addCheckCommand(CLI::App& app);
void addBenchCommand(CLI::App& app);
void addPlanCommand(CLI::App& app);
void addNavigateCommand(CLI::App& app);
void addExperimentCommands(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addReproduceCommand(CLI::App& app);
void addImportRosCommand(CLI::App& app);
void addReplayCommand(CLI::App& app);
void addSlurmCommand(CLI::App& app);
void addDeployCommand(CLI::App& app);

/// Creates the folder an output file goes into, so that `--out a/b/c.png` works in a fresh
/// tree; throws ExitError when it cannot.
void ensureParentFolder(const std::string& file);

/// Runs `config` into `folder` as `tmprl experiment` does: stops cleanly on SIGINT and SIGTERM
/// (exit 130), draws the pictures of a whole run, calls `before_commit` with the folder written
/// to (for more results of the same run), then commits the folder.
learning::ExperimentReport runInto(const learning::ExperimentConfig& config, learning::ResultsFolder& folder,
                                   learning::RunOptions options, const std::string& out,
                                   const std::function<void(const std::string& dir)>& before_commit = {});

/// What --resume and --force ask of a folder that holds results; both at once is bad usage.
learning::Existing existingResults(bool resume, bool force);

/// --threads by default: the machine's cores (results never depend on the thread count).
int defaultThreads();

/// The folder with worlds/, models/, experiments/ and tools/: TMPRL_DATA_DIR, else the source tree.
std::string dataDirectory();

}  // namespace tmprl::cli
