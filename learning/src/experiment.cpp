#include "tmprl/learning/experiment.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "tmprl/planning/symbolic_domain.hpp"
#include "tmprl/render/renderer.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/world_loader.hpp"
#include "tmprl/world/yaml_reader.hpp"

namespace tmprl::learning {
namespace fs = std::filesystem;

namespace {

const char* kEpisodeHeader =
    "agent,run,episode,task,seed,reward,sim_time,success,plan,n_actions,motion_length,explored,quality,tmp_iterations";
const char* kActionHeader = "agent,run,episode,step,action,outcome,success,reward,sim_time,distance";

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Writes `text` to `path` through a temporary file and a rename, so a reader (or a kill) never
// sees half a file.
void writeAtomically(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// Lines of a part file after its header.
std::vector<std::string> dataLines(const fs::path& p) {
  std::vector<std::string> lines;
  std::ifstream in(p);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header) {
      header = false;
      continue;
    }
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

std::string jobName(const ExperimentConfig& c, int job) {
  const int agent = job / c.runs, run = job % c.runs;
  return fmt::format("job{:04d}-{}-run{:03d}", job, toString(c.agents[agent]), run);
}

// --- config ----------------------------------------------------------------------------------

void readLearning(world::yaml::Context& ctx, const YAML::Node& node, ExperimentConfig& c) {
  world::yaml::MapReader m(ctx, node, "learning");
  if (!m.valid()) return;
  m.readPositive("alpha", c.agent.learning.alpha);
  m.readPositive("beta", c.agent.learning.beta);
  m.readPositive("epsilon", c.agent.epsilon, false, /*allow_zero=*/true);
  m.read("horizon", c.agent.horizon);
  m.readPositive("nominal_speed", c.agent.nominal_speed);
  m.read("failure_reward", c.execution.failure_reward);
  m.read("motion_failure_reward", c.agent.motion_failure_reward);
  m.readPositive("door_timeout", c.execution.door_timeout);
  if (const YAML::Node u = m.get("motion_units"); u.IsDefined()) {
    const auto s = world::yaml::toString(ctx, u, m.pathOf("motion_units"));
    if (s && *s == "metres") c.agent.motion_units = MotionUnits::Metres;
    else if (s && *s == "seconds") c.agent.motion_units = MotionUnits::Seconds;
    else if (s) ctx.error(u, m.pathOf("motion_units"), "motion_units must be 'metres' or 'seconds', not '" + *s + "'");
  }
  if (c.agent.epsilon > 1.0) ctx.error(m.get("epsilon"), m.pathOf("epsilon"), "epsilon must be in [0, 1]");
  if (c.agent.learning.alpha > 1.0) ctx.error(m.get("alpha"), m.pathOf("alpha"), "alpha must be in (0, 1]");
  if (c.agent.learning.beta > 1.0) ctx.error(m.get("beta"), m.pathOf("beta"), "beta must be in (0, 1]");
  m.finish();
}

}  // namespace

std::vector<ScheduleItem> ExperimentConfig::effectiveSchedule() const {
  if (!schedule.empty()) return schedule;
  ScheduleItem only;
  only.task = tasks.empty() ? "" : tasks.front().name;
  only.episodes = episodes;
  return {only};
}

int ExperimentConfig::episodesPerRun() const {
  int n = 0;
  for (const auto& s : effectiveSchedule()) n += s.episodes;
  return n;
}

ExperimentConfig parseExperimentConfig(const std::string& text, const std::string& file_name) {
  world::yaml::Context ctx(file_name);
  ExperimentConfig c;
  c.source_file = file_name;
  c.source_text = text;
  const YAML::Node root = ctx.parse(text);
  ctx.throwIfFailed();
  world::yaml::MapReader m(ctx, root, "");
  if (!m.valid()) ctx.throwIfFailed();
  m.read("world", c.world, /*required=*/true);
  m.read("runs", c.runs);
  m.read("episodes", c.episodes);
  if (const YAML::Node s = m.get("seed"); s.IsDefined()) {
    try {
      c.seed = s.as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      ctx.error(s, "seed", "seed must be a non-negative integer");
    }
  }
  m.read("planner", c.planner);
  if (c.planner != "native" && c.planner != "clingo")
    ctx.error(m.get("planner"), "planner", "planner must be 'native' or 'clingo', not '" + c.planner + "'");
  if (c.runs < 1) ctx.error(m.get("runs"), "runs", "runs must be at least 1");
  if (c.episodes < 1) ctx.error(m.get("episodes"), "episodes", "episodes must be at least 1");

  if (const YAML::Node agents = m.get("agents"); agents.IsDefined()) {
    c.agents.clear();
    if (!agents.IsSequence()) ctx.error(agents, "agents", "agents must be a list such as [tmp, tp-rl, tmp-rl]");
    else
      for (std::size_t i = 0; i < agents.size(); ++i) {
        const auto name = world::yaml::toString(ctx, agents[i], world::yaml::indexPath("agents", i));
        if (!name) continue;
        if (const auto k = parseAgent(*name)) c.agents.push_back(*k);
        else ctx.error(agents[i], world::yaml::indexPath("agents", i), "unknown agent '" + *name + "' (expected tmp, tp-rl or tmp-rl)");
      }
    if (agents.IsSequence() && agents.size() == 0) ctx.error(agents, "agents", "agents is empty");
  }
  const YAML::Node tasks = m.require("tasks");
  if (tasks.IsDefined()) {
    if (!tasks.IsSequence() || tasks.size() == 0) ctx.error(tasks, "tasks", "tasks must be a non-empty list of {name, from, to}");
    else
      for (std::size_t i = 0; i < tasks.size(); ++i) {
        world::yaml::MapReader t(ctx, tasks[i], world::yaml::indexPath("tasks", i));
        if (!t.valid()) continue;
        TaskSpec spec;
        spec.where = t.where();
        t.read("from", spec.from, true);
        t.read("to", spec.to, true);
        spec.name = spec.from + "->" + spec.to;
        t.read("name", spec.name);
        t.finish();
        for (const auto& other : c.tasks)
          if (other.name == spec.name) ctx.error(spec.where, t.path(), "duplicate task name '" + spec.name + "'");
        c.tasks.push_back(spec);
      }
  }
  if (const YAML::Node sched = m.get("schedule"); sched.IsDefined()) {
    if (!sched.IsSequence()) ctx.error(sched, "schedule", "schedule must be a list of {task, episodes, keep_values}");
    else
      for (std::size_t i = 0; i < sched.size(); ++i) {
        world::yaml::MapReader s(ctx, sched[i], world::yaml::indexPath("schedule", i));
        if (!s.valid()) continue;
        ScheduleItem item;
        item.where = s.where();
        s.read("task", item.task, true);
        s.read("episodes", item.episodes, true);
        s.read("keep_values", item.keep_values);
        s.finish();
        if (item.episodes < 1) ctx.error(item.where, s.path(), "episodes must be at least 1");
        const bool known = std::any_of(c.tasks.begin(), c.tasks.end(), [&](const TaskSpec& t) { return t.name == item.task; });
        if (!known && !item.task.empty()) ctx.error(s.get("task"), s.pathOf("task"), "unknown task '" + item.task + "'");
        c.schedule.push_back(item);
      }
  }
  if (const YAML::Node l = m.get("learning"); l.IsDefined()) readLearning(ctx, l, c);
  m.finish();
  ctx.throwIfFailed();

  // The world, and the tasks against it.
  fs::path world_path = c.world;
  if (world_path.is_relative() && !fs::exists(world_path)) {
    const fs::path beside = fs::path(file_name).parent_path() / c.world;
    world_path = fs::exists(beside) ? beside : world::resolveWorldPath(c.world);
  }
  c.world = world_path.string();
  const world::WorldSpec w = world::loadWorld(c.world);
  for (const auto& t : c.tasks) {
    if (w.landmarkIndex(t.from) < 0)
      ctx.error(t.where, "tasks", "task '" + t.name + "': unknown landmark '" + t.from + "' in world '" + w.name + "'");
    if (w.regionIndex(t.to) < 0)
      ctx.error(t.where, "tasks", "task '" + t.name + "': unknown region '" + t.to + "' in world '" + w.name + "'");
  }
  ctx.throwIfFailed();
  return c;
}

ExperimentConfig loadExperimentConfig(const std::string& path) {
  std::string text;
  if (std::string why = world::readInputFile(path, "experiment config", text); !why.empty())
    throw world::LoadError({world::Diagnostic{{path, 0, 0}, why, ""}});
  return parseExperimentConfig(text, path);
}

// --- one job: one agent's one run --------------------------------------------------------------

namespace {

struct Shared {
  const ExperimentConfig& config;
  world::WorldSpec spec;
  planning::SymbolicDomain domain;
  const std::atomic<bool>* stop = nullptr;
  explicit Shared(const ExperimentConfig& c) : config(c), spec(world::loadWorld(c.world)), domain(spec) {}
};

std::string planText(const planning::SymbolicDomain& d, const planning::Plan& p) {
  std::string s;
  for (const auto& step : p.steps) s += (s.empty() ? "" : " ") + d.actionName(step.action);
  return s;
}

std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.4f}", v);
}

// Motion length of a plan's navigation actions, as the inner loop would evaluate them.
double motionLength(const planning::SymbolicDomain& d, planning::MotionPlanner& motion, const planning::Plan& plan,
                    const planning::SymbolicState& start) {
  double total = 0.0;
  planning::SymbolicState s = start;
  for (const auto& step : plan.steps) {
    const auto next = d.apply(s, step.action);
    if (!next) break;
    if (step.action.isNavigation()) total += navigationMotionLength(d, motion, s.key(), step.action, next->key());
    s = *next;
  }
  return total;
}

class PartWriter {
 public:
  PartWriter(const fs::path& dir, const std::string& name)
      : episodes_(dir / (name + ".episodes.csv"), std::ios::trunc), actions_(dir / (name + ".actions.csv"), std::ios::trunc) {
    episodes_ << kEpisodeHeader << '\n';
    actions_ << kActionHeader << '\n';
    flush();
  }
  std::ofstream& episodes() { return episodes_; }
  std::ofstream& actions() { return actions_; }
  void flush() {
    episodes_.flush();
    actions_.flush();
    if (!episodes_ || !actions_) throw std::runtime_error("cannot write the experiment's part files");
  }

