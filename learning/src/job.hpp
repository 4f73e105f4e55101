#pragma once
// One job of an experiment: one agent's one run, every episode of its schedule, executed in
// physics (private to tmprl::learning; the runner in experiment.cpp hands jobs to threads).
//
// Seeds (tmprl/seeds.hpp): episode e of run r uses seeds::episode(seed, r, e) for the world, the
// same for every agent (common random numbers); the agent's exploration stream is
// seeds::exploration(seed, agent, run). A job's files depend on nothing else.

#include <atomic>
#include <filesystem>

#include "tmprl/learning/experiment_config.hpp"
#include "tmprl/planning/motion_planner.hpp"
#include "tmprl/planning/symbolic_domain.hpp"
#include "tmprl/world/trajectory.hpp"
#include "tmprl/world/world_spec.hpp"

namespace tmprl::learning {

/// What every job of one experiment shares, read-only.
struct JobContext {
  explicit JobContext(const ExperimentConfig& c);
  const ExperimentConfig& config;
  world::WorldSpec spec;
  planning::SymbolicDomain domain;
  /// Set by a signal handler: every job stops before its next episode.
  const std::atomic<bool>* stop = nullptr;
};

/// Runs job `job` into PARTS/NAME.episodes.csv and .actions.csv (flushed after every episode),
/// recording drives into PARTS/../trajectories, and marks it done with PARTS/NAME.done. Each
/// episode takes one from `budget` (the tests' simulated kill: none left, and the job stops
/// there without its marker) and adds one to `episodes_done`.
struct JobEnd {
  int episodes = 0;       ///< run by this call
  bool finished = false;  ///< all of them: the job is done (else stopped or killed)
};
JobEnd runJob(const JobContext& context, int job, planning::MotionPlanner& motion,
              const std::filesystem::path& parts, std::atomic<int>& budget, std::atomic<int>& episodes_done);

/// An episode's file in one of a job's folders: DIR/JOB-epNNNN.EXT (trajectories/ for "csv",
/// recordings/ for "rec"), for one robot's jobs and a fleet's alike.
std::filesystem::path episodeFile(const std::filesystem::path& dir, const std::string& job, int episode,
                                  const char* ext);
/// A drawn drive: its poses into `file`, and, given `people`, everyone present beside it
/// (peopleFile(file)).
void writeDrawnDrive(const std::filesystem::path& file, const world::Trajectory& samples,
                     const world::PeopleRecord* people);

}  // namespace tmprl::learning
