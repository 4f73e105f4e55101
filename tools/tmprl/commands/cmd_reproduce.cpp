// tmprl reproduce [--world office|bwi-3ne] [--quick] --out DIR [--threads N]: the paper's
// experiments in physics, with a report. Table 2 (each competitive plan measured), the main
// experiment, on the office also the transfer experiment with values kept and from scratch,
// pictures, and DIR/report.md written by tools/paper_report.py. The scenario (world, start, the
// three competitive plans, configs) goes to DIR/scenario.json for the report. --quick runs
// fewer runs, episodes and executions, to finish in about a minute.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>

#include "commands.hpp"
#include "media/pictures.hpp"
#include "media/replay.hpp"
#include "tmprl/learning/build_info.hpp"
#include "tmprl/learning/evaluation.hpp"
#include "tmprl/learning/experiment.hpp"
#include "tmprl/render/renderer.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::cli {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw ExitError(2, "cannot read " + p.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string setKey(std::string text, const std::string& key, int value) {
  return std::regex_replace(text, std::regex("(^|\n)" + key + ": [0-9]+"),
                            "$1" + key + ": " + std::to_string(value));
}

// The paper's three competitive plans, by the doors they use.
struct PaperPlan {
  std::string name;
  std::vector<std::string> doors;
  int paper_actions;
  double paper_motion_m, paper_time_s;

  std::vector<std::string> actions() const {
    std::vector<std::string> a;
    for (const auto& d : doors) {
      a.push_back("approach(" + d + ")");
      a.push_back("open_door(" + d + ")");
      a.push_back("go_through(" + d + ")");
    }
    return a;
  }
};

// Where the paper's experiments run: a world, the landmark the robot starts at, the three
// competitive plans into the target room, and the experiment configs in experiments/.
struct Scenario {
  std::string world, start, target;
  std::vector<PaperPlan> plans;
  std::string main_config, transfer_config;  // transfer empty: none on this world
};

Scenario scenarioOf(const std::string& world) {
  if (world == "office")
    return {"office",
            "start_area",
            "target",
            {{"plan 1 (top door)", {"door_top"}, 3, 60.8, 80.6},
             {"plan 2 (three doors)", {"door_1", "door_2", "door_3"}, 9, 45.5, 126.9},
             {"plan 3 (bottom door)", {"door_bottom"}, 3, 53.1, 116.6}},
            "paper.yaml",
            "paper-transfer.yaml"};
  if (world == "bwi-3ne")
    return {"bwi-3ne",
            "open_area",
            "l3_414b",
            {{"plan 1 (top door)", {"d3_414b2"}, 3, 60.8, 80.6},
             {"plan 2 (three doors)", {"d3_414a1", "d3_414a3", "d3_414b3"}, 9, 45.5, 126.9},
             {"plan 3 (bottom door)", {"d3_414b1"}, 3, 53.1, 116.6}},
            "bwi-3ne.yaml",
            ""};
  throw ExitError(2, "no paper scenario for world '" + world + "' (office or bwi-3ne)");
}

