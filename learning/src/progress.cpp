#include "progress.hpp"

#include <fmt/format.h>

#include <ostream>

namespace tmprl::learning {
namespace {
constexpr int kBarWidth = 30;  // characters
}

std::string progressBar(int done, int total, int jobs_done, int jobs, double eta_seconds) {
  const int filled = total > 0 ? kBarWidth * done / total : kBarWidth;
  return fmt::format("\r[{}{}] {}/{} episodes, {}/{} jobs, ETA {:.0f} s ", std::string(filled, '#'),
                     std::string(kBarWidth - filled, '.'), done, total, jobs_done, jobs, eta_seconds);
}

std::string progressLine(int done, int total, int jobs_done, int jobs, double eta_seconds) {
  return fmt::format("tmprl: {}/{} jobs, {}/{} episodes, ETA {:.0f} s\n", jobs_done, jobs, done, total,
                     eta_seconds);
}

Progress::Progress(int total, std::ostream* out, ProgressStyle style)
    : total_(total), out_(out), style_(style), start_(Clock::now()) {}

void Progress::update(int done, int jobs_done, int jobs) {
  if (!out_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  // Without a known number of episodes (a deployment's end with its days), by the jobs.
  const double eta = total_ > 0 ? (done > 0 ? elapsed * (total_ - done) / done : 0.0)
                                : (jobs_done > 0 ? elapsed * (jobs - jobs_done) / jobs_done : 0.0);
  if (style_ == ProgressStyle::Bar)
    *out_ << progressBar(done, total_, jobs_done, jobs, eta) << std::flush;
  else if (jobs_done != last_jobs_)
    *out_ << progressLine(done, total_, jobs_done, jobs, eta);
  last_jobs_ = jobs_done;
}

void Progress::finish() {
  if (out_ && style_ == ProgressStyle::Bar) *out_ << '\n';
}

}  // namespace tmprl::learning
