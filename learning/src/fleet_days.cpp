#include "fleet_days.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <tuple>

#include "tmprl/check.hpp"
#include "tmprl/learning/deployment.hpp"
#include "tmprl/learning/executor.hpp"
#include "tmprl/learning/experiment.hpp"
#include "tmprl/planning/drive_metrics.hpp"
#include "tmprl/planning/fleet_navigator.hpp"
#include "tmprl/seeds.hpp"
#include "tmprl/world/trajectory.hpp"

namespace tmprl::learning {

std::string fleetCsvHeader() {
  return "agent,run,episode,robot,learner,free_from_s,taken_s,start_wait_s,held_s,gave_way,giving_way_s,"
         "conflict_s,"
         "synergies,touches_driven,touches_taken";
}

std::string toCsv(const FleetEpisodeRow& r) {
  return fmt::format("{},{},{},{},{},{:.2f},{:.2f},{:.4f},{:.4f},{},{:.4f},{:.4f},{},{},{}", r.agent, r.run,
                     r.episode, r.robot, r.learner, r.free_from, r.taken, r.start_wait, r.held, r.gave_way,
                     r.giving_way, r.conflict(), r.synergies, r.touches_driven, r.touches_taken);
}

FleetLearners::FleetLearners(int robots, bool shared, const std::function<std::unique_ptr<Agent>(int)>& make)
    : shared_(shared) {
  for (int k = 0; k < (shared ? 1 : robots); ++k) agents_.push_back(make(k));
}

namespace {

// Where robot r waits off the floor: far outside any building, 10 m from the next parked robot.
world::Pose2 parking(int r) {
  return {world::Vec2(-1000.0 - 10.0 * r, -1000.0), 0.0};
}

enum class Phase { Idle, Lifting, Driving, Waiting };

// One robot of the fleet through the day, and its episode in progress.
struct Member {
  Phase phase = Phase::Idle;
  bool on_floor = true;
  double free_at = 0.0;  ///< time of day it takes its next task
  double gap = 0.0;      ///< drawn with its task: the rest after it
  Task task;
  EpisodePlan plan;
  planning::SymbolicState s;
  std::size_t k = 0;       ///< the action in progress
  double taken_at = 0.0;   ///< world time the task was taken
  double action_t0 = 0.0;  ///< world time the action began
  double asked_at = 0.0;   ///< unix time open_door asked
  planning::NavGoal goal;  ///< the drive's, for its metrics
  std::int64_t drive_step0 = 0;
  planning::DriveMetrics watch;  ///< the drive's people and touches
  Recorder recorder;             ///< the episode's, when the job records
  world::Trajectory samples;     ///< the robot's poses through the episode, for trajectories/
  world::PeopleRecord people;    ///< everyone present, every kPeopleRecordPeriod
  double last_people = -1e9;     ///< world time of the latest people sample
  EpisodeRow row;
  FleetEpisodeRow fleet;
};

class FleetDays {
 public:
  FleetDays(const FleetJob& job, sim::World& world)
      : job_(job),
        c_(job.ctx.config),
        d_(c_.deployment),
        domain_(job.ctx.domain),
        world_(world),
        navigator_(world, job.motion,
                   [] {
                     planning::NavigatorConfig c;
                     c.record_trajectory = true;  // for the drives' metrics (docs/metrics.md)
                     return c;
                   }()),
        tick_every_(std::max<std::int64_t>(
            1, std::llround(1.0 / (planning::NavigatorConfig{}.control_rate_hz * world.dt())))),
        learners_(world.robotCount(), job.shared,
                  [&](int k) {
                    // Robot 0's learner (and a shared one) explores as a one-robot agent would.
                    const std::string stream =
                        k == 0 ? job.agent_name : job.agent_name + "/" + world.robotName(k);
                    return std::make_unique<Agent>(
                        job.kind, domain_, job.planner, job.kind == AgentKind::TpRl ? nullptr : &job.motion,
                        job.params, Rng(seeds::exploration(c_.seed, stream, job.run)));
                  }),
        robots_(static_cast<std::size_t>(world.robotCount())),
        draws_(seeds::deploymentTasks(c_.seed, job.run)) {}