 private:
  std::ofstream episodes_, actions_;
};

// Runs one job into its part files; returns the episodes done. Stops early (without the done
// marker) when `budget` runs out.
int runJob(const Shared& sh, int job, planning::MotionPlanner& motion, const fs::path& parts, std::atomic<int>& budget,
           std::atomic<int>& episodes_done) {
  const ExperimentConfig& c = sh.config;
  const AgentKind kind = c.agents[job / c.runs];
  const int run = job % c.runs;
  const std::string name = jobName(c, job);
  const std::string agent_name = toString(kind);
  PartWriter out(parts, name);

  auto planner = c.planner == "clingo" ? planning::makeClingoPlanner(sh.domain) : planning::makeNativePlanner(sh.domain);
  sim::World world(sh.spec, c.seed);
  Executor executor(world, motion, sh.domain, c.execution);
  AgentParams params = c.agent;
  Agent agent(kind, sh.domain, *planner, kind == AgentKind::TpRl ? nullptr : &motion, params,
              sim::Rng(sim::deriveSeed(c.seed, fmt::format("explore/{}/{}", agent_name, run))));
  const std::uint64_t episode_base = sim::deriveSeed(c.seed, "episode");

  const fs::path trajectories = parts.parent_path() / "trajectories";
  fs::create_directories(trajectories);
  std::vector<planning::TrajectorySample> samples;
  executor.record(&samples);
  std::set<std::string> plans_seen;

  int episode = 0;
  const auto schedule = c.effectiveSchedule();
  for (std::size_t si = 0; si < schedule.size(); ++si) {
    const ScheduleItem& item = schedule[si];
    const auto& ts = *std::find_if(c.tasks.begin(), c.tasks.end(), [&](const TaskSpec& t) { return t.name == item.task; });
    Task task{ts.name, sh.spec.landmarkIndex(ts.from), sh.spec.regionIndex(ts.to)};
    if (si > 0 && !item.keep_values) agent.resetValues();
    for (int e = 0; e < item.episodes; ++e, ++episode) {
      if (budget.fetch_sub(1) <= 0) return episode;  // killed, for the resume tests
      if (sh.stop && sh.stop->load()) return episode;  // asked to stop: --resume goes on from here
      const std::uint64_t seed = sim::deriveSeed(episode_base, static_cast<std::uint64_t>(run) * 1000000u + episode);
      world.reset(seed);
      world.teleportRobot(sh.spec.landmarks[task.from_landmark].pose);

      const EpisodePlan ep = agent.plan(task);
      samples.clear();
      samples.push_back({world.time(), world.robotPose()});
      planning::SymbolicState s = sh.domain.initialState(task.from_landmark);
      double reward = 0.0;
      bool success = !ep.plan.empty();
      if (ep.plan.empty()) reward = c.execution.failure_reward;
      for (std::size_t k = 0; k < ep.plan.steps.size(); ++k) {
        const planning::Action& a = ep.plan.steps[k].action;
        const ActionOutcome o = executor.execute(s, a);
        const planning::SymbolicState next = *sh.domain.apply(s, a);
        const bool terminal = !o.success || next.in == task.goal_region || k + 1 == ep.plan.steps.size();
        agent.observe(s.key(), a, o.reward, next.key(), terminal);
        reward += o.reward;
        out.actions() << fmt::format("{},{},{},{},{},{},{},{},{},{}\n", agent_name, run, episode, k,
                                     sh.domain.actionName(a), o.outcome, o.success ? 1 : 0, num(o.reward),
                                     num(o.sim_time), num(o.distance));
        if (!o.success) {
          success = false;
          break;
        }
        s = next;
      }
      success = success && s.in == task.goal_region;
      out.episodes() << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", agent_name, run, episode, task.name,
                                    seed, num(reward), num(world.time()), success ? 1 : 0, planText(sh.domain, ep.plan),
                                    ep.plan.size(), num(motionLength(sh.domain, motion, ep.plan, sh.domain.initialState(task.from_landmark))),
                                    ep.explored ? 1 : 0, num(ep.plan.quality), ep.tmp_iterations);
      out.flush();
      // The drive of each plan's first execution in this job, and of the job's last episode.
      const std::string plan_text = planText(sh.domain, ep.plan);
      if (plans_seen.insert(plan_text).second || episode + 1 == c.episodesPerRun()) {
        world::writeTrajectoryCsv((trajectories / fmt::format("{}-ep{:04d}.csv", name, episode)).string(), samples);
      }
      ++episodes_done;
    }
  }
  std::ofstream(parts / (name + ".done")) << episode << '\n';
  return episode;
}

