#include "tmprl/learning/experiment.hpp"

#include <fmt/format.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>

#include "assemble.hpp"
#include "files.hpp"
#include "job.hpp"
#include "progress.hpp"
#include "tmprl/learning/build_info.hpp"
#include "tmprl/seeds.hpp"

namespace tmprl::learning {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The jobs of this shard still to run; counts the ones a resumed run finds done.
std::vector<int> pendingJobs(const ExperimentConfig& c, const RunOptions& options, const fs::path& parts,
                             ExperimentReport& report) {
  std::vector<int> jobs;
  for (int job = options.shard; job < c.jobs(); job += options.shards) {
    if (options.resume && fs::exists(parts / (c.jobName(job) + ".done"))) {
      ++report.jobs_skipped;
      continue;
    }
    jobs.push_back(job);
  }
  return jobs;
}

void writeTiming(const fs::path& out, const RunOptions& options, const ExperimentReport& report,
                 const std::vector<std::pair<std::string, double>>& job_seconds) {
  nlohmann::json timing = {{"wall_seconds", report.wall_seconds},
                           {"threads", report.threads},
                           {"shard", fmt::format("{}/{}", options.shard, options.shards)},
                           {"episodes", report.episodes},
                           {"episodes_per_second", report.episodes / std::max(report.wall_seconds, 1e-9)},
                           {"jobs", nlohmann::json::object()},
                           {"build", nlohmann::json::object()}};
  for (const auto& [name, value] : buildInfo()) timing["build"][name] = value;
  for (const auto& [name, secs] : job_seconds)
    if (!name.empty()) timing["jobs"][name] = secs;
  writeAtomically(out / "timing.json", timing.dump(2) + "\n");
}

}  // namespace

ExperimentReport runExperiment(const ExperimentConfig& c, const RunOptions& options) {
  const auto t0 = Clock::now();
  if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards)
    throw std::invalid_argument("shard must be I/N with 0 <= I < N");
  const fs::path out = options.out_dir, parts = out / "parts";
  fs::create_directories(parts);
  if (!options.resume) {
    for (const auto& entry : fs::directory_iterator(parts)) fs::remove(entry.path());
    fs::remove_all(out / "trajectories");
  }
  writeAtomically(out / "config.yaml", c.source_text);

  JobContext context(c);
  context.stop = options.stop;
  ExperimentReport report;
  const std::vector<int> jobs = pendingJobs(c, options, parts, report);

  std::atomic<int> next{0}, episodes_done{0}, jobs_done{0};
  std::atomic<int> budget{options.stop_after_episodes >= 0 ? options.stop_after_episodes
                                                           : std::numeric_limits<int>::max()};
  std::mutex assemble_mutex;
  std::exception_ptr failure;
  std::vector<std::pair<std::string, double>> job_seconds(jobs.size());
  Progress progress(static_cast<int>(jobs.size()) * std::max(0, c.episodesPerRun()),
                    options.progress ? &std::cerr : nullptr,
                    isatty(2) ? ProgressStyle::Bar : ProgressStyle::Lines);
  const std::uint64_t motion_seed = seeds::motion(c.seed);

  // One roadmap, built once and shared; one motion planner per thread over it. The roadmap
  // depends on the seed only and a planner's cost cache returns what it would compute, so
  // results do not depend on which thread runs a job.
  std::unique_ptr<planning::MotionPlanner> roadmap;
  std::mutex roadmap_mutex;
  auto worker = [&] {
    std::unique_ptr<planning::MotionPlanner> motion;
    for (;;) {
      const int i = next.fetch_add(1);
      if (i >= static_cast<int>(jobs.size())) return;
      try {
        if (!motion) {
          std::lock_guard<std::mutex> lock(roadmap_mutex);
          if (!roadmap) roadmap = std::make_unique<planning::MotionPlanner>(context.spec, motion_seed);
          motion = roadmap->share();
        }
        const auto j0 = Clock::now();
        const JobEnd end = runJob(context, jobs[i], *motion, parts, budget, episodes_done);
        job_seconds[i] = {c.jobName(jobs[i]), secondsSince(j0)};
        if (!end.finished) return;  // interrupted
        ++jobs_done;
        std::lock_guard<std::mutex> lock(assemble_mutex);
        assembleResults(c, parts, out);  // what is finished is on disk, in order, at every step
        progress.update(episodes_done, jobs_done, static_cast<int>(jobs.size()));
      } catch (...) {
        std::lock_guard<std::mutex> lock(assemble_mutex);
        if (!failure) failure = std::current_exception();
        next = static_cast<int>(jobs.size());
        return;
      }
    }
  };
  report.threads = std::max(1, std::min(options.threads, static_cast<int>(jobs.size())));
  if (options.progress)
    std::cerr << fmt::format("tmprl: {} jobs to run on {} thread{}\n", jobs.size(), report.threads,
                             report.threads == 1 ? "" : "s");
  std::vector<std::thread> pool;
  for (int t = 1; t < report.threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  progress.finish();
  assembleResults(c, parts, out);
  if (failure) std::rethrow_exception(failure);

  report.jobs_run = jobs_done;
  report.episodes = episodes_done;
  report.interrupted = jobs_done < static_cast<int>(jobs.size());
  report.wall_seconds = secondsSince(t0);
  writeTiming(out, options, report, job_seconds);
  return report;
}

std::string trajectoryFile(const ExperimentConfig& c, const std::string& dir, const std::string& agent,
                           int run, int episode) {
  int index = -1;
  for (int i = 0; i < static_cast<int>(c.agents.size()); ++i)
    if (c.agentName(i) == agent) index = i;
  if (index < 0) throw std::invalid_argument("the experiment has no agent " + agent);
  const std::string job = c.jobName(index * c.runs + run);
  return episodeFile(fs::path(dir) / "trajectories", job, episode, "csv").string();
}

std::string recordingFile(const ExperimentConfig& c, const std::string& dir, const std::string& agent,
                          int run, int episode) {
  const fs::path trajectory(trajectoryFile(c, dir, agent, run, episode));
  return (trajectory.parent_path().parent_path() / "recordings" / (trajectory.stem().string() + ".rec"))
      .string();
}

std::string peopleFile(const std::string& trajectory_file) {
  fs::path p(trajectory_file);
  return (p.parent_path() / (p.stem().string() + "-people.csv")).string();
}

}  // namespace tmprl::learning
