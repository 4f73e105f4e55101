// tmprl experiment CONFIG --out DIR [--threads N] [--shard I/N] [--resume]
// tmprl merge DIR... --out DIR
// tmprl episode WORLD --agent A --from LANDMARK --to REGION --seed N --episodes K [--out DIR]
#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "pictures.hpp"
#include "tmprl/learning/experiment.hpp"
#include "tmprl/learning/merge.hpp"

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

void addExperimentCommands(CLI::App& app) {
  {
    struct Args {
      std::string config, out, shard = "0/1";
      int threads = 1;
      bool resume = false;
    };
    auto a = std::make_shared<Args>();
    auto* cmd = app.add_subcommand("experiment", "Run agents x runs x episodes from a config, in physics");
    cmd->add_option("config", a->config, "Experiment config (YAML)")->required();
    cmd->add_option("--out", a->out, "Output folder")->required();
    cmd->add_option("--threads", a->threads, "Runs in parallel")->check(CLI::Range(1, 256));
    cmd->add_option("--shard", a->shard, "Run only shard I of N (jobs I, I+N, ...)");
    cmd->add_flag("--resume", a->resume, "Keep finished jobs in --out and run the rest");
    cmd->callback([a] {
      const auto config = learning::loadExperimentConfig(a->config);
      learning::RunOptions options;
      options.out_dir = a->out;
      options.threads = a->threads;
      std::tie(options.shard, options.shards) = parseShard(a->shard);
      options.resume = a->resume;
      options.stop = &g_stop;
      std::signal(SIGINT, onStopSignal);
      std::signal(SIGTERM, onStopSignal);
      const auto r = learning::runExperiment(config, options);
      report(r, a->out);
      if (g_stop.load())
        throw ExitError(
            130,
            fmt::format("interrupted: the finished jobs are in {}/; rerun with --resume to finish", a->out));
      if (!r.interrupted && options.shards == 1) experimentPictures(config, a->out);
    });
  }
  {
    auto dirs = std::make_shared<std::vector<std::string>>();
    auto out = std::make_shared<std::string>();
    auto* cmd = app.add_subcommand("merge", "Join shard folders into what one unsharded run writes");
    cmd->add_option("dirs", *dirs, "Shard folders")->required();
    cmd->add_option("--out", *out, "Output folder")->required();
    cmd->callback([dirs, out] {
      learning::mergeShards(*dirs, *out);
      std::cerr << fmt::format("tmprl: merged {} folders into {}/\n", dirs->size(), *out);
      experimentPictures(learning::loadExperimentConfig(*out + "/config.yaml"), *out);
    });
  }
  {
    struct Args {
      std::string world, agent = "tmp-rl", from, to, out;
      std::uint64_t seed = 1;
      int episodes = 10;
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
    cmd->callback([a] {
      if (a->out.empty()) a->out = "results/episode-" + a->agent;
      // The same runner and files as `tmprl experiment`, from a config written here.
      const std::string text = fmt::format(
          "# written by tmprl episode\nworld: {}\nagents: [{}]\nruns: 1\nepisodes: {}\nseed: {}\n"
          "tasks:\n  - {{name: task, from: {}, to: {}}}\n",
          a->world, a->agent, a->episodes, a->seed, a->from, a->to);
      const auto config = learning::parseExperimentConfig(text, "tmprl-episode.yaml");
      learning::RunOptions options;
      options.out_dir = a->out;
      options.progress = false;
      report(learning::runExperiment(config, options), a->out);
      experimentPictures(config, a->out);
      printEpisodes(a->out);
    });
  }
}

}  // namespace tmprl::cli
