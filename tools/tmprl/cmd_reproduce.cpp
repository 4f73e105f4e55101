// tmprl reproduce [--quick] --out DIR [--threads N]: the paper's experiments in physics, with a
// report. Table 2 (each competitive plan measured), the main experiment (experiments/paper.yaml),
// the transfer experiment with values kept and from scratch (experiments/paper-transfer.yaml),
// pictures, and DIR/report.md written by tools/paper_report.py. --quick runs fewer runs,
// episodes and executions, to finish in about a minute.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>

#include "commands.hpp"
#include "tmprl/learning/evaluation.hpp"
#include "tmprl/learning/experiment.hpp"
#include "tmprl/sim/renderer.hpp"
#include "tmprl/sim/world_loader.hpp"

namespace tmprl::cli {
namespace {

namespace fs = std::filesystem;

std::string dataDir() {
  const char* env = std::getenv("TMPRL_DATA_DIR");
  return env ? env : TMPRL_SOURCE_DATA_DIR;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw ExitError(2, "cannot read " + p.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string setKey(std::string text, const std::string& key, int value) {
  return std::regex_replace(text, std::regex("(^|\n)" + key + ": [0-9]+"), "$1" + key + ": " + std::to_string(value));
}

// The paper's three competitive plans, by the doors they use.
struct PaperPlan {
  std::string name;
  std::vector<std::string> actions;
  int paper_actions;
  double paper_motion_m, paper_time_s;
};

std::vector<PaperPlan> paperPlans() {
  auto through = [](std::vector<std::string> doors) {
    std::vector<std::string> a;
    for (const auto& d : doors) {
      a.push_back("approach(" + d + ")");
      a.push_back("open_door(" + d + ")");
      a.push_back("go_through(" + d + ")");
    }
    return a;
  };
  return {{"plan 1 (top door)", through({"door_top"}), 3, 60.8, 80.6},
          {"plan 2 (three doors)", through({"door_1", "door_2", "door_3"}), 9, 45.5, 126.9},
          {"plan 3 (bottom door)", through({"door_bottom"}), 3, 53.1, 116.6}};
}

double runConfig(const std::string& text, const std::string& name, const fs::path& out, int threads) {
  const auto t0 = std::chrono::steady_clock::now();
  fs::create_directories(out);
  const fs::path cfg = out / (name + ".yaml");
  std::ofstream(cfg) << text;
  const auto config = learning::parseExperimentConfig(text, cfg.string());
  learning::RunOptions o;
  o.out_dir = (out / name).string();
  o.threads = threads;
  const auto r = learning::runExperiment(config, o);
  experimentPictures(config, o.out_dir);
  std::cerr << fmt::format("tmprl: {}: {} episodes in {:.1f} s\n", name, r.episodes, r.wall_seconds);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void reproduce(bool quick, const std::string& out_dir, int threads) {
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path out = out_dir;
  fs::create_directories(out / "images");
  nlohmann::json timing;

  // Table 2 in physics.
  const sim::WorldSpec world = sim::loadWorld(sim::resolveWorldPath("office"));
  const int executions = quick ? 6 : 30;
  nlohmann::json table = nlohmann::json::array();
  sim::TopDownScene map;
  map.world = &world;
  map.title = "office: the three competitive plans (first executions)";
  const auto t_table = std::chrono::steady_clock::now();
  for (const auto& p : paperPlans()) {
    const auto m = learning::measurePlan(world, p.actions, "start_area", executions, 2019);
    table.push_back({{"plan", p.name}, {"actions", m.plan}, {"n_actions", m.actions}, {"motion_m", m.motion_length},
                     {"executions", m.executions}, {"successes", m.successes}, {"time_mean_s", m.time_mean},
                     {"time_sd_s", m.time_sd}, {"paper_n_actions", p.paper_actions}, {"paper_motion_m", p.paper_motion_m},
                     {"paper_time_s", p.paper_time_s}});
    sim::Trajectory t;
    t.label = fmt::format("{}: {:.1f} m, {:.1f} s", p.name, m.motion_length, m.time_mean);
    t.points = sim::positions(m.first_drive);
    map.trajectories.push_back(t);
    std::cerr << fmt::format("tmprl: {}: {:.1f} m, {:.1f} +- {:.1f} s over {} executions\n", p.name, m.motion_length,
                             m.time_mean, m.time_sd, m.successes);
  }
  timing["table2_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_table).count();
  std::ofstream(out / "table2.json") << table.dump(2) << '\n';
  {
    sim::Renderer r(1200, 800);
    map.door_open.assign(world.doors.size(), true);
    sim::writePng((out / "images" / "plans.png").string(), r.topDown(map));
  }

  // The main experiment, and the transfer experiment kept and from scratch.
  std::string main = readText(fs::path(dataDir()) / "experiments" / "paper.yaml");
  std::string transfer = readText(fs::path(dataDir()) / "experiments" / "paper-transfer.yaml");
  if (quick) {
    main = setKey(setKey(main, "runs", 6), "episodes", 25);
    transfer = setKey(transfer, "runs", 4);
    transfer = std::regex_replace(transfer, std::regex("episodes: 15"), "episodes: 8");
  }
  const std::string scratch = std::regex_replace(transfer, std::regex("keep_values: true"), "keep_values: false");
  timing["main_s"] = runConfig(main, "main", out, threads);
  timing["transfer_kept_s"] = runConfig(transfer, "transfer_kept", out, threads);
  timing["transfer_scratch_s"] = runConfig(scratch, "transfer_scratch", out, threads);
  timing["quick"] = quick;
  timing["threads"] = threads;
  timing["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ofstream(out / "timing.json") << timing.dump(2) << '\n';

  // The report, with its plots.
  const std::string cmd = fmt::format("/usr/bin/python3 '{}/tools/paper_report.py' '{}'", dataDir(), out.string());
  if (std::system(cmd.c_str()) != 0) throw ExitError(1, "the report script failed: " + cmd);
  std::cout << (out / "report.md").string() << '\n';
}

}  // namespace

void addReproduceCommand(CLI::App& app) {
  auto quick = std::make_shared<bool>(false);
  auto out = std::make_shared<std::string>();
  auto threads = std::make_shared<int>(2);
  auto* cmd = app.add_subcommand("reproduce", "Run the paper's experiments in physics and write report.md");
  cmd->add_flag("--quick", *quick, "A reduced version that finishes in about a minute");
  cmd->add_option("--out", *out, "Output folder")->required();
  cmd->add_option("--threads", *threads, "Runs in parallel")->check(CLI::Range(1, 256));
  cmd->callback([quick, out, threads] { reproduce(*quick, *out, *threads); });
}

}  // namespace tmprl::cli