// --- assembling results ------------------------------------------------------------------------

struct EpisodeFields {
  std::string agent, task, plan;
  int run = 0, episode = 0;
  double reward = 0.0, sim_time = 0.0;
  bool success = false;
};

EpisodeFields parseEpisode(const std::string& line) {
  const auto f = splitCsv(line);
  EpisodeFields e;
  if (f.size() < 14) throw std::runtime_error("malformed episode row: " + line);
  e.agent = f[0];
  e.run = std::stoi(f[1]);
  e.episode = std::stoi(f[2]);
  e.task = f[3];
  e.reward = std::stod(f[5]);
  e.sim_time = std::stod(f[6]);
  e.success = f[7] == "1";
  e.plan = f[8];
  return e;
}

// Convergence of one run on one task segment: the first episode from which the executed plan
// never changes again, if that holds for at least the last min(3, length) episodes.
std::optional<int> convergence(const std::vector<std::string>& plans, int first_episode) {
  if (plans.empty()) return std::nullopt;
  std::size_t from = plans.size() - 1;
  while (from > 0 && plans[from - 1] == plans.back()) --from;
  const std::size_t run_length = plans.size() - from;
  if (run_length < std::min<std::size_t>(3, plans.size())) return std::nullopt;
  return first_episode + static_cast<int>(from);
}

