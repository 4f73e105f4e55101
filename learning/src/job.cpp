#include "job.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <stdexcept>

#include "fleet_days.hpp"
#include "tmprl/check.hpp"
#include "tmprl/learning/experiment.hpp"
#include "tmprl/learning/results.hpp"
#include "tmprl/seeds.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/trajectory.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::learning {
namespace fs = std::filesystem;

namespace {

// The part files of one job, with their headers, flushed after every episode: episodes and
// actions, and in a fleet's deployment what each episode met of the other robots.
class PartWriter {
 public:
  PartWriter(const fs::path& dir, const std::string& name, bool fleet)
      : episodes_(dir / (name + ".episodes.csv"), std::ios::trunc),
        actions_(dir / (name + ".actions.csv"), std::ios::trunc) {
    episodes_ << episodeCsvHeader() << '\n';
    actions_ << actionCsvHeader() << '\n';
    if (fleet) {
      fleet_.open(dir / (name + ".fleet.csv"), std::ios::trunc);
      fleet_ << fleetCsvHeader() << '\n';
    }
    flush();
  }
  void write(const EpisodeRow& row) { episodes_ << toCsv(row) << '\n'; }
  void write(const ActionRow& row) { actions_ << toCsv(row) << '\n'; }
  void write(const FleetEpisodeRow& row) { fleet_ << toCsv(row) << '\n'; }
  void flush() {
    episodes_.flush();
    actions_.flush();
    if (fleet_.is_open()) fleet_.flush();
    if (!episodes_ || !actions_ || (fleet_.is_open() && !fleet_))
      throw std::runtime_error("cannot write the experiment's part files");
  }

 private:
  std::ofstream episodes_, actions_, fleet_;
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

// An episode's row and what ended it: "reached" when the task was done, else the failing
// action's status ("no_path" when no plan was found).
struct EpisodeEnd {
  EpisodeRow row;
  ActionStatus outcome = ActionStatus::NoPath;
};

// One episode from the robot at the task's start: plan (line 4 of Algorithm 2), execute each
// action in physics, learn from every transition. Writes its action rows.
EpisodeEnd runEpisode(Run& r, const Task& task, int episode, std::uint64_t seed) {
  const JobContext& ctx = r.ctx;
  r.agent.setClock(r.world.unixTime());  // door models predict for the moment of planning
  const EpisodePlan ep = r.agent.plan(task);
  planning::SymbolicState s = ctx.domain.initialState(task.from_landmark);
  EpisodeEnd end;
  EpisodeRow& row = end.row;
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
    const double asked_at = r.world.unixTime();
    const ActionOutcome o = r.executor.execute(s, a);
    if (a.type == planning::ActionType::OpenDoor)
      r.agent.observeDoor(a.door, asked_at, o.sim_time, o.success(), o.reward);
    const bool terminal = !o.success() || next->in == task.goal_region || k + 1 == ep.plan.steps.size();
    r.agent.observe(s.key(), a, o.reward, next->key(), successor(terminal));
    row.reward += o.reward;
    ActionRow action{r.agent_name, r.run,    episode,    static_cast<int>(k), ctx.domain.actionName(a),
                     o.status,     o.reward, o.sim_time, o.distance,          o.metrics};
    r.out.write(action);
    if (!o.success()) {
      row.success = false;
      end.outcome = o.status;
      break;
    }
    s = *next;
  }
  row.success = row.success && s.in == task.goal_region;
  if (row.success) end.outcome = ActionStatus::Reached;
  row.sim_time = r.world.time();
  row.plan = planning::planText(ctx.domain, ep.plan);
  row.n_actions = static_cast<int>(ep.plan.size());
  row.motion_length =
      planMotionLength(ctx.domain, r.motion, ep.plan, ctx.domain.initialState(task.from_landmark));
  row.explored = ep.explored;
  row.quality = ep.plan.quality;
  row.tmp_iterations = ep.tmp_iterations;
  return end;
}

// One job as it runs: its agent, world and executor, and what it keeps of its episodes (the
// part files, the drawn drives with their people, and the recordings).
class Job {
 public:
  Job(const JobContext& ctx, int job, planning::MotionPlanner& motion, const fs::path& parts,
      std::atomic<int>& budget, std::atomic<int>& episodes_done)
      : ctx_(ctx),
        c_(ctx.config),
        agent_index_(job / c_.runs),
        kind_(c_.agents[agent_index_]),
        run_(job % c_.runs),
        name_(c_.jobName(job)),
        agent_name_(c_.agentName(agent_index_)),
        parts_(parts),
        trajectories_(parts.parent_path() / "trajectories"),
        recordings_(parts.parent_path() / "recordings"),
        budget_(budget),
        episodes_done_(episodes_done),
        out_(parts, name_, c_.deployment.robots > 1),
        planner_(c_.planner == "clingo" ? planning::makeClingoPlanner(ctx.domain)
                                        : planning::makeNativePlanner(ctx.domain)),
        world_(ctx.spec, c_.seed, worldConfigOf(c_)),
        executor_(world_, motion, ctx.domain, c_.execution),
        params_(paramsOf(c_, agent_index_)),
        agent_(kind_, ctx.domain, *planner_, kind_ == AgentKind::TpRl ? nullptr : &motion, params_,
               Rng(seeds::exploration(c_.seed, agent_name_, run_))),
        r_{ctx, agent_, executor_, world_, motion, out_, agent_name_, run_},
        has_people_(ctx.spec.hasPeople()) {
    fs::create_directories(trajectories_);
    executor_.record(&samples_);
    // Worlds with people record them beside the drives, for pictures at a moment.
    if (has_people_) executor_.recordPeople(&people_);
    // Recordings for tmprl replay: every episode is recorded in memory, the kept ones written.
    if (c_.record != "none") executor_.recordTo(&recorder_);
  }

