#include "job.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <stdexcept>

#include "tmprl/check.hpp"
#include "tmprl/learning/experiment.hpp"
#include "tmprl/learning/results.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/trajectory.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::learning {
namespace fs = std::filesystem;

namespace {

// Episode e of run r draws its world from index r * kRunSeedStride + e (docs/experiments.md).
constexpr std::uint64_t kRunSeedStride = 1000000u;

// The two part files of one job, with their headers, flushed after every episode.
class PartWriter {
 public:
  PartWriter(const fs::path& dir, const std::string& name)
      : episodes_(dir / (name + ".episodes.csv"), std::ios::trunc),
        actions_(dir / (name + ".actions.csv"), std::ios::trunc) {
    episodes_ << episodeCsvHeader() << '\n';
    actions_ << actionCsvHeader() << '\n';
    flush();
  }
  void write(const EpisodeRow& row) { episodes_ << toCsv(row) << '\n'; }
  void write(const ActionRow& row) { actions_ << toCsv(row) << '\n'; }
  void flush() {
    episodes_.flush();
    actions_.flush();
    if (!episodes_ || !actions_) throw std::runtime_error("cannot write the experiment's part files");
  }

 private:
  std::ofstream episodes_, actions_;
};

// Everything one job runs with.
struct Run {
  const JobContext& ctx;
  Agent& agent;
  Executor& executor;
  sim::World& world;
  planning::MotionPlanner& motion;
  PartWriter& out;
  std::string agent_name;
  int run = 0;
};

// One episode from the robot at the task's start: plan (line 4 of Algorithm 2), execute each
// action in physics, learn from every transition. Writes its action rows; returns its row.
EpisodeRow runEpisode(Run& r, const Task& task, int episode, std::uint64_t seed) {
  const JobContext& ctx = r.ctx;
  const EpisodePlan ep = r.agent.plan(task);
  planning::SymbolicState s = ctx.domain.initialState(task.from_landmark);
  EpisodeRow row;
  row.agent = r.agent_name;
  row.run = r.run;
  row.episode = episode;
  row.task = task.name;
  row.seed = seed;
  row.success = !ep.plan.empty();
  if (ep.plan.empty()) row.reward = ctx.config.execution.failure_reward;
  for (std::size_t k = 0; k < ep.plan.steps.size(); ++k) {
    const planning::Action& a = ep.plan.steps[k].action;
    const auto next = ctx.domain.apply(s, a);
    TMPRL_CHECK(next.has_value(),
                "the planner's plan has " + ctx.domain.actionName(a) + " where it does not apply");
    const ActionOutcome o = r.executor.execute(s, a);
    const bool terminal = !o.success() || next->in == task.goal_region || k + 1 == ep.plan.steps.size();
    r.agent.observe(s.key(), a, o.reward, next->key(), successor(terminal));
    row.reward += o.reward;
    r.out.write(ActionRow{r.agent_name, r.run, episode, static_cast<int>(k), ctx.domain.actionName(a),
                          o.status, o.reward, o.sim_time, o.distance});
    if (!o.success()) {
      row.success = false;
      break;
    }
    s = *next;
  }
  row.success = row.success && s.in == task.goal_region;
  row.sim_time = r.world.time();
  row.plan = planning::planText(ctx.domain, ep.plan);
  row.n_actions = static_cast<int>(ep.plan.size());
  row.motion_length =
      planMotionLength(ctx.domain, r.motion, ep.plan, ctx.domain.initialState(task.from_landmark));
  row.explored = ep.explored;
  row.quality = ep.plan.quality;
  row.tmp_iterations = ep.tmp_iterations;
  return row;
}

}  // namespace

std::uint64_t episodeSeed(std::uint64_t seed, int run, int episode) {
  return sim::deriveSeed(sim::deriveSeed(seed, "episode"), static_cast<std::uint64_t>(run) * kRunSeedStride +
                                                               static_cast<std::uint64_t>(episode));
}

std::uint64_t motionSeed(std::uint64_t seed) {
  return sim::deriveSeed(seed, "motion");
}

JobContext::JobContext(const ExperimentConfig& c)
    : config(c), spec(world::loadWorld(c.world)), domain(spec) {}

