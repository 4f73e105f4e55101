#pragma once
// NavEnv: one motion-level environment for learners (docs/python.md, "Motion level"). A policy
// sees the lidar, the goal and its own velocity (and the nearest people), and gives the base a
// velocity command (v, omega) at the control rate; the physics runs between commands. An episode
// drives from a seeded start to a seeded goal, and ends when the goal is reached, at a
// collision, or at the time limit. Its end carries the drive's navigation metrics
// (world/nav_metrics.hpp). Python's tmprl.env.NavEnv and tmprl.vector.NavVectorEnv run on
// NavBatch (nav_batch.hpp), which steps many of these on threads.
//
//   NavEnv env(spec, config, planner.share());
//   std::vector<float> obs(env.observationSize());
//   env.reset(seeds::navEpisode(1, 0), obs.data());
//   const float action[2] = {0.5f, 0.0f};
//   NavStep s = env.step(action, obs.data());

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tmprl/learning/recording.hpp"
#include "tmprl/planning/motion_planner.hpp"
#include "tmprl/rng.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/nav_metrics.hpp"

namespace tmprl::learning {

/// Where episodes start and end: two landmarks, two door approach poses, or two random free
/// poses (in a region, clear of everything by the planner's radius) at least min_distance apart.
enum class NavScenario { Random, Landmarks, Doors };
/// "random", "landmarks", "doors"; nullopt for anything else.
std::optional<NavScenario> parseNavScenario(const std::string& name);
const char* toString(NavScenario s);

/// The reward of one step (docs/python.md has the equation):
///   r = progress * (d_before - d_after) + time * dt + success * [reached] + collision * [hit]
///       + personal_space * dt * sum over people of max(0, personal_space_radius - clearance)
/// d being the straight-line distance from the robot to the goal.
struct NavReward {
  double progress = 1.0;               ///< per metre gained toward the goal
  double time = -0.1;                  ///< per simulated second
  double success = 10.0;               ///< on reaching the goal
  double collision = -10.0;            ///< on hitting a wall, a person or a robot
  double personal_space = 0.0;         ///< per second per metre within personal_space_radius of a person
  double personal_space_radius = 0.5;  ///< m of clearance
};

struct NavEnvConfig {
  int beams = 60;         ///< the lidar's rays pooled to this many sectors, by their minimum range
  int people_obs = 0;     ///< the k nearest people observed (relative position and velocity, radius)
  bool discrete = false;  ///< the action is an index into discreteActions() instead of (v, omega)
  double control_hz = 10.0;
  double time_limit = 60.0;  ///< s; the episode is truncated there
  double goal_radius = 0.3;  ///< m from the goal counts as reached
  NavScenario scenario = NavScenario::Random;
  double min_distance = 2.0;  ///< m between start and goal (straight line)
  double max_distance = 0.0;  ///< m; 0 for no bound
  /// Every door propped open at each reset (the doorways free); false leaves them shut as the
  /// world has them, and start and goal must then be connected with every door closed.
  bool doors_open = true;
  double time_of_day = world::kDefaultTimeOfDay;  ///< at each reset, seconds since midnight
  double max_speed = 0.0;                         ///< m/s the action may ask; 0: the robot model's top speed
  double max_turn = 0.0;                          ///< rad/s; 0: the model's top turn rate in place
  bool lidar_noise = true;
  NavReward reward;
  std::uint64_t planner_seed = 1;  ///< the roadmap's (shortest paths and random goals)
};

/// One episode's task: where it starts, where it goes, and the shortest way there.
struct NavTask {
  world::Pose2 start;
  world::Vec2 goal = world::Vec2::Zero();
  double shortest_path = 0.0;  ///< m, the motion planner's
};

/// Draws a task for a scenario from `rng`, with the doors in `open` open. Throws
/// std::runtime_error when the world has no such task (too few landmarks, no free room).
NavTask drawNavTask(const world::WorldSpec& spec, planning::MotionPlanner& planner,
                    const NavEnvConfig& config, const planning::DoorSet& open, Rng& rng);

/// The discrete actions: v in {0, 1/3, 2/3, 1} x max_speed, times omega in
/// {-1, -1/2, 0, 1/2, 1} x max_turn; index = 5 * i_v + i_omega.
std::vector<sim::Twist> discreteActions(double max_speed, double max_turn);

/// How an episode ended.
enum class NavEnd { Running, Reached, Collision, Timeout };
const char* toString(NavEnd e);

struct NavStep {
  float reward = 0.0f;
  bool terminated = false;  ///< reached, or a collision
  bool truncated = false;   ///< the time limit
};

/// What is known of the episode now; `metrics` once it has ended.
struct NavEpisode {
  std::uint64_t seed = 0;
  NavTask task;
  int steps = 0;
  double time = 0.0;  ///< simulated seconds since the episode began
  double distance_to_goal = 0.0;
  double return_ = 0.0;  ///< the sum of its rewards
  NavEnd end = NavEnd::Running;
  std::string collision;  ///< "wall", "person" or "robot", at a collision
  std::string hit;        ///< what exactly: "wall", "door:NAME", "obstacle:NAME", "person"
  world::NavMetrics metrics;
};

class NavEnv {
 public:
  /// `planner` plans on the world's roadmap (a MotionPlanner::share() of one per batch).
  NavEnv(const world::WorldSpec& spec, const NavEnvConfig& config,
         std::unique_ptr<planning::MotionPlanner> planner);
  ~NavEnv();
  NavEnv(const NavEnv&) = delete;
  NavEnv& operator=(const NavEnv&) = delete;