nlohmann::json summarize(const ExperimentConfig& c, const std::vector<EpisodeFields>& rows) {
  nlohmann::json agents = nlohmann::json::object();
  const auto schedule = c.effectiveSchedule();
  for (AgentKind kind : c.agents) {
    const std::string name = toString(kind);
    std::map<int, std::vector<const EpisodeFields*>> by_episode;
    std::map<int, std::vector<const EpisodeFields*>> by_run;
    for (const auto& r : rows)
      if (r.agent == name) {
        by_episode[r.episode].push_back(&r);
        by_run[r.run].push_back(&r);
      }
    nlohmann::json episodes = nlohmann::json::array();
    for (const auto& [e, list] : by_episode) {
      double mean = 0.0;
      int successes = 0;
      double time = 0.0;
      std::map<std::string, int> plans;
      for (const auto* r : list) {
        mean += r->reward;
        time += r->sim_time;
        successes += r->success;
        ++plans[r->plan];
      }
      mean /= list.size();
      double var = 0.0;
      for (const auto* r : list) var += (r->reward - mean) * (r->reward - mean);
      const double sd = list.size() > 1 ? std::sqrt(var / (list.size() - 1)) : 0.0;
      episodes.push_back({{"episode", e},
                          {"task", list.front()->task},
                          {"runs", list.size()},
                          {"reward_mean", mean},
                          {"reward_sd", sd},
                          {"sim_time_mean", time / list.size()},
                          {"success_rate", static_cast<double>(successes) / list.size()},
                          {"plans", plans}});
    }
    nlohmann::json segments = nlohmann::json::array();
    int first = 0;
    for (const auto& item : schedule) {
      std::vector<double> conv;
      int converged = 0, runs = 0;
      for (const auto& [run, list] : by_run) {
        std::vector<std::string> plans;
        for (const auto* r : list)
          if (r->episode >= first && r->episode < first + item.episodes) plans.push_back(r->plan);
        if (plans.empty()) continue;
        ++runs;
        if (const auto e = convergence(plans, first)) {
          ++converged;
          conv.push_back(*e);
        }
      }
      std::sort(conv.begin(), conv.end());
      nlohmann::json seg = {{"task", item.task}, {"first_episode", first}, {"episodes", item.episodes},
                            {"runs", runs}, {"runs_converged", converged}};
      if (!conv.empty()) {
        double m = 0.0;
        for (double v : conv) m += v;
        seg["convergence_episode_mean"] = m / conv.size();
        seg["convergence_episode_median"] =
            conv.size() % 2 ? conv[conv.size() / 2] : 0.5 * (conv[conv.size() / 2 - 1] + conv[conv.size() / 2]);
      } else {
        seg["convergence_episode_mean"] = nullptr;
        seg["convergence_episode_median"] = nullptr;
      }
      segments.push_back(seg);
      first += item.episodes;
    }
    agents[name] = {{"episodes", episodes}, {"segments", segments}};
  }
  return {{"world", c.world},
          {"runs", c.runs},
          {"episodes_per_run", c.episodesPerRun()},
          {"seed", c.seed},
          {"motion_units", toString(c.agent.motion_units)},
          {"alpha", c.agent.learning.alpha},
          {"beta", c.agent.learning.beta},
          {"epsilon", c.agent.epsilon},
          {"convergence", "first episode from which a run's executed plan never changes again within the task "
                          "segment, provided it holds for at least the segment's last min(3, length) episodes"},
          {"agents", agents}};
}