  bool run(const std::function<bool()>& stop_now) {
    for (int day = 1; day <= d_.days; ++day)
      if (!runDay(day, stop_now)) return false;
    if (last_.draw) draw(last_.episode, last_.samples, last_.people);  // the job's last episode
    if (last_.record) last_.recorder.write(recordingFile(last_.episode));
    return true;
  }

 private:
  bool runDay(int day, const std::function<bool()>& stop_now) {
    world_.setDay(d_.calendarDay(day, world_.calendarOrigin()));
    day_seed_ = seeds::fleetDay(c_.seed, job_.run, day);
    day_ = day;
    world_.reset(day_seed_, d_.day_start);
    touches_seen_ = 0;
    last_asker_.assign(world_.spec().doors.size(), -1);
    for (auto& m : robots_) {
      m = Member{};
      m.free_at = d_.day_start;
    }
    for (;;) {
      if (!dispatch(stop_now)) return false;
      for (std::size_t r = 0; r < robots_.size(); ++r)
        if (robots_[r].phase == Phase::Lifting) lift(static_cast<int>(r));
      const bool busy =
          std::any_of(robots_.begin(), robots_.end(), [](const Member& m) { return m.phase != Phase::Idle; });
      if (!busy && world_.timeOfDay() >= d_.day_end) return true;
      for (auto& [r, result] : navigator_.step()) endDrive(r, result);
      afterStep();
    }
  }

  // Hands the stream's next tasks to the robots free first, while any is free and the day lasts.
  bool dispatch(const std::function<bool()>& stop_now) {
    for (;;) {
      const double now = world_.timeOfDay();
      int pick = -1;
      for (std::size_t r = 0; r < robots_.size(); ++r)
        if (robots_[r].phase == Phase::Idle && (pick < 0 || robots_[r].free_at < robots_[pick].free_at))
          pick = static_cast<int>(r);
      if (pick < 0 || robots_[pick].free_at > now + 1e-9 || now >= d_.day_end) return true;
      if (stop_now()) return false;
      take(pick);
    }
  }

  // Robot r takes the stream's next task now; it is lifted onto the start once that is clear.
  void take(int r) {
    const std::size_t pick = d_.drawTask(draws_);
    Member& m = robots_[r];
    m.gap = d_.drawGap(draws_);
    const TaskSpec& ts = c_.tasks[d_.tasks[pick].task];
    m.task = Task{ts.name, job_.ctx.spec.landmarkIndex(ts.from), job_.ctx.spec.regionIndex(ts.to)};
    m.phase = Phase::Lifting;
    m.taken_at = world_.time();
    park(r);  // from where it stood, so that it never stands in the way of its own start
    m.row = EpisodeRow{};
    m.row.agent = job_.agent_name;
    m.row.run = job_.run;
    m.row.episode = episode_++;
    m.row.task = ts.name;
    m.row.seed = day_seed_;
    m.row.day = day_;
    m.row.time_of_day = world_.timeOfDay();
    m.fleet = FleetEpisodeRow{};
    m.fleet.agent = job_.agent_name;
    m.fleet.run = job_.run;
    m.fleet.episode = m.row.episode;
    m.fleet.robot = world_.robotName(r);
    m.fleet.learner = learners_.index(r);
    m.fleet.free_from = m.free_at;
    m.fleet.taken = m.row.time_of_day;
  }