  const NavEnvConfig& config() const { return config_; }
  /// beams + 2 (goal distance, bearing) + 2 (v, omega) + 5 * people_obs
  int observationSize() const;
  double maxSpeed() const { return max_speed_; }
  double maxTurn() const { return max_turn_; }

  /// Starts an episode from its world seed: the world reset, the task drawn, one control period
  /// (at least one lidar period) stepped at rest so that the first observation has a scan and
  /// the people in their places. Writes the observation.
  void reset(std::uint64_t episode_seed, float* obs);
  /// Applies an action (two floats (v, omega), clipped to the limits; or, discrete, an index in
  /// action[0]) for one control period and writes the next observation. Throws
  /// std::logic_error after the episode ended.
  NavStep step(const float* action, float* obs);
  /// Starts an episode at a given task (for tests, and the Navigator's comparison).
  void resetTo(std::uint64_t episode_seed, const NavTask& task, float* obs);

  /// The episode of `episode_seed` driven by tmprl's own Navigator instead of a policy: the same
  /// task, the same world, the same time limit, the goal radius as its tolerance and no heading
  /// asked at the goal. It succeeds when
  /// the Navigator reaches the goal without touching anything; a touch is a collision (of the
  /// first kind touched), as it would end a policy's episode. Returns the episode with its metrics.
  const NavEpisode& driveWithNavigator(std::uint64_t episode_seed);

  /// While on, every episode from the next reset is recorded (a frame per control step, the
  /// scans, the planner's shortest path, the outcome), for `tmprl replay`. Off by default.
  void setRecording(bool on) { recording_ = on; }
  bool recording() const { return recording_; }
  /// Writes the latest recorded episode (whole or as far as it went) to `file`. Throws
  /// std::runtime_error when nothing was recorded or the file cannot be written.
  void writeRecording(const std::filesystem::path& file) const;

  const NavEpisode& episode() const { return episode_; }
  sim::World& world() { return *world_; }
  planning::MotionPlanner& planner() { return *planner_; }
  /// The doors open now, as the planner takes them.
  planning::DoorSet openDoors() const;

 private:
  void begin(std::uint64_t episode_seed);
  void start(const NavTask& task, float* obs);
  void observe(float* obs);
  bool collided(int person_contacts_before);
  void finish(NavEnd end);
  double personalSpaceIntrusion(std::size_t first) const;

  world::WorldSpec spec_;
  NavEnvConfig config_;
  std::unique_ptr<planning::MotionPlanner> planner_;
  std::unique_ptr<sim::World> world_;
  double max_speed_ = 0.0, max_turn_ = 0.0;
  std::int64_t steps_per_control_ = 10;
  std::vector<sim::Twist> discrete_;
  NavEpisode episode_;
  double t0_ = 0.0;  // the world's time at the episode's start
  world::Trajectory trajectory_;
  world::PeopleRecord people_;
  std::vector<sim::PersonState> scratch_people_;
  bool recording_ = false;
  Recorder recorder_;
  bool recorded_ = false;  // an episode was recorded since recording was turned on
};

}  // namespace tmprl::learning