// Writes episodes.csv, actions.csv and summary.json in canonical order from the finished jobs'
// part files (in any of `part_dirs`).
// A file written under a temporary name and renamed into place on commit(), streamed so that
// the whole text is never held in memory.
class AtomicFile {
 public:
  explicit AtomicFile(fs::path path) : path_(std::move(path)), tmp_(path_.string() + ".tmp") {
    out_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw std::runtime_error("cannot write " + tmp_.string());
  }
  std::ofstream& stream() { return out_; }
  void commit() {
    out_.close();
    if (!out_) throw std::runtime_error("cannot write " + tmp_.string());
    fs::rename(tmp_, path_);
  }

 private:
  fs::path path_, tmp_;
  std::ofstream out_;
};

// Copies the data lines (all but the header) of a part file, handing each to `each`.
template <class F>
void streamDataLines(const fs::path& p, std::ofstream& to, F&& each) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line))
    if (!line.empty()) {
      to << line << '\n';
      each(line);
    }
}

// Writes episodes.csv, actions.csv and summary.json from the finished jobs' part files, in job
// order. Streamed line by line: memory stays flat however long the experiment (bench soak).
void assemble(const ExperimentConfig& c, const std::vector<fs::path>& part_dirs, const fs::path& out) {
  AtomicFile episodes(out / "episodes.csv"), actions(out / "actions.csv");
  episodes.stream() << kEpisodeHeader << '\n';
  actions.stream() << kActionHeader << '\n';
  std::vector<EpisodeFields> rows;
  for (int job = 0; job < c.jobs(); ++job) {
    const std::string name = jobName(c, job);
    for (const auto& dir : part_dirs) {
      if (!fs::exists(dir / (name + ".done"))) continue;
      streamDataLines(dir / (name + ".episodes.csv"), episodes.stream(),
                      [&](const std::string& line) { rows.push_back(parseEpisode(line)); });
      streamDataLines(dir / (name + ".actions.csv"), actions.stream(), [](const std::string&) {});
      break;
    }
  }
  episodes.commit();
  actions.commit();
  writeAtomically(out / "summary.json", summarize(c, rows).dump(2) + "\n");
}

