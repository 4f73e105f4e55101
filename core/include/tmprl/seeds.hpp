#pragma once
// Every seed stream of tmprl, derived here and nowhere else (docs/experiments.md, "Seeds"). A run
// has one seed; each component takes the stream named for it, so adding a draw in one never
// shifts another's. A stream is derived from a base seed and a name (FNV-1a of the name, then
// splitmix64), or from a base seed and an index (a run, an episode).
//
//   sim::World world(spec, seed);          // doors(seed), lidar(seed), people(seed) inside
//   Rng explore(seeds::exploration(experiment_seed, "tmp-rl", run));

#include <cstdint>
#include <string>
#include <string_view>

#include "tmprl/rng.hpp"

namespace tmprl::seeds {

/// Mixes a base seed with a stream name.
std::uint64_t derive(std::uint64_t seed, std::string_view name);
/// Mixes a base seed with an index.
std::uint64_t derive(std::uint64_t seed, std::uint64_t index);

// --- a world's streams (sim::World, from the world's seed) -------------------------------------
Rng doors(std::uint64_t world_seed);  ///< the doors' open times
/// The seed of robot `robot`'s lidar noise (robot 0's is the world's; docs/fleet.md). Each of
/// its scans draws from a stream of its own, lidarScan(that seed, the scan's number): a scan
/// that is not taken (quiet time, docs/simulation.md) costs nothing and moves no other scan.
std::uint64_t lidar(std::uint64_t world_seed, int robot = 0);
/// The noise of a robot's `scan`-th noisy scan (counted from 0 at the world's seeding).
Rng lidarScan(std::uint64_t lidar_seed, std::uint64_t scan);
Rng people(std::uint64_t world_seed);  ///< the people's and crowds' walks

// --- planning ---------------------------------------------------------------------------------
/// The motion planner's roadmap sampler, from the planner's seed.
std::uint64_t roadmap(std::uint64_t planner_seed);

// --- experiments and deployments (from the experiment's seed) ---------------------------------
/// The world seed of episode `episode` of run `run`: every job draws its episodes' worlds from
/// index run * 1 000 000 + episode of the "episode" stream.
std::uint64_t episode(std::uint64_t experiment_seed, int run, int episode);
/// The experiment's motion planner (its roadmap), shared by all of its jobs.
std::uint64_t motion(std::uint64_t experiment_seed);
/// An agent's exploration in one run.
std::uint64_t exploration(std::uint64_t experiment_seed, const std::string& agent, int run);
/// The task draws of one run of a deployment: the same for every agent of the run.
std::uint64_t deploymentTasks(std::uint64_t experiment_seed, int run);
/// The world of day `day` of run `run` of a fleet's deployment (docs/fleet.md): one world for
/// the whole day, reset at its start.
std::uint64_t fleetDay(std::uint64_t experiment_seed, int run, int day);
/// The oracle's executions of a task's plans in one window of the day.
std::uint64_t oracle(std::uint64_t experiment_seed, const std::string& task, int window);
/// The same on one day of a calendar (a world whose doors follow traces).
std::uint64_t oracle(std::uint64_t experiment_seed, const std::string& task, int day, int window);
/// Execution `execution` of a plan measured for Table 2 (its world's seed), from the measure's seed.
std::uint64_t table2(std::uint64_t measure_seed, int execution);

// --- motion-level environments (tmprl.env.NavEnv, learning/nav_env.hpp) -----------------------
/// The world seed of episode `episode` of an environment seeded `env_seed`.
std::uint64_t navEpisode(std::uint64_t env_seed, std::uint64_t episode);
/// The draws of an episode's start and goal, from its world seed.
Rng navScenario(std::uint64_t episode_seed);

// --- benchmarks --------------------------------------------------------------------------------
/// A benchmark's own draws (its poses, its problems), named.
Rng bench(std::uint64_t seed, std::string_view name);

}  // namespace tmprl::seeds