  // Whether robot r could stand at `at` now, clear of the other robots on the floor and of
  // everyone present.
  bool clear(int r, const world::Vec2& at) const {
    const double radius = world_.spec().robotModel(r).footprint_radius;
    for (std::size_t o = 0; o < robots_.size(); ++o) {
      if (static_cast<int>(o) == r || !robots_[o].on_floor) continue;
      const double other = world_.spec().robotModel(static_cast<int>(o)).footprint_radius;
      if ((world_.robotPose(static_cast<int>(o)).position - at).norm() < radius + other + kStartClearance)
        return false;
    }
    for (const auto& p : world_.people())
      if (p.present && (p.position - at).norm() < radius + p.radius + kStartClearance) return false;
    return true;
  }

  void lift(int r) {
    Member& m = robots_[r];
    const world::Pose2& start = job_.ctx.spec.landmarks[m.task.from_landmark].pose;
    if (!clear(r, start.position)) return;
    m.fleet.start_wait = world_.time() - m.taken_at;
    world_.teleportRobot(r, start);
    m.on_floor = true;
    m.samples.assign(1, {world_.time(), start});
    m.people.clear();
    m.last_people = -1e9;
    if (job_.record)
      m.recorder.begin(world_,
                       fmt::format("{}, run {}, episode {}: {} ({})", job_.agent_name, job_.run,
                                   m.row.episode, m.task.name, world_.robotName(r)),
                       r);
    Agent& agent = learners_.of(r);
    agent.setClock(world_.unixTime());  // door models predict for the moment of planning
    agent.setBucket(d_.bucketOf(world_.timeOfDay(), job_.params.time_buckets));
    m.plan = agent.plan(m.task);
    m.s = domain_.initialState(m.task.from_landmark);
    m.k = 0;
    m.row.success = !m.plan.plan.empty();
    if (m.plan.plan.empty()) {
      m.row.reward = c_.execution.failure_reward;
      endEpisode(r, ActionStatus::NoPath);
      return;
    }
    beginAction(r);
  }

  void beginAction(int r) {
    Member& m = robots_[r];
    const planning::Action& a = m.plan.plan.steps[m.k].action;
    TMPRL_CHECK(domain_.apply(m.s, a).has_value(),
                "the planner's plan has " + domain_.actionName(a) + " where it does not apply");
    m.action_t0 = world_.time();
    if (a.type == planning::ActionType::OpenDoor) {
      world_.command(r, 0.0, 0.0);
      m.asked_at = world_.unixTime();
      m.samples.push_back({world_.time(), world_.robotPose(r)});
      const bool open_or_asked = world_.doors().state(a.door) != sim::DoorState::Closed;
      if (open_or_asked && last_asker_[a.door] >= 0 && last_asker_[a.door] != r) ++m.fleet.synergies;
      if (!open_or_asked) last_asker_[a.door] = r;
      world_.requestOpen(a.door);
      m.phase = Phase::Waiting;
      return;
    }
    planning::NavGoal goal;  // the doors as they are now: closed ones are obstacles
    goal.pose = navigationTarget(domain_, m.s, a);
    m.goal = goal;
    m.drive_step0 = world_.steps();
    navigator_.start(r, goal);
    m.phase = Phase::Driving;
  }

  void endDrive(int r, const planning::NavResult& result) {
    Member& m = robots_[r];
    m.fleet.gave_way += result.gave_way;
    m.fleet.giving_way += result.giving_way_time;
    ActionOutcome o;
    o.status = statusOf(result.outcome);
    o.sim_time = result.sim_time;
    o.distance = result.distance_driven;
    o.reward = o.success() ? -result.sim_time : c_.execution.failure_reward;
    o.metrics = m.watch.finish(world_, result, m.goal, r);
    m.recorder.path(m.action_t0, result.path);
    for (const auto& p : result.trajectory) m.samples.push_back({m.action_t0 + p.t, p.pose});
    endAction(r, o);
  }

