// tmprl experiment CONFIG --out DIR [--threads N] [--shard I/N] [--resume | --force]
// tmprl merge DIR... --out DIR [--force]
// tmprl episode WORLD --agent A --from LANDMARK --to REGION --seed N --episodes K [--out DIR]
//               [--resume | --force]
// A folder that already holds results is never silently replaced (results_folder.hpp).
#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "media/pictures.hpp"
#include "tmprl/learning/experiment.hpp"
#include "tmprl/learning/merge.hpp"
#include "tmprl/learning/results_folder.hpp"
#include "tmprl/world/clock.hpp"

namespace tmprl::cli {
namespace {

std::pair<int, int> parseShard(const std::string& text) {
  int i = 0, n = 0;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> i >> slash >> n) || slash != '/' || n < 1 || i < 0 || i >= n || !in.eof())
    throw ExitError(2, "--shard takes I/N with 0 <= I < N, not '" + text + "'");
  return {i, n};
}

// SIGINT and SIGTERM (Ctrl-C, scancel, a Slurm time limit) ask the run to stop after the
// episodes under way; a second signal kills at once.
std::atomic<bool> g_stop{false};
void onStopSignal(int sig) {
  g_stop.store(true);
  std::signal(sig, SIG_DFL);
}

void report(const learning::ExperimentReport& r, const std::string& out) {
  std::cerr << fmt::format("tmprl: {} jobs run, {} already done, {} episodes in {:.1f} s; results in {}/\n",
                           r.jobs_run, r.jobs_skipped, r.episodes, r.wall_seconds, out);
}

// A table of the episodes of one folder, for the quick look of `tmprl episode`.
void printEpisodes(const std::string& dir) {
  std::cout << fmt::format("{:>3}  {:>9}  {:>8}  {:>3}  {}\n", "ep", "reward", "sim_s", "ok", "plan");
  for (const auto& r : learning::readEpisodeRows(std::filesystem::path(dir) / "episodes.csv"))
    std::cout << fmt::format("{:>3}  {:>9.4f}  {:>8.4f}  {:>3}  {}\n", r.episode, r.reward, r.sim_time,
                             r.success ? "yes" : "no", r.plan);
}

}  // namespace

// Runs `config` into `folder` as `tmprl experiment` and `tmprl episode` do: stops cleanly on
// SIGINT and SIGTERM (exit 130), draws the pictures of a whole run, then commits the folder.
learning::ExperimentReport runInto(const learning::ExperimentConfig& config, learning::ResultsFolder& folder,
                                   learning::RunOptions options, const std::string& out,
                                   const std::function<void(const std::string& dir)>& before_commit) {
  options.out_dir = folder.writeTo().string();
  options.stop = &g_stop;
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  const auto r = learning::runExperiment(config, options);
  report(r, out);
  if (g_stop.load()) {
    if (folder.writeTo() != out)
      throw ExitError(130,
                      fmt::format("interrupted before the new results were complete; {}/ still holds the old "
                                  "ones; rerun with --force to replace them",
                                  out));
    throw ExitError(
        130, fmt::format("interrupted: the finished jobs are in {}/; rerun with --resume to finish", out));
  }
  if (!r.interrupted && options.shards == 1) experimentPictures(config, options.out_dir);
  if (!r.interrupted && before_commit) before_commit(options.out_dir);
  folder.commit();
  return r;
}

learning::Existing existingResults(bool resume, bool force) {
  if (resume && force) throw ExitError(2, "--resume and --force exclude each other");
  return resume  ? learning::Existing::Resume
         : force ? learning::Existing::Replace
                 : learning::Existing::Refuse;
}

