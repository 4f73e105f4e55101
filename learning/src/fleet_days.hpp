#pragma once
// The working days of a fleet (docs/fleet.md, "Fleet deployments"; private to tmprl::learning):
// the first `deployment.robots` robots of the world live through each day together in one world,
// stepped in lockstep in one thread. Tasks come from one stream, the deployment's draws, and each
// goes to the robot free first (the least free time; the lowest number on a tie). A robot free
// at time t takes its next task then: it is lifted onto the task's start landmark once no robot
// and no person stands within its footprint and kStartClearance, plans, and executes its plan's
// actions in physics, its drives through the FleetNavigator, while the others do theirs. When
// the task ends the robot leaves the floor (it is parked far outside the building, where nothing
// sees it) and is free again after the drawn gap. Each day starts with a fresh world (seeded
// seeds::fleetDay) and every robot at its own start.
//
//   FleetLearners learners(3, /*shared=*/true, make);  // one learner for all three
//   runFleetDays(setup, world, sink, stop_now);

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "job.hpp"
#include "tmprl/learning/agent.hpp"
#include "tmprl/learning/recording.hpp"
#include "tmprl/learning/results.hpp"
#include "tmprl/sim/world.hpp"

namespace tmprl::learning {

/// What a fleet's episode adds to its episodes.csv row (fleet.csv, docs/fleet.md "Measures").
struct FleetEpisodeRow {
  std::string agent;
  int run = 0, episode = 0;
  std::string robot;        ///< the robot's name
  int learner = 0;          ///< which learner planned it: 0 when shared, else the robot's number
  double free_from = 0.0;   ///< time of day the robot was free for its next task (s since midnight)
  double taken = 0.0;       ///< time of day it took this one
  double start_wait = 0.0;  ///< s waited for the start landmark to clear
  double held = 0.0;        ///< s of its drives slowed (below half its top speed) near another robot
  int gave_way = 0;         ///< times it gave way to another robot
  double giving_way = 0.0;  ///< s it spent giving way
  int synergies = 0;        ///< open_door actions that found the door opened for another robot
  int touches_driven = 0;   ///< touches with a robot that this robot drove into
  int touches_taken = 0;    ///< touches in which another robot drove into this one, standing
  /// The conflict: seconds lost to other robots.
  double conflict() const { return start_wait + held + giving_way; }
};
std::string fleetCsvHeader();
std::string toCsv(const FleetEpisodeRow& row);

/// The learners of a fleet: one per robot (independent), or one that every robot's executions
/// update and every robot plans with (shared).
class FleetLearners {
 public:
  /// `make(k)` builds learner k (k = 0 when shared; else the robot's number).
  FleetLearners(int robots, bool shared, const std::function<std::unique_ptr<Agent>(int)>& make);
  Agent& of(int robot) { return *agents_[index(robot)]; }
  int index(int robot) const { return shared_ ? 0 : robot; }
  bool shared() const { return shared_; }

 private:
  bool shared_;
  std::vector<std::unique_ptr<Agent>> agents_;
};

/// One fleet job: its agent and run, and where its rows go.
struct FleetJob {
  const JobContext& ctx;
  planning::TaskPlanner& planner;
  planning::MotionPlanner& motion;
  AgentKind kind;
  AgentParams params;
  std::string agent_name;
  int run = 0;
  bool shared = false;
  std::function<void(const EpisodeRow&, const FleetEpisodeRow&)> write_episode;
  std::function<void(const ActionRow&)> write_action;
  /// Recordings for tmprl replay (docs/rendering.md), of the robot each episode was done by, the
  /// others drawn with it: none when `record` is false; else each plan's first execution in the
  /// job (every episode with `record_all`) and the job's last episode, as RECORDINGS/NAME-epNNNN.rec.
  bool record = false, record_all = false;
  std::filesystem::path recordings;
  std::string job_name;
  /// Drawn drives (each plan's first execution in the job, and its last episode) go to
  /// TRAJECTORIES/NAME-epNNNN.csv, with the people present beside them when the world has people;
  /// none when `trajectories` is empty.
  std::filesystem::path trajectories;
  bool people = false;
};

/// m between two footprints below which a robot is not lifted onto its start.
constexpr double kStartClearance = 0.3;
/// m between two footprints within which a slow robot counts as held by the other.
constexpr double kHeldWithin = 1.0;

/// Every day of the deployment in `world` (the config's world with its fleet). `stop_now()` is
/// asked before each task is handed out; true stops the job there (returns false).
bool runFleetDays(const FleetJob& job, sim::World& world, const std::function<bool()>& stop_now);

}  // namespace tmprl::learning