class Progress {
 public:
  Progress(bool enabled, int total) : enabled_(enabled), total_(total), tty_(isatty(2)), start_(Clock::now()) {}
  void update(int done, int jobs_done, int jobs) {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double eta = done > 0 ? elapsed * (total_ - done) / done : 0.0;
    if (tty_) {
      const int width = 30, filled = total_ > 0 ? width * done / total_ : width;
      std::cerr << fmt::format("\r[{}{}] {}/{} episodes, {}/{} jobs, ETA {:.0f} s ", std::string(filled, '#'),
                               std::string(width - filled, '.'), done, total_, jobs_done, jobs, eta)
                << std::flush;
    } else if (jobs_done != last_jobs_) {
      std::cerr << fmt::format("tmprl: {}/{} jobs, {}/{} episodes, ETA {:.0f} s\n", jobs_done, jobs, done, total_, eta);
    }
    last_jobs_ = jobs_done;
  }
  void finish() {
    if (enabled_ && tty_) std::cerr << '\n';
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  int total_;
  bool tty_;
  Clock::time_point start_;
  std::mutex mutex_;
  int last_jobs_ = -1;
};

}  // namespace

ExperimentReport runExperiment(const ExperimentConfig& c, const RunOptions& options) {
  using Clock = std::chrono::steady_clock;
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

  Shared shared(c);
  shared.stop = options.stop;
  std::vector<int> jobs;
  ExperimentReport report;
  for (int job = options.shard; job < c.jobs(); job += options.shards) {
    if (options.resume && fs::exists(parts / (jobName(c, job) + ".done"))) {
      ++report.jobs_skipped;
      continue;
    }
    jobs.push_back(job);
  }

  std::atomic<int> next{0}, episodes_done{0}, jobs_done{0};
  std::atomic<int> budget{options.stop_after_episodes >= 0 ? options.stop_after_episodes : std::numeric_limits<int>::max()};
  std::mutex assemble_mutex;
  std::exception_ptr failure;
  std::vector<std::pair<std::string, double>> job_seconds(jobs.size());
  Progress progress(options.progress, static_cast<int>(jobs.size()) * c.episodesPerRun());
  const std::uint64_t motion_seed = sim::deriveSeed(c.seed, "motion");

  auto worker = [&] {
    // One motion planner per thread: its roadmap depends on the seed only, and its cost cache
    // returns what it would compute, so results do not depend on which thread runs a job.
    std::unique_ptr<planning::MotionPlanner> motion;
    for (;;) {
      const int i = next.fetch_add(1);
      if (i >= static_cast<int>(jobs.size())) return;
      try {
        if (!motion) motion = std::make_unique<planning::MotionPlanner>(shared.spec, motion_seed);
        const auto j0 = Clock::now();
        const int done = runJob(shared, jobs[i], *motion, parts, budget, episodes_done);
        job_seconds[i] = {jobName(c, jobs[i]), std::chrono::duration<double>(Clock::now() - j0).count()};
        if (done < c.episodesPerRun()) return;  // interrupted
        ++jobs_done;
        std::lock_guard<std::mutex> lock(assemble_mutex);
        assemble(c, {parts}, out);  // what is finished is on disk, in order, at every step
        progress.update(episodes_done, jobs_done, static_cast<int>(jobs.size()));
      } catch (...) {
        std::lock_guard<std::mutex> lock(assemble_mutex);
        if (!failure) failure = std::current_exception();
        next = static_cast<int>(jobs.size());
        return;
      }
    }
  };
  const int threads = std::max(1, std::min(options.threads, static_cast<int>(jobs.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  progress.finish();
  assemble(c, {parts}, out);
  if (failure) std::rethrow_exception(failure);

  report.jobs_run = jobs_done;
  report.episodes = episodes_done;
  report.interrupted = jobs_done < static_cast<int>(jobs.size());
  report.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  nlohmann::json timing = {{"wall_seconds", report.wall_seconds},
                           {"threads", threads},
                           {"shard", fmt::format("{}/{}", options.shard, options.shards)},
                           {"episodes", report.episodes},
                           {"episodes_per_second", report.episodes / std::max(report.wall_seconds, 1e-9)},
                           {"jobs", nlohmann::json::object()}};
  for (const auto& [name, secs] : job_seconds)
    if (!name.empty()) timing["jobs"][name] = secs;
  writeAtomically(out / "timing.json", timing.dump(2) + "\n");
  return report;
}

namespace {
// "through door_a, door_ab (6 actions)": how a plan gets where it goes.
std::string planLabel(const std::string& plan) {
  std::vector<std::string> through;
  std::istringstream in(plan);
  int n = 0;
  for (std::string action; in >> action; ++n)
    if (action.rfind("go_through(", 0) == 0) through.push_back(action.substr(11, action.size() - 12));
  std::string doors;
  for (const auto& d : through) doors += (doors.empty() ? "" : ", ") + d;
  return (doors.empty() ? std::string("no door") : "through " + doors) + fmt::format(" ({} actions)", n);
}
}  // namespace

std::vector<render::Trajectory> planTrajectories(const ExperimentConfig& c, const std::string& dir, AgentKind kind, int run) {
  const fs::path root = dir, trajectories = root / "trajectories";
  const std::string agent = toString(kind);
  const auto it = std::find(c.agents.begin(), c.agents.end(), kind);
  if (it == c.agents.end()) throw std::invalid_argument("the experiment has no agent " + agent);
  if (run < 0 || run >= c.runs) throw std::invalid_argument(fmt::format("the experiment has runs 0 to {}", c.runs - 1));
  const std::string job = jobName(c, static_cast<int>(it - c.agents.begin()) * c.runs + run);
  std::map<std::string, std::pair<int, int>> plans;  // plan -> (first episode, count)
  std::vector<std::string> order;
  for (const auto& line : dataLines(root / "episodes.csv")) {
    const EpisodeFields r = parseEpisode(line);
    if (r.agent != agent || r.run != run) continue;
    auto [entry, fresh] = plans.try_emplace(r.plan, r.episode, 0);
    if (fresh) order.push_back(r.plan);
    ++entry->second.second;
  }
  std::vector<render::Trajectory> out;
  for (const auto& plan : order) {
    const fs::path f = trajectories / fmt::format("{}-ep{:04d}.csv", job, plans[plan].first);
    if (!fs::exists(f)) continue;
    const int n = plans[plan].second;
    out.push_back({world::positions(world::readTrajectoryCsv(f.string())),
                   fmt::format("{}: {} episode{}", planLabel(plan), n, n == 1 ? "" : "s"), std::nullopt});
  }
  return out;
}

std::string trajectoryFile(const ExperimentConfig& c, const std::string& dir, AgentKind kind, int run, int episode) {
  const auto it = std::find(c.agents.begin(), c.agents.end(), kind);
  if (it == c.agents.end()) throw std::invalid_argument(std::string("the experiment has no agent ") + toString(kind));
  const std::string job = jobName(c, static_cast<int>(it - c.agents.begin()) * c.runs + run);
  return (fs::path(dir) / "trajectories" / fmt::format("{}-ep{:04d}.csv", job, episode)).string();
}

std::vector<std::string> renderExperimentImages(const ExperimentConfig& c, const std::string& dir) {
  const fs::path root = dir, images = root / "images";
  fs::create_directories(images);
  const world::WorldSpec spec = world::loadWorld(c.world);
  std::vector<EpisodeFields> rows;
  for (const auto& line : dataLines(root / "episodes.csv")) rows.push_back(parseEpisode(line));
  render::Renderer renderer(1024, 768);
  std::vector<std::string> written;
  std::string last_file;
  for (AgentKind kind : c.agents) {
    const std::string agent = toString(kind);
    const EpisodeFields* last = nullptr;
    for (const auto& r : rows)
      if (r.agent == agent && r.run == 0) last = &r;
    if (!last) continue;
    render::TopDownScene map;
    map.world = &spec;
    map.trajectories = planTrajectories(c, dir, kind, 0);
    map.title = fmt::format("{}: the {} distinct plans of run 0", agent, map.trajectories.size());
    const std::string plans_png = (images / (agent + "-plans.png")).string();
    render::writePng(plans_png, renderer.topDown(map));
    written.push_back(plans_png);

    const std::string last_traj = trajectoryFile(c, dir, kind, 0, last->episode);
    if (fs::exists(last_traj)) {
      const auto t = world::readTrajectoryCsv(last_traj);
      render::TopDownScene one;
      one.world = &spec;
      one.title = fmt::format("{}, run 0, episode {}: reward {:.1f}", agent, last->episode, last->reward);
      one.trajectories.push_back({world::positions(t), planLabel(last->plan), std::nullopt});
      if (!t.empty()) one.robot = t.back().pose;
      const std::string png = (images / (agent + "-last-episode.png")).string();
      render::writePng(png, renderer.topDown(one));
      written.push_back(png);
      last_file = last_traj;
    }
  }
  if (!last_file.empty()) {
    // A perspective snapshot halfway through the last agent's last episode.
    const auto t = world::readTrajectoryCsv(last_file);
    const double at = t.empty() ? 0.0 : 0.5 * t.back().t;
    std::unique_ptr<render::Mesh> mesh;
    if (!spec.robot.mesh.empty()) mesh = std::make_unique<render::Mesh>(render::loadMesh(spec.robot.mesh));
    render::PerspectiveScene snap;
    snap.world = &spec;
    snap.robot = world::poseAt(t, at);
    snap.robot_mesh = mesh.get();
    snap.trail = render::Trajectory{world::positions(t), "", std::nullopt};
    snap.title = fmt::format("t = {:.1f} s", at);
    const std::string png = (images / "snapshot.png").string();
    render::writePng(png, renderer.perspective(snap));
    written.push_back(png);
  }
  return written;
}

void mergeShards(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw std::invalid_argument("merge needs at least one folder");
  const std::string text = readFile(fs::path(dirs.front()) / "config.yaml");
  for (const auto& d : dirs)
    if (readFile(fs::path(d) / "config.yaml") != text)
      throw std::runtime_error("refusing to merge: " + d + " holds a different experiment config than " + dirs.front() +
                               " (another config, seed or world); shards of one experiment share one config");
  // The config as the first shard ran it; its world path was resolved there.
  ExperimentConfig c = parseExperimentConfig(text, (fs::path(dirs.front()) / "config.yaml").string());
  const fs::path out = out_dir, parts = out / "parts";
  std::vector<fs::path> part_dirs;
  for (const auto& d : dirs) part_dirs.push_back(fs::path(d) / "parts");
  // Every job must be finished in some folder before anything is written: a partial merge
  // would look like a result.
  std::vector<std::string> missing_jobs;
  for (int job = 0; job < c.jobs(); ++job) {
    const std::string name = jobName(c, job);
    if (std::none_of(part_dirs.begin(), part_dirs.end(), [&](const fs::path& pd) { return fs::exists(pd / (name + ".done")); }))
      missing_jobs.push_back(name);
  }
  if (!missing_jobs.empty()) {
    const std::size_t shown = std::min<std::size_t>(missing_jobs.size(), 5);
    throw std::runtime_error(fmt::format(
        "refusing to merge: {} of {} jobs are finished in none of the folders ({}{}); run or resubmit the shards "
        "that hold them (`--resume` finishes a killed one) and merge again",
        missing_jobs.size(), c.jobs(), fmt::join(missing_jobs.begin(), missing_jobs.begin() + shown, ", "),
        missing_jobs.size() > shown ? ", ..." : ""));
  }
  fs::create_directories(parts);
  fs::create_directories(out / "trajectories");
  for (const auto& d : dirs) {
    const fs::path t = fs::path(d) / "trajectories";
    if (fs::exists(t) && fs::absolute(t) != fs::absolute(out / "trajectories"))
      for (const auto& entry : fs::directory_iterator(t))
        fs::copy_file(entry.path(), out / "trajectories" / entry.path().filename(), fs::copy_options::overwrite_existing);
  }
  for (int job = 0; job < c.jobs(); ++job) {
    const std::string name = jobName(c, job);
    for (const auto& pd : part_dirs)
      if (fs::exists(pd / (name + ".done"))) {
        if (fs::absolute(pd) != fs::absolute(parts))
          for (const char* ext : {".episodes.csv", ".actions.csv", ".done"})
            fs::copy_file(pd / (name + ext), parts / (name + ext), fs::copy_options::overwrite_existing);
        break;
      }
  }
  writeAtomically(out / "config.yaml", text);
  assemble(c, {parts}, out);
}

}  // namespace tmprl::learning