int defaultThreads() {
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void addExperimentCommands(CLI::App& app) {
  {
    struct Args {
      std::string config, out, shard = "0/1";
      int threads = defaultThreads();
      bool resume = false, force = false;
    };
    auto a = std::make_shared<Args>();
    auto* cmd = app.add_subcommand("experiment", "Run agents x runs x episodes from a config, in physics");
    cmd->add_option("config", a->config, "Experiment config (YAML)")->required();
    cmd->add_option("--out", a->out, "Output folder")->required();
    cmd->add_option("--threads", a->threads, "Runs in parallel (default: the machine's cores)")
        ->check(CLI::Range(1, 256));
    cmd->add_option("--shard", a->shard, "Run only shard I of N (jobs I, I+N, ...)");
    cmd->add_flag("--resume", a->resume, "Keep finished jobs in --out and run the rest");
    cmd->add_flag("--force", a->force, "Replace the results in --out, once the new ones are complete");
    cmd->callback([a] {
      const auto config = learning::loadExperimentConfig(a->config);
      learning::RunOptions options;
      options.threads = a->threads;
      std::tie(options.shard, options.shards) = parseShard(a->shard);
      options.resume = a->resume;
      learning::ResultsFolder folder(a->out, "config.yaml", config.source_text,
                                     existingResults(a->resume, a->force));
      runInto(config, folder, options, a->out);
    });
  }
  {
    struct Args {
      std::vector<std::string> dirs;
      std::string out;
      bool force = false;
    };
    auto a = std::make_shared<Args>();
    auto* cmd = app.add_subcommand("merge", "Join shard folders into what one unsharded run writes");
    cmd->add_option("dirs", a->dirs, "Shard folders")->required();
    cmd->add_option("--out", a->out, "Output folder")->required();
    cmd->add_flag("--force", a->force, "Replace the results in --out, once the merged ones are complete");
    cmd->callback([a] {
      std::ifstream in(std::filesystem::path(a->dirs.front()) / "config.yaml", std::ios::binary);
      const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      learning::ResultsFolder folder(a->out, "config.yaml", text, existingResults(false, a->force),
                                     learning::Resumable::No);
      const std::string into = folder.writeTo().string();
      learning::mergeShards(a->dirs, into);
      std::cerr << fmt::format("tmprl: merged {} folders into {}/\n", a->dirs.size(), a->out);
      experimentPictures(learning::loadExperimentConfig(into + "/config.yaml"), into);
      folder.commit();
    });
  }
  {
    struct Args {
      std::string world, agent = "tmp-rl", from, to, out, at;
      std::uint64_t seed = 1;
      int episodes = 10;
      bool resume = false, force = false, record = false;
    };
    auto a = std::make_shared<Args>();
    auto* cmd = app.add_subcommand("episode", "A quick look at one learner: one run of K episodes");
    cmd->add_option("world", a->world, "World name or file")->required();
    cmd->add_option("--agent", a->agent, "tmp, tp-rl or tmp-rl")
        ->check(CLI::IsMember({"tmp", "tp-rl", "tmp-rl"}));
    cmd->add_option("--from", a->from, "Start landmark")->required();
    cmd->add_option("--to", a->to, "Goal region")->required();
    cmd->add_option("--seed", a->seed, "Seed of the run");
    cmd->add_option("--episodes", a->episodes, "Episodes")->check(CLI::Range(1, 100000));
    cmd->add_option("--out", a->out, "Output folder (default: results/episode-AGENT)");
    cmd->add_option("--time-of-day,--at", a->at,
                    "Time of day every episode starts, HH:MM[:SS] (default 09:00)");
    cmd->add_flag("--resume", a->resume, "Finish an interrupted look in --out");
    cmd->add_flag("--force", a->force, "Replace the results in --out, once the new ones are complete");
    cmd->add_flag("--record", a->record, "Record every episode into OUT/recordings/ for tmprl replay");
    cmd->callback([a] {
      if (a->out.empty()) a->out = "results/episode-" + a->agent;
      if (!a->at.empty() && !world::parseTimeOfDay(a->at))
        throw ExitError(2, "--time-of-day takes a time of day HH:MM or HH:MM:SS, not '" + a->at + "'");
      // The same runner and files as `tmprl experiment`, from a config written here.
      const std::string text = fmt::format(
          "# written by tmprl episode\nworld: {}\nagents: [{}]\nruns: 1\nepisodes: {}\nseed: {}\n{}{}"
          "tasks:\n  - {{name: task, from: {}, to: {}}}\n",
          a->world, a->agent, a->episodes, a->seed,
          a->at.empty() ? std::string() : fmt::format("time_of_day: \"{}\"\n", a->at),
          a->record ? "record: all\n" : "", a->from, a->to);
      const auto config = learning::parseExperimentConfig(text, "tmprl-episode.yaml");
      learning::RunOptions options;
      options.progress = false;
      options.resume = a->resume;
      learning::ResultsFolder folder(a->out, "config.yaml", config.source_text,
                                     existingResults(a->resume, a->force));
      runInto(config, folder, options, a->out);
      printEpisodes(a->out);
    });
  }
}

}  // namespace tmprl::cli
