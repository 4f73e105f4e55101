// tmprl bench NAME: runs one benchmark and prints one JSON object of figures on stdout,
// and writes the same object to --out when given.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include "bench/bench.hpp"
#include "commands.hpp"

namespace tmprl::cli {

nlohmann::json machineInfo() {
  char host[256] = {0};
  gethostname(host, sizeof(host) - 1);
  std::string cpu = "unknown";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  return {{"host", host}, {"cpu", cpu}, {"cores", std::thread::hardware_concurrency()}};
}

void addBenchCommand(CLI::App& app) {
  using Bench = nlohmann::json (*)(const BenchOptions&);
  static const std::map<std::string, Bench> benches = {
      {"sim", benchSim},       {"plan", benchPlan},
      {"nav", benchNav},       {"experiment", benchExperiment},
      {"render", benchRender}, {"realmap", benchRealmap},
      {"soak", benchSoak},     {"crowd", benchCrowd},
      {"fleet", benchFleet},   {"floor", benchFloor},
      {"replay", benchReplay}, {"segmentation", benchSegmentation},
      {"wait", benchWait}};
  auto* cmd = app.add_subcommand("bench", "Run one benchmark and print its figures as JSON");
  auto name = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto options = std::make_shared<BenchOptions>();
  std::vector<std::string> names;
  for (const auto& kv : benches) names.push_back(kv.first);
  cmd->add_option("name", *name, "Benchmark to run")->required()->check(CLI::IsMember(names));
  cmd->add_option("dir", options->dir, "A folder of inputs (bench segmentation: maps with ground truth)");
  cmd->add_option("--world", options->world, "World to run in (default: the benchmark's own)");
  cmd->add_option("--scale", options->scale, "Multiplies the amount of work; below 1 for a smoke run")
      ->check(CLI::Range(0.001, 1000.0));
  cmd->add_option("--seed", options->seed, "Seed of the run");
  cmd->add_option("--out", *out, "Also write the JSON figures to this file");
  cmd->callback([name, out, options] {
    nlohmann::json figures = benches.at(*name)(*options);
    figures["bench"] = *name;
    figures["machine"] = machineInfo();
    const std::string text = figures.dump(2);
    std::cout << text << '\n';
    if (!out->empty()) {
      const std::filesystem::path path(*out);
      if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
      std::ofstream file(path);
      file << text << '\n';
      if (!file) throw ExitError(1, "cannot write " + *out);
    }
  });
}

}  // namespace tmprl::cli