double runConfig(const std::string& text, const std::string& name, const fs::path& out, int threads,
                 bool resume) {
  const auto t0 = std::chrono::steady_clock::now();
  fs::create_directories(out);
  const fs::path cfg = out / (name + ".yaml");
  std::ofstream(cfg) << text;
  const auto config = learning::parseExperimentConfig(text, cfg.string());
  learning::RunOptions o;
  o.out_dir = (out / name).string();
  o.threads = threads;
  o.resume = resume;
  const auto r = learning::runExperiment(config, o);
  experimentPictures(config, o.out_dir);
  std::cerr << fmt::format("tmprl: {}: {} episodes in {:.1f} s\n", name, r.episodes, r.wall_seconds);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct ReproduceArgs {
  std::string world = "office", out;
  bool quick = false, resume = false, force = false;
  int threads = defaultThreads();
};

// What a reproduction is, as its folder records it (reproduce.yaml): the same world and mode
// give the same results, whatever the threads.
std::string recordOf(const ReproduceArgs& a) {
  return fmt::format("# tmprl reproduce\nworld: {}\nquick: {}\n", a.world, a.quick ? "true" : "false");
}

void reproduce(const ReproduceArgs& args, const fs::path& out) {
  const std::string world_name = args.world;
  const bool quick = args.quick;
  const int threads = args.threads;
  const bool resume = args.resume;
  const auto t0 = std::chrono::steady_clock::now();
  const Scenario sc = scenarioOf(world_name);
  fs::create_directories(out / "images");
  std::ofstream(out / "reproduce.yaml") << recordOf(args);
  std::cerr << fmt::format("tmprl: reproducing the paper on {} ({}) with {} threads\n", world_name,
                           quick ? "quick" : "full", threads);
  nlohmann::json timing;
  {
    nlohmann::json s = {{"world", sc.world},
                        {"start", sc.start},
                        {"target", sc.target},
                        {"main_config", sc.main_config},
                        {"transfer", !sc.transfer_config.empty()}};
    for (const auto& p : sc.plans) s["plans"][p.name.substr(0, p.name.find(" ("))] = p.doors;
    std::ofstream(out / "scenario.json") << s.dump(2) << '\n';
  }

  // Table 2 in physics.
  const world::WorldSpec world = world::loadWorld(world::resolveWorldPath(sc.world));
  const int executions = quick ? 6 : 30;
  nlohmann::json table = nlohmann::json::array();
  render::TopDownScene map;
  map.world = &world;
  map.title = sc.world + ": the three competitive plans (first executions)";
  const auto t_table = std::chrono::steady_clock::now();
  for (const auto& p : sc.plans) {
    const auto m = learning::measurePlan(world, p.actions(), sc.start, executions, 2019);
    table.push_back({{"plan", p.name},
                     {"actions", m.plan},
                     {"n_actions", m.actions},
                     {"motion_m", m.motion_length},
                     {"executions", m.executions},
                     {"successes", m.successes},
                     {"time_mean_s", m.time_mean},
                     {"time_sd_s", m.time_sd},
                     {"paper_n_actions", p.paper_actions},
                     {"paper_motion_m", p.paper_motion_m},
                     {"paper_time_s", p.paper_time_s}});
    render::LabelledPath t;
    t.label = fmt::format("{}: {:.1f} m, {:.1f} s", p.name, m.motion_length, m.time_mean);
    t.points = world::positions(m.first_drive);
    map.trajectories.push_back(t);
    std::cerr << fmt::format("tmprl: {}: {:.1f} m, {:.1f} +- {:.1f} s over {} executions\n", p.name,
                             m.motion_length, m.time_mean, m.time_sd, m.successes);
  }
  timing["table2_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_table).count();
  std::ofstream(out / "table2.json") << table.dump(2) << '\n';
  {
    render::Renderer r(world.name == "office" ? 1200 : 1600, 800);
    map.door_open.assign(world.doors.size(), true);
    render::writePng((out / "images" / "plans.png").string(), r.topDown(map));
  }

  // The main experiment, and the transfer experiment kept and from scratch.
  std::string main = readText(fs::path(dataDirectory()) / "experiments" / sc.main_config);
  if (quick) main = setKey(setKey(main, "runs", 6), "episodes", 25);
  timing["main_s"] = runConfig(main, "main", out, threads, resume);
  {
    // One episode per agent to watch: the last of run 0, as a video (10x) and a viewer page.
    const auto t_replays = std::chrono::steady_clock::now();
    writeAgentReplays(learning::loadExperimentConfig((out / "main" / "config.yaml").string()), out / "main",
                      out, threads);
    timing["replays_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_replays).count();
  }
  if (!sc.transfer_config.empty()) {
    std::string transfer = readText(fs::path(dataDirectory()) / "experiments" / sc.transfer_config);
    if (quick) {
      transfer = setKey(transfer, "runs", 4);
      transfer = std::regex_replace(transfer, std::regex("episodes: 15"), "episodes: 8");
    }
    const std::string scratch =
        std::regex_replace(transfer, std::regex("keep_values: true"), "keep_values: false");
    timing["transfer_kept_s"] = runConfig(transfer, "transfer_kept", out, threads, resume);
    timing["transfer_scratch_s"] = runConfig(scratch, "transfer_scratch", out, threads, resume);
  }
  timing["quick"] = quick;
  timing["threads"] = threads;
  for (const auto& [name, value] : learning::buildInfo()) timing["build"][name] = value;
  timing["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ofstream(out / "timing.json") << timing.dump(2) << '\n';

  // The report, with its plots.
  const std::string cmd =
      fmt::format("/usr/bin/python3 '{}/tools/paper_report.py' '{}'", dataDirectory(), out.string());
  if (std::system(cmd.c_str()) != 0) throw ExitError(1, "the report script failed: " + cmd);
}

}  // namespace

void addReproduceCommand(CLI::App& app) {
  auto a = std::make_shared<ReproduceArgs>();
  auto* cmd = app.add_subcommand("reproduce", "Run the paper's experiments in physics and write report.md");
  cmd->add_option("--world", a->world,
                  "The paper's scenario on: office (our layout) or bwi-3ne (the paper's real floor)")
      ->check(CLI::IsMember({"office", "bwi-3ne"}));
  cmd->add_flag("--quick", a->quick, "A reduced version that finishes in about a minute");
  cmd->add_option("--out", a->out, "Output folder")->required();
  cmd->add_option("--threads", a->threads, "Runs in parallel (default: the machine's cores)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--resume", a->resume,
                "Keep the finished runs of an interrupted reproduction and run the rest");
  cmd->add_flag("--force", a->force, "Replace the results in --out, once the new ones are complete");
  cmd->callback([a] {
    learning::ResultsFolder folder(a->out, "reproduce.yaml", recordOf(*a),
                                   existingResults(a->resume, a->force));
    reproduce(*a, folder.writeTo());
    folder.commit();
    std::cout << (fs::path(a->out) / "report.md").string() << '\n';
  });
}

}  // namespace tmprl::cli
