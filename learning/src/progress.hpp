#pragma once
// The experiment runner's progress report on stderr (private to tmprl::learning): a bar with the
// ETA on a terminal, a line per finished job otherwise (logs of batch jobs). Wall-clock time is
// read here and only here, for the ETA; nothing it reads reaches a result file.

#include <chrono>
#include <iosfwd>
#include <mutex>
#include <string>

namespace tmprl::learning {

/// The bar: "[####..] 12/40 episodes, 1/4 jobs, ETA 3 s " (30 characters of bar).
std::string progressBar(int done, int total, int jobs_done, int jobs, double eta_seconds);
/// The plain line: "tmprl: 1/4 jobs, 12/40 episodes, ETA 3 s".
std::string progressLine(int done, int total, int jobs_done, int jobs, double eta_seconds);

/// A bar redrawn in place (a terminal), or a line per finished job (a log file).
enum class ProgressStyle { Bar, Lines };

class Progress {
 public:
  /// Reports on `total` episodes to `out`; a null `out` reports nothing.
  Progress(int total, std::ostream* out, ProgressStyle style);
  /// Thread-safe; called when a job finishes.
  void update(int done, int jobs_done, int jobs);
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  int total_;
  std::ostream* out_;
  ProgressStyle style_;
  Clock::time_point start_;
  std::mutex mutex_;
  int last_jobs_ = -1;
};

}  // namespace tmprl::learning