  // The doors waited for, the drives held up by other robots, and the touches of the last step.
  void afterStep() {
    for (std::size_t r = 0; r < robots_.size(); ++r) {
      Member& m = robots_[r];
      if (m.phase == Phase::Driving && held(static_cast<int>(r))) m.fleet.held += world_.dt();
      if (m.phase == Phase::Driving && (world_.steps() - m.drive_step0) % tick_every_ == 0)
        m.watch.tick(world_, world_.time() - m.action_t0, static_cast<int>(r));
      const bool working = m.phase == Phase::Driving || m.phase == Phase::Waiting;
      if (job_.people && working && world_.time() >= m.last_people + Executor::kPeopleRecordPeriod - 1e-9) {
        m.last_people = world_.time();
        world_.recordPeople(world_.time(), m.people);
      }
      if (job_.record && working && world_.steps() % tick_every_ == 0)
        m.recorder.tick(world_, domain_.actionName(m.plan.plan.steps[m.k].action));
      if (m.phase != Phase::Waiting) continue;
      const int door = m.plan.plan.steps[m.k].action.door;
      const bool opened = world_.doorOpen(door);
      if (!opened && world_.time() < m.action_t0 + c_.execution.door_timeout) continue;
      m.samples.push_back({world_.time(), world_.robotPose(static_cast<int>(r))});
      ActionOutcome o;
      o.sim_time = world_.time() - m.action_t0;
      o.status = opened ? ActionStatus::Opened : ActionStatus::DoorTimeout;  // "late" or "never"
      o.reward = o.success() ? -o.sim_time : c_.execution.failure_reward;
      endAction(static_cast<int>(r), o);
    }
    const auto& touches = world_.robotTouches();
    for (; touches_seen_ < touches.size(); ++touches_seen_) {
      const sim::RobotTouch& t = touches[touches_seen_];
      for (const auto& [robot, moving, other_moving] :
           {std::tuple{t.a, t.a_moving, t.b_moving}, std::tuple{t.b, t.b_moving, t.a_moving}}) {
        if (robots_[robot].phase == Phase::Idle) continue;
        if (moving) ++robots_[robot].fleet.touches_driven;
        if (!moving && other_moving) ++robots_[robot].fleet.touches_taken;
      }
    }
  }

  // Whether robot r drives slower than half its top speed with another robot near.
  bool held(int r) const {
    const world::RobotModel& model = world_.spec().robotModel(r);
    if (std::abs(world_.robotTwist(r).v) >= 0.5 * model.maxLinearSpeed()) return false;
    const world::Vec2 at = world_.robotPose(r).position;
    for (std::size_t o = 0; o < robots_.size(); ++o) {
      if (static_cast<int>(o) == r || !robots_[o].on_floor) continue;
      const double reach = model.footprint_radius +
                           world_.spec().robotModel(static_cast<int>(o)).footprint_radius + kHeldWithin;
      if ((world_.robotPose(static_cast<int>(o)).position - at).norm() <= reach) return true;
    }
    return false;
  }

  // As runEpisode (job.cpp) learns from and writes each executed action.
  void endAction(int r, const ActionOutcome& o) {
    Member& m = robots_[r];
    const planning::Action& a = m.plan.plan.steps[m.k].action;
    const auto next = domain_.apply(m.s, a);
    Agent& agent = learners_.of(r);
    if (a.type == planning::ActionType::OpenDoor)
      agent.observeDoor(a.door, m.asked_at, o.sim_time, o.success(), o.reward);
    const bool terminal =
        !o.success() || next->in == m.task.goal_region || m.k + 1 == m.plan.plan.steps.size();
    agent.observe(m.s.key(), a, o.reward, next->key(), successor(terminal));
    m.row.reward += o.reward;
    job_.write_action({job_.agent_name, job_.run, m.row.episode, static_cast<int>(m.k), domain_.actionName(a),
                       o.status, o.reward, o.sim_time, o.distance, o.metrics});
    if (!o.success()) {
      m.row.success = false;
      endEpisode(r, o.status);
      return;
    }
    m.s = *next;
    if (++m.k < m.plan.plan.steps.size())
      beginAction(r);
    else
      endEpisode(r, ActionStatus::Reached);
  }