  JobEnd run() {
    const bool finished = c_.deployment.robots > 1 ? runFleet()
                          : c_.deployment.enabled  ? runDays()
                                                   : runSchedule();
    if (finished) std::ofstream(parts_ / (name_ + ".done")) << episode_ << '\n';
    return {episode_, finished};
  }

 private:
  static sim::WorldConfig worldConfigOf(const ExperimentConfig& c) {
    sim::WorldConfig w;
    w.date = c.deployment.start_date;
    w.quiet_jumps = c.quiet_jumps;
    return w;
  }

  static AgentParams paramsOf(const ExperimentConfig& c, int agent_index) {
    AgentParams params = c.agent;
    params.time_buckets = c.time_buckets.at(agent_index);
    params.door_model_order = c.door_models.at(agent_index) ? c.fremen_order : 0;
    return params;
  }

  Task taskOf(const TaskSpec& ts) const {
    return Task{ts.name, ctx_.spec.landmarkIndex(ts.from), ctx_.spec.regionIndex(ts.to)};
  }

  bool stopNow() {
    if (budget_.fetch_sub(1) <= 0) return true;  // killed, for the resume tests
    return ctx_.stop && ctx_.stop->load();       // asked to stop: --resume goes on from here
  }

  // The schedule's episodes, each at the config's time of day. False when stopped early.
  bool runSchedule() {
    const auto schedule = c_.effectiveSchedule();
    const int total = c_.episodesPerRun();
    for (std::size_t si = 0; si < schedule.size(); ++si) {
      const ScheduleItem& item = schedule[si];
      const auto& ts = *std::find_if(c_.tasks.begin(), c_.tasks.end(),
                                     [&](const TaskSpec& t) { return t.name == item.task; });
      if (si > 0 && !item.keep_values) agent_.resetValues();
      for (int e = 0; e < item.episodes; ++e) {
        if (stopNow()) return false;
        runOne(taskOf(ts), c_.time_of_day, 1, [&](const EpisodeRow&) { return episode_ + 1 == total; });
      }
    }
    return true;
  }

  // Working days: tasks drawn by weight one after another, each starting when the last ended
  // plus the gap; the same draws for every agent of a run (docs/deployment.md).
  bool runDays() {
    const Deployment& d = c_.deployment;
    Rng draws(seeds::deploymentTasks(c_.seed, run_));
    for (int day = 1; day <= d.days; ++day)
      for (double t = d.day_start; t < d.day_end;) {
        if (stopNow()) return false;
        const std::size_t pick = d.drawTask(draws);
        const double gap = d.drawGap(draws);
        agent_.setBucket(d.bucketOf(t, params_.time_buckets));
        const EpisodeRow row = runOne(taskOf(c_.tasks[d.tasks[pick].task]), t, day, [&](const EpisodeRow& e) {
          return day == d.days && t + e.sim_time + gap >= d.day_end;
        });
        t += row.sim_time + gap;
      }
    return true;
  }

