// tmprl slurm CONFIG --out DIR --shards N [--partition P] [--time T] [--cpus C] [--submit]
//   [--tasks LIST] [--hold]
// An experiment as a Slurm job array: task i runs `tmprl experiment CONFIG --shard i/N` into
// DIR/shards/i, and a job that waits for the whole array runs `tmprl merge`, so DIR ends up
// with exactly what one single-machine run writes. Failed tasks are resubmitted alone with
// --submit --tasks LIST (each task runs with --resume, so a killed one continues).
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "tmprl/learning/experiment_config.hpp"

namespace tmprl::cli {
namespace {

namespace fs = std::filesystem;

struct SlurmOptions {
  std::string config, out, partition, time, tasks, program;
  int shards = 1, cpus = 1;
  bool submit = false, hold = false;
};

// Single quotes for a POSIX shell.
std::string sh(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void writeScript(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f) throw ExitError(1, "cannot write " + tmp.string());
  }
  fs::permissions(tmp, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
  fs::rename(tmp, path);
}

// Runs `sbatch --parsable ARGS`, returning the job id it prints.
std::string sbatch(const std::string& args) {
  const std::string cmd = "sbatch --parsable " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) throw ExitError(1, "cannot run sbatch");
  std::string out;
  char buf[256];
  while (fgets(buf, sizeof buf, pipe)) out += buf;
  const int status = pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (status != 0 || out.empty())
    throw ExitError(1, "sbatch failed (" + cmd + "): " + (out.empty() ? "no output" : out));
  // --parsable prints "jobid" or "jobid;cluster"; anything else on earlier lines is a warning.
  const auto nl = out.rfind('\n');
  std::string id = nl == std::string::npos ? out : out.substr(nl + 1);
  id = id.substr(0, id.find(';'));
  return id;
}

void slurm(const SlurmOptions& o) {
  if (o.shards < 1) throw ExitError(2, "--shards must be at least 1");
  // The config is validated here, before anything is queued.
  const auto config = learning::loadExperimentConfig(o.config);
  (void)config;
  const fs::path out = fs::absolute(o.out).lexically_normal();
  const fs::path dir = out / "slurm";
  fs::create_directories(dir / "logs");
  fs::create_directories(out / "shards");
  const std::string program = o.program.empty() ? fs::read_symlink("/proc/self/exe").string() : o.program;
  const std::string cfg = fs::absolute(o.config).lexically_normal().string();
  const std::string name = "tmprl-" + fs::path(o.config).stem().string();

  std::string head = "#!/bin/bash\n";
  head += "#SBATCH --cpus-per-task=" + std::to_string(o.cpus) + "\n";
  if (!o.partition.empty()) head += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time.empty()) head += "#SBATCH --time=" + o.time + "\n";

  std::string array = head;
  array += fmt::format("#SBATCH --job-name={}\n#SBATCH --array=0-{}\n#SBATCH --output={}/logs/task-%a.out\n",
                       name, o.shards - 1, dir.string());
  array +=
      "# Written by `tmprl slurm`: one shard of the experiment per array task. --resume lets a\n"
      "# resubmitted task finish the jobs a killed one left, and skip the ones it finished.\n";
  array += "set -euo pipefail\ni=${SLURM_ARRAY_TASK_ID:?run this script with sbatch}\n";
  array += fmt::format(
      "exec {} experiment {} --out {}/\"$i\" --shard \"$i\"/{} --threads \"${{SLURM_CPUS_PER_TASK:-1}}\" "
      "--resume\n",
      sh(program), sh(cfg), sh((out / "shards").string()), o.shards);
  writeScript(dir / "array.sbatch", array);

  std::string merge = head;
  merge +=
      fmt::format("#SBATCH --job-name={}-merge\n#SBATCH --output={}/logs/merge.out\n", name, dir.string());
  merge +=
      "# Written by `tmprl slurm`: joins the shards into what one unsharded run writes. It refuses\n"
      "# an incomplete or mismatched set of shards.\nset -euo pipefail\n";
  merge += "exec " + sh(program) + " merge";
  for (int i = 0; i < o.shards; ++i) merge += " " + sh((out / "shards" / std::to_string(i)).string());
  merge += " --out " + sh(out.string()) + "\n";
  writeScript(dir / "merge.sbatch", merge);

  std::cout << fmt::format("{}\n{}\n", (dir / "array.sbatch").string(), (dir / "merge.sbatch").string());
  if (!o.submit) {
    std::cout << fmt::format("submit with: tmprl slurm {} --out {} --shards {} --submit\n", o.config, o.out,
                             o.shards);
    return;
  }
  std::string args = o.hold ? "--hold " : "";
  if (!o.tasks.empty()) args += "--array=" + sh(o.tasks) + " ";
  const std::string array_id = sbatch(args + sh((dir / "array.sbatch").string()));
  // afterok: the merge runs once every task of this submission succeeded; if one fails, Slurm
  // cancels the merge rather than leaving it pending, and the task is resubmitted with --tasks.
  const std::string merge_id = sbatch("--dependency=afterok:" + array_id + " --kill-on-invalid-dep=yes " +
                                      sh((dir / "merge.sbatch").string()));
  std::ofstream(dir / "jobs.txt", std::ios::app)
      << fmt::format("array {} tasks {} merge {}\n", array_id, o.tasks.empty() ? "all" : o.tasks, merge_id);
  std::cout << fmt::format("array job {} (tasks {}), merge job {}\n", array_id,
                           o.tasks.empty() ? fmt::format("0-{}", o.shards - 1) : o.tasks, merge_id);
}

}  // namespace

void addSlurmCommand(CLI::App& app) {
  auto o = std::make_shared<SlurmOptions>();
  auto* cmd =
      app.add_subcommand("slurm", "Write (and submit) an experiment as a Slurm job array with a merge job");
  cmd->add_option("config", o->config, "Experiment config")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output folder: shards in OUT/shards/, the merged result in OUT")
      ->required();
  cmd->add_option("--shards", o->shards, "Array tasks, one shard each")
      ->required()
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--partition", o->partition, "Slurm partition");
  cmd->add_option("--time", o->time, "Slurm time limit per task, e.g. 02:00:00");
  cmd->add_option("--cpus", o->cpus, "CPUs per task (threads of each shard)")->check(CLI::Range(1, 256));
  cmd->add_flag("--submit", o->submit, "Submit the array and the merge job, and print their ids");
  cmd->add_option("--tasks", o->tasks,
                  "With --submit: only these array tasks, e.g. 2 or 1,4-5 (resubmitting failed ones)");
  cmd->add_flag("--hold", o->hold, "With --submit: submit the array held (release with scontrol release)");
  cmd->add_option("--program", o->program, "tmprl program the tasks run (default: this one)");
  cmd->callback([o] { slurm(*o); });
}

}  // namespace tmprl::cli
