// NavEnv: one motion-level environment (nav_env.hpp; docs/python.md, "Motion level").
#include "tmprl/learning/nav_env.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tmprl/planning/drive_metrics.hpp"
#include "tmprl/planning/navigator.hpp"
#include "tmprl/seeds.hpp"

namespace tmprl::learning {

using world::Pose2;
using world::Vec2;

namespace {

constexpr int kPersonFeatures = 5;  // dx, dy, dvx, dvy (robot frame), radius
constexpr int kTaskTries = 1000;

double clampTo(double x, double limit) {
  return std::max(-limit, std::min(limit, x));
}

// A random pose in a region of the world, clear of everything by the planner's radius.
std::optional<Vec2> freePoint(const world::WorldSpec& spec, planning::MotionPlanner& planner,
                              const planning::DoorSet& open, Rng& rng) {
  const auto [lo, hi] = spec.bounds();
  for (int i = 0; i < kTaskTries; ++i) {
    const Vec2 p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
    if (spec.regionAt(p) >= 0 && planner.field().pointFree(p, planner.radius(), open)) return p;
  }
  return std::nullopt;
}

bool distanceFits(const NavEnvConfig& c, const Vec2& a, const Vec2& b) {
  const double d = (a - b).norm();
  return d >= c.min_distance && (c.max_distance <= 0.0 || d <= c.max_distance);
}

// Two distinct places of a list whose distance fits, and between which there is a way.
std::optional<NavTask> placePair(const std::vector<Pose2>& places, planning::MotionPlanner& planner,
                                 const NavEnvConfig& c, const planning::DoorSet& open, Rng& rng) {
  if (places.size() < 2) return std::nullopt;
  for (int i = 0; i < kTaskTries; ++i) {
    const std::size_t a = rng.below(places.size()), b = rng.below(places.size());
    if (a == b || !distanceFits(c, places[a].position, places[b].position)) continue;
    const double l = planner.cost(places[a].position, places[b].position, open);
    if (std::isfinite(l)) return NavTask{places[a], places[b].position, l};
  }
  return std::nullopt;
}

}  // namespace

std::optional<NavScenario> parseNavScenario(const std::string& name) {
  if (name == "random") return NavScenario::Random;
  if (name == "landmarks") return NavScenario::Landmarks;
  if (name == "doors") return NavScenario::Doors;
  return std::nullopt;
}

const char* toString(NavScenario s) {
  switch (s) {
    case NavScenario::Random:
      return "random";
    case NavScenario::Landmarks:
      return "landmarks";
    case NavScenario::Doors:
      return "doors";
  }
  return "?";
}

const char* toString(NavEnd e) {
  switch (e) {
    case NavEnd::Running:
      return "running";
    case NavEnd::Reached:
      return "reached";
    case NavEnd::Collision:
      return "collision";
    case NavEnd::Timeout:
      return "timeout";
  }
  return "?";
}

NavTask drawNavTask(const world::WorldSpec& spec, planning::MotionPlanner& planner, const NavEnvConfig& c,
                    const planning::DoorSet& open, Rng& rng) {
  std::optional<NavTask> task;
  if (c.scenario == NavScenario::Random) {
    for (int i = 0; i < kTaskTries && !task; ++i) {
      const auto a = freePoint(spec, planner, open, rng), b = freePoint(spec, planner, open, rng);
      if (!a || !b) break;
      if (!distanceFits(c, *a, *b)) continue;
      const double l = planner.cost(*a, *b, open);
      if (std::isfinite(l)) task = NavTask{Pose2{*a, rng.uniform(-world::kPi, world::kPi)}, *b, l};
    }
  } else {
    std::vector<Pose2> places;
    if (c.scenario == NavScenario::Landmarks)
      for (const auto& l : spec.landmarks) places.push_back(l.pose);
    else
      for (const auto& d : spec.doors)
        for (int k = 0; k < 2; ++k)
          if (d.reachable[k]) places.push_back(d.approach[k]);
    task = placePair(places, planner, c, open, rng);
  }
  if (!task)
    throw std::runtime_error(std::string("world '") + spec.name + "' has no " + toString(c.scenario) +
                             " start and goal that fit min_distance/max_distance with a way between them");
  return *task;
}

std::vector<sim::Twist> discreteActions(double max_speed, double max_turn) {
  std::vector<sim::Twist> out;
  for (double v : {0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0})
    for (double w : {-1.0, -0.5, 0.0, 0.5, 1.0}) out.push_back({v * max_speed, w * max_turn});
  return out;
}

NavEnv::NavEnv(const world::WorldSpec& spec, const NavEnvConfig& config,
               std::unique_ptr<planning::MotionPlanner> planner)
    : spec_(spec), config_(config), planner_(std::move(planner)) {
  if (config_.beams < 1 || config_.beams > spec_.robot.lidar.rays)
    throw std::invalid_argument("beams must be between 1 and the lidar's " +
                                std::to_string(spec_.robot.lidar.rays) + " rays");
  if (config_.people_obs < 0) throw std::invalid_argument("people_obs must be >= 0");
  if (!(config_.control_hz > 0.0)) throw std::invalid_argument("control_hz must be > 0");
  if (!(config_.time_limit > 0.0)) throw std::invalid_argument("time_limit must be > 0");
  sim::WorldConfig wc;
  wc.time_of_day = config_.time_of_day;
  wc.lidar_noise = config_.lidar_noise;
  world_ = std::make_unique<sim::World>(spec_, 0, wc);
  max_speed_ = config_.max_speed > 0.0 ? std::min(config_.max_speed, spec_.robot.maxLinearSpeed())
                                       : spec_.robot.maxLinearSpeed();
  max_turn_ = config_.max_turn > 0.0 ? std::min(config_.max_turn, spec_.robot.maxAngularSpeed())
                                     : spec_.robot.maxAngularSpeed();
  steps_per_control_ = std::max<std::int64_t>(1, std::llround(1.0 / (config_.control_hz * world_->dt())));
  discrete_ = discreteActions(max_speed_, max_turn_);
  episode_.end = NavEnd::Timeout;  // no episode yet: step() wants a reset first
}

NavEnv::~NavEnv() = default;

int NavEnv::observationSize() const {
  return config_.beams + 4 + kPersonFeatures * config_.people_obs;
}

planning::DoorSet NavEnv::openDoors() const {
  planning::DoorSet open = planning::DoorSet::allClosed(spec_.doors.size());
  for (int d = 0; d < static_cast<int>(spec_.doors.size()); ++d) open.set(d, world_->doorOpen(d));
  return open;
}

void NavEnv::begin(std::uint64_t episode_seed) {
  world_->reset(episode_seed, config_.time_of_day);
  if (config_.doors_open)
    for (int d = 0; d < static_cast<int>(spec_.doors.size()); ++d) world_->propOpen(d);
  episode_ = NavEpisode{};
  episode_.seed = episode_seed;
}

void NavEnv::reset(std::uint64_t episode_seed, float* obs) {
  begin(episode_seed);
  Rng rng = seeds::navScenario(episode_seed);
  start(drawNavTask(spec_, *planner_, config_, openDoors(), rng), obs);
}

void NavEnv::resetTo(std::uint64_t episode_seed, const NavTask& task, float* obs) {
  begin(episode_seed);
  start(task, obs);
}

void NavEnv::start(const NavTask& task, float* obs) {
  episode_.task = task;
  world_->teleportRobot(task.start);
  world_->command(0.0, 0.0);
  world_->stepFor(1.0 / config_.control_hz);
  while (world_->scanCount() == 0) world_->step();
  t0_ = world_->time();
  trajectory_.clear();
  people_.clear();
  trajectory_.push_back({0.0, world_->robotPose()});
  world_->recordPeople(0.0, people_);
  episode_.distance_to_goal = (world_->robotPose().position - task.goal).norm();
  if (recording_) {
    recorder_ = Recorder();
    recorder_.begin(*world_, spec_.name + ": NavEnv episode " + std::to_string(episode_.seed));
    recorder_.tick(*world_, "drive");
    const auto shortest = planner_->plan(task.start.position, task.goal, openDoors());
    if (shortest.ok()) recorder_.path(world_->time(), shortest.points);
    recorded_ = true;
  }
  observe(obs);
}

void NavEnv::writeRecording(const std::filesystem::path& file) const {
  if (!recorded_) throw std::runtime_error("no episode was recorded: setRecording(true), then reset()");
  if (!recorder_.active()) {
    recorder_.write(file);
    return;
  }
  Recorder so_far = recorder_;  // an episode still running: what it did until now
  so_far.end(*world_, toString(episode_.end));
  so_far.write(file);
}

const NavEpisode& NavEnv::driveWithNavigator(std::uint64_t episode_seed) {
  std::vector<float> obs(static_cast<std::size_t>(observationSize()));
  reset(episode_seed, obs.data());
  planning::NavigatorConfig nc;
  nc.timeout = config_.time_limit - episode_.time;
  nc.pursuit.goal_tolerance_xy = config_.goal_radius;  // a policy's episode ends there too
  nc.record_trajectory = true;
  const int contacts_before = world_->personContacts().total();
  nc.on_tick = [&](sim::World& w, double elapsed) {
    w.recordPeople(elapsed, people_);
    if (recording_ && recorder_.active()) recorder_.tick(w, "navigator");
    if (episode_.collision.empty()) collided(contacts_before);
  };
  people_.clear();
  planning::Navigator navigator(*world_, *planner_, nc);
  planning::NavGoal goal;
  goal.pose = Pose2{episode_.task.goal, 0.0};
  goal.use_heading = false;
  goal.open = openDoors();
  const planning::NavResult r = navigator.navigate(goal);
  if (episode_.collision.empty()) collided(contacts_before);  // a touch at the very end
  if (episode_.collision.empty() && (r.contact_time > 0.0 || r.person_contacts.total() > 0)) {
    episode_.collision = r.person_contacts.total() > 0 ? "person" : "wall";  // a touch between ticks
    episode_.hit = episode_.collision;
  }
  trajectory_ = r.trajectory;
  episode_.steps = static_cast<int>(r.trajectory.size());
  episode_.time = r.sim_time;
  episode_.distance_to_goal = (world_->robotPose().position - episode_.task.goal).norm();
  const bool reached =
      r.outcome == planning::NavOutcome::Reached && episode_.distance_to_goal <= config_.goal_radius;
  finish(!episode_.collision.empty() ? NavEnd::Collision : reached ? NavEnd::Reached : NavEnd::Timeout);
  return episode_;
}

// What the robot touched during the last physics step, if anything: a person (a new contact
// event), or a wall, door or piece of furniture.
bool NavEnv::collided(int person_contacts_before) {
  if (world_->personContacts().total() > person_contacts_before) {
    episode_.collision = "person";
    episode_.hit = "person";
    return true;
  }
  episode_.hit = planning::touchedObstacle(*world_);
  if (episode_.hit.empty()) return false;
  episode_.collision = "wall";
  return true;
}

NavStep NavEnv::step(const float* action, float* obs) {
  if (episode_.end != NavEnd::Running) throw std::logic_error("the episode has ended: call reset()");
  sim::Twist cmd;
  if (config_.discrete) {
    const int a = static_cast<int>(action[0]);
    if (a < 0 || a >= static_cast<int>(discrete_.size()))
      throw std::out_of_range("a discrete action is an index in [0, " + std::to_string(discrete_.size()) +
                              ")");
    cmd = discrete_[a];
  } else {
    cmd = {clampTo(action[0], max_speed_), clampTo(action[1], max_turn_)};
  }
  world_->command(cmd.v, cmd.omega);
  const double before = episode_.distance_to_goal;
  const double t_before = world_->time();
  bool hit = false;
  for (std::int64_t i = 0; i < steps_per_control_ && !hit; ++i) {
    const int contacts = world_->personContacts().total();
    world_->step();
    hit = collided(contacts);
  }
  const double dt = world_->time() - t_before;
  ++episode_.steps;
  episode_.time = world_->time() - t0_;
  const Vec2 p = world_->robotPose().position;
  episode_.distance_to_goal = (p - episode_.task.goal).norm();
  trajectory_.push_back({episode_.time, world_->robotPose()});
  if (recording_ && recorder_.active()) recorder_.tick(*world_, "drive");
  const std::size_t people_now = people_.size();
  world_->recordPeople(episode_.time, people_);

  const NavReward& w = config_.reward;
  double r = w.progress * (before - episode_.distance_to_goal) + w.time * dt;
  if (w.personal_space != 0.0) r += w.personal_space * dt * personalSpaceIntrusion(people_now);
  NavStep out;
  if (hit) {
    r += w.collision;
    out.terminated = true;
    finish(NavEnd::Collision);
  } else if (episode_.distance_to_goal <= config_.goal_radius) {
    r += w.success;
    out.terminated = true;
    finish(NavEnd::Reached);
  } else if (episode_.time >= config_.time_limit - 1e-9) {
    out.truncated = true;
    finish(NavEnd::Timeout);
  }
  out.reward = static_cast<float>(r);
  episode_.return_ += out.reward;
  observe(obs);
  return out;
}

// Metres of personal space taken, summed over the people recorded from `first` on (those now).
double NavEnv::personalSpaceIntrusion(std::size_t first) const {
  double sum = 0.0;
  const Vec2 p = world_->robotPose().position;
  for (std::size_t i = first; i < people_.size(); ++i) {
    const double clearance =
        (people_[i].position - p).norm() - spec_.robot.footprint_radius - people_[i].radius;
    sum += std::max(0.0, config_.reward.personal_space_radius - clearance);
  }
  return sum;
}

void NavEnv::finish(NavEnd end) {
  episode_.end = end;
  if (recording_ && recorder_.active()) recorder_.end(*world_, toString(end));
  world::DriveRecord d(trajectory_, people_);
  d.robot_radius = spec_.robot.footprint_radius;
  d.goal = episode_.task.goal;
  d.shortest_path = episode_.task.shortest_path;
  d.success = end == NavEnd::Reached;
  d.timeout = end == NavEnd::Timeout;
  if (episode_.collision == "wall") d.collisions.wall = 1;
  if (episode_.collision == "person") d.collisions.person = 1;
  if (episode_.collision == "robot") d.collisions.robot = 1;
  episode_.metrics = world::computeNavMetrics(d);
}

// The observation: pooled lidar, goal (distance, bearing), velocity (v, omega), nearest people.
void NavEnv::observe(float* obs) {
  const auto& ranges = world_->scan().ranges;
  const int rays = static_cast<int>(ranges.size()), beams = config_.beams;
  for (int b = 0; b < beams; ++b) {
    const int from = b * rays / beams, to = (b + 1) * rays / beams;
    float m = static_cast<float>(spec_.robot.lidar.range_max);
    for (int i = from; i < to; ++i) m = std::min(m, ranges[i]);
    obs[b] = m;
  }
  const Pose2 pose = world_->robotPose();
  const Vec2 to_goal = episode_.task.goal - pose.position;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  auto robotFrame = [&](const Vec2& v) { return Vec2(c * v.x() + s * v.y(), -s * v.x() + c * v.y()); };
  float* o = obs + beams;
  o[0] = static_cast<float>(to_goal.norm());
  o[1] = static_cast<float>(world::wrapAngle(std::atan2(to_goal.y(), to_goal.x()) - pose.yaw));
  const sim::Twist twist = world_->robotTwist();
  o[2] = static_cast<float>(twist.v);
  o[3] = static_cast<float>(twist.omega);
  if (config_.people_obs == 0) return;
  o += 4;
  std::fill(o, o + kPersonFeatures * config_.people_obs, 0.0f);
  scratch_people_ = world_->people();
  std::vector<std::pair<double, int>> near;
  for (int i = 0; i < static_cast<int>(scratch_people_.size()); ++i)
    if (scratch_people_[i].present) near.push_back({(scratch_people_[i].position - pose.position).norm(), i});
  const int k = std::min<int>(config_.people_obs, static_cast<int>(near.size()));
  std::partial_sort(near.begin(), near.begin() + k, near.end());
  const Vec2 v_robot(twist.v * c, twist.v * s);
  for (int j = 0; j < k; ++j) {
    const sim::PersonState& person = scratch_people_[near[j].second];
    const Vec2 dp = robotFrame(person.position - pose.position), dv = robotFrame(person.velocity - v_robot);
    float* f = o + kPersonFeatures * j;
    f[0] = static_cast<float>(dp.x());
    f[1] = static_cast<float>(dp.y());
    f[2] = static_cast<float>(dv.x());
    f[3] = static_cast<float>(dv.y());
    f[4] = static_cast<float>(person.radius);
  }
}

}  // namespace tmprl::learning