  // A fleet's working days (fleet_days.hpp): every robot's episodes in one world per day.
  bool runFleet() {
    FleetJob job{ctx_,
                 *planner_,
                 r_.motion,
                 kind_,
                 params_,
                 agent_name_,
                 run_,
                 c_.shared_learning.at(agent_index_),
                 [&](const EpisodeRow& row, const FleetEpisodeRow& fleet) {
                   out_.write(row);
                   out_.write(fleet);
                   out_.flush();
                   ++episodes_done_;
                   ++episode_;
                 },
                 [&](const ActionRow& row) { out_.write(row); },
                 mayKeepRecordings(),
                 c_.record == "all",
                 recordings_,
                 name_,
                 trajectories_,
                 has_people_};
    return runFleetDays(job, world_, [&] { return stopNow(); });
  }

  // One episode of `task` starting at `time_of_day` on `day`; is_last(row) when it is the job's last.
  template <class IsLast>
  EpisodeRow runOne(const Task& task, double time_of_day, int day, IsLast is_last) {
    const std::uint64_t seed = seeds::episode(c_.seed, run_, episode_);
    // The calendar's day (start_date, weekdays_only): doors driven by traces follow it.
    world_.setDay(c_.deployment.calendarDay(day, world_.calendarOrigin()));
    world_.reset(seed, time_of_day);
    world_.teleportRobot(ctx_.spec.landmarks[task.from_landmark].pose);
    samples_.clear();
    samples_.push_back({world_.time(), world_.robotPose()});
    people_.clear();
    if (has_people_) executor_.recordPeople(&people_);  // from the episode's start
    if (mayKeepRecordings())
      recorder_.begin(world_,
                      fmt::format("{}, run {}, episode {}: {}", agent_name_, run_, episode_, task.name));
    EpisodeEnd end = runEpisode(r_, task, episode_, seed);
    EpisodeRow& row = end.row;
    row.day = day;
    row.time_of_day = time_of_day;
    out_.write(row);
    out_.flush();
    keep(end, plans_seen_.insert(row.plan).second || is_last(row));
    ++episodes_done_;
    ++episode_;
    return row;
  }

  // Whether an episode of this job can have its recording kept: with "drawn", only run 0's are.
  // The others are not recorded at all (a recording costs nothing in outcomes, but a wait that
  // is recorded jumps over quiet time only from frame to frame).
  bool mayKeepRecordings() const { return c_.record == "all" || (c_.record == "drawn" && run_ == 0); }

  // The drive of each plan's first execution in this job, and of the job's last episode, are
  // `drawn`; their recordings are kept as the config's `record` says ("drawn": run 0's).
  void keep(const EpisodeEnd& end, bool drawn) {
    if (drawn)
      writeDrawnDrive(episodeFile(trajectories_, name_, episode_, "csv"), samples_,
                      has_people_ ? &people_ : nullptr);
    if (mayKeepRecordings() && (drawn || c_.record == "all")) {
      recorder_.end(world_, toString(end.outcome));
      recorder_.write(episodeFile(recordings_, name_, episode_, "rec"));
    }
  }

  const JobContext& ctx_;
  const ExperimentConfig& c_;
  const int agent_index_;
  const AgentKind kind_;
  const int run_;
  const std::string name_, agent_name_;
  const fs::path parts_, trajectories_, recordings_;
  std::atomic<int>& budget_;
  std::atomic<int>& episodes_done_;
  PartWriter out_;
  std::unique_ptr<planning::TaskPlanner> planner_;
  sim::World world_;
  Executor executor_;
  const AgentParams params_;
  Agent agent_;
  Run r_;
  const bool has_people_;
  world::Trajectory samples_;
  world::PeopleRecord people_;
  std::set<std::string> plans_seen_;
  Recorder recorder_;
  int episode_ = 0;
};

}  // namespace

JobContext::JobContext(const ExperimentConfig& c) : config(c), spec(experimentWorld(c)), domain(spec) {}

JobEnd runJob(const JobContext& ctx, int job, planning::MotionPlanner& motion, const fs::path& parts,
              std::atomic<int>& budget, std::atomic<int>& episodes_done) {
  return Job(ctx, job, motion, parts, budget, episodes_done).run();
}

fs::path episodeFile(const fs::path& dir, const std::string& job, int episode, const char* ext) {
  return dir / fmt::format("{}-ep{:04d}.{}", job, episode, ext);
}

void writeDrawnDrive(const fs::path& file, const world::Trajectory& samples,
                     const world::PeopleRecord* people) {
  world::writeTrajectoryCsv(file.string(), samples);
  if (people) world::writePeopleCsv(peopleFile(file.string()), *people);
}

}  // namespace tmprl::learning