JobEnd runJob(const JobContext& ctx, int job, planning::MotionPlanner& motion, const fs::path& parts,
              std::atomic<int>& budget, std::atomic<int>& episodes_done) {
  const ExperimentConfig& c = ctx.config;
  const int agent_index = job / c.runs;
  const AgentKind kind = c.agents[agent_index];
  const int run = job % c.runs;
  const std::string name = c.jobName(job);
  const std::string agent_name = c.agentName(agent_index);
  PartWriter out(parts, name);

  auto planner = c.planner == "clingo" ? planning::makeClingoPlanner(ctx.domain)
                                       : planning::makeNativePlanner(ctx.domain);
  sim::World world(ctx.spec, c.seed);
  Executor executor(world, motion, ctx.domain, c.execution);
  AgentParams params = c.agent;
  params.time_buckets = c.time_buckets.at(agent_index);
  Agent agent(kind, ctx.domain, *planner, kind == AgentKind::TpRl ? nullptr : &motion, params,
              sim::Rng(sim::deriveSeed(c.seed, fmt::format("explore/{}/{}", agent_name, run))));
  Run r{ctx, agent, executor, world, motion, out, agent_name, run};

  const fs::path trajectories = parts.parent_path() / "trajectories";
  fs::create_directories(trajectories);
  world::Trajectory samples;
  executor.record(&samples);
  // Worlds with people record them beside the drives, for pictures at a moment.
  world::PeopleRecord people;
  const bool has_people = ctx.spec.hasPeople();
  if (has_people) executor.recordPeople(&people);
  std::set<std::string> plans_seen;
  // Recordings for tmprl replay: every episode is recorded in memory, the kept ones written.
  const fs::path recordings = parts.parent_path() / "recordings";
  Recorder recorder;
  if (c.record != "none") executor.recordTo(&recorder);

  int episode = 0;
  // One episode of `task` starting at `time_of_day` on `day`; `last` when it is the job's last.
  auto runOne = [&](const Task& task, double time_of_day, int day, auto is_last) {
    const std::uint64_t seed = episodeSeed(c.seed, run, episode);
    world.reset(seed, time_of_day);
    world.teleportRobot(ctx.spec.landmarks[task.from_landmark].pose);
    samples.clear();
    samples.push_back({world.time(), world.robotPose()});
    people.clear();
    if (has_people) executor.recordPeople(&people);  // from the episode's start
    if (c.record != "none")
      recorder.begin(world, fmt::format("{}, run {}, episode {}: {}", agent_name, run, episode, task.name));
    EpisodeRow row = runEpisode(r, task, episode, seed);
    row.day = day;
    row.time_of_day = time_of_day;
    out.write(row);
    out.flush();
    // The drive of each plan's first execution in this job, and of the job's last episode.
    const bool drawn = plans_seen.insert(row.plan).second || is_last(row);
    if (drawn) {
      const fs::path file = trajectories / fmt::format("{}-ep{:04d}.csv", name, episode);
      world::writeTrajectoryCsv(file.string(), samples);
      if (has_people) world::writePeopleCsv(peopleFile(file.string()), people);
    }
    // "drawn": the episodes the pictures draw, run 0's first execution of each plan and its last.
    if (c.record == "all" || (c.record == "drawn" && drawn && run == 0)) {
      recorder.end(world, row.success ? "success" : "failure");
      recorder.write(recordings / fmt::format("{}-ep{:04d}.rec", name, episode));
    }
    ++episodes_done;
    ++episode;
    return row;
  };
  auto stopNow = [&] {
    if (budget.fetch_sub(1) <= 0) return true;  // killed, for the resume tests
    return ctx.stop && ctx.stop->load();        // asked to stop: --resume goes on from here
  };
  auto taskOf = [&](const TaskSpec& ts) {
    return Task{ts.name, ctx.spec.landmarkIndex(ts.from), ctx.spec.regionIndex(ts.to)};
  };

  if (c.deployment.enabled) {
    // Working days: tasks drawn by weight one after another, each starting when the last ended
    // plus the gap; the same draws for every agent of a run (docs/deployment.md).
    const Deployment& d = c.deployment;
    sim::Rng draws(sim::deriveSeed(c.seed, fmt::format("deployment/{}", run)));
    double total_weight = 0.0;
    for (const auto& dt : d.tasks) total_weight += dt.weight;
    for (int day = 1; day <= d.days; ++day)
      for (double t = d.day_start; t < d.day_end;) {
        if (stopNow()) return {episode, false};
        double u = draws.uniform() * total_weight;
        std::size_t pick = 0;
        while (pick + 1 < d.tasks.size() && u >= d.tasks[pick].weight) u -= d.tasks[pick++].weight;
        const double gap = d.gap_max > d.gap_min ? draws.uniform(d.gap_min, d.gap_max) : d.gap_min;
        agent.setBucket(d.bucketOf(t, params.time_buckets));
        const EpisodeRow row = runOne(taskOf(c.tasks[d.tasks[pick].task]), t, day, [&](const EpisodeRow& e) {
          return day == d.days && t + e.sim_time + gap >= d.day_end;
        });
        t += row.sim_time + gap;
      }
  } else {
    const auto schedule = c.effectiveSchedule();
    const int total = c.episodesPerRun();
    for (std::size_t si = 0; si < schedule.size(); ++si) {
      const ScheduleItem& item = schedule[si];
      const auto& ts = *std::find_if(c.tasks.begin(), c.tasks.end(),
                                     [&](const TaskSpec& t) { return t.name == item.task; });
      if (si > 0 && !item.keep_values) agent.resetValues();
      for (int e = 0; e < item.episodes; ++e) {
        if (stopNow()) return {episode, false};
        runOne(taskOf(ts), c.start_of_day, 1, [&](const EpisodeRow&) { return episode + 1 == total; });
      }
    }
  }
  std::ofstream(parts / (name + ".done")) << episode << '\n';
  return {episode, true};
}

}  // namespace tmprl::learning