  std::filesystem::path recordingFile(int episode) const {
    return episodeFile(job_.recordings, job_.job_name, episode, "rec");
  }

  // What an episode leaves to draw, as a one-robot job's do (job.cpp): a plan's first execution
  // in the job is drawn (its drive in trajectories/, with its people) and, when the job records,
  // recorded (every episode with record_all); the job's latest episode is held until the job
  // ends, when it is its last.
  void keep(Member& m, ActionStatus outcome) {
    if (job_.record) m.recorder.end(world_, toString(m.row.success ? ActionStatus::Reached : outcome));
    const bool first = plans_seen_.insert(m.row.plan).second;
    if (first) draw(m.row.episode, m.samples, m.people);
    const bool recorded = job_.record && (first || job_.record_all);
    if (recorded) m.recorder.write(recordingFile(m.row.episode));
    if (m.row.episode <= last_.episode) return;
    last_ = Last{};
    last_.episode = m.row.episode;
    last_.draw = !first;
    last_.record = !recorded && job_.record;
    if (last_.draw) {
      last_.samples = m.samples;
      last_.people = m.people;
    }
    if (last_.record) last_.recorder = m.recorder;
  }

  void draw(int episode, const world::Trajectory& samples, const world::PeopleRecord& people) const {
    if (job_.trajectories.empty()) return;  // the job draws nothing
    writeDrawnDrive(episodeFile(job_.trajectories, job_.job_name, episode, "csv"), samples,
                    job_.people ? &people : nullptr);
  }

  void endEpisode(int r, ActionStatus outcome) {
    Member& m = robots_[r];
    EpisodeRow& row = m.row;
    row.success = row.success && m.s.in == m.task.goal_region;
    row.sim_time = world_.time() - m.taken_at;
    row.plan = planning::planText(domain_, m.plan.plan);
    row.n_actions = static_cast<int>(m.plan.plan.size());
    row.motion_length =
        planMotionLength(domain_, job_.motion, m.plan.plan, domain_.initialState(m.task.from_landmark));
    row.explored = m.plan.explored;
    row.quality = m.plan.plan.quality;
    row.tmp_iterations = m.plan.tmp_iterations;
    job_.write_episode(row, m.fleet);
    keep(m, outcome);
    park(r);
    m.phase = Phase::Idle;
    m.free_at = world_.timeOfDay() + m.gap;
  }

  // Robot r leaves the floor.
  void park(int r) {
    world_.command(r, 0.0, 0.0);
    world_.teleportRobot(r, parking(r));
    robots_[r].on_floor = false;
  }

  const FleetJob& job_;
  const ExperimentConfig& c_;
  const Deployment& d_;
  const planning::SymbolicDomain& domain_;
  sim::World& world_;
  planning::FleetNavigator navigator_;
  const std::int64_t tick_every_;  ///< physics steps between two control ticks of a drive
  FleetLearners learners_;
  std::vector<Member> robots_;
  Rng draws_;
  std::uint64_t day_seed_ = 0;
  int day_ = 1;
  int episode_ = 0;
  std::size_t touches_seen_ = 0;
  std::vector<int> last_asker_;       ///< per door, the robot that asked it open while it was closed
  std::set<std::string> plans_seen_;  ///< the plans whose first execution was drawn
  struct Last {                       ///< the latest episode that ended, and what it still owes
    int episode = -1;
    bool draw = false, record = false;
    world::Trajectory samples;
    world::PeopleRecord people;
    Recorder recorder;
  } last_;
};

}  // namespace

bool runFleetDays(const FleetJob& job, sim::World& world, const std::function<bool()>& stop_now) {
  return FleetDays(job, world).run(stop_now);
}

}  // namespace tmprl::learning
