#pragma once
// NavBatch: n motion-level environments (nav_env.hpp) stepped together on a pool of threads,
// their observations, rewards and flags written straight into caller-owned arrays (numpy's, from
// Python: tmprl.vector.NavVectorEnv). Every environment owns its world; they share one roadmap.
// Environment i is stepped by whichever thread takes it, and nothing is shared between them
// while they step, so the same seeds give the same trajectories on any number of threads.
//
// Autoreset follows Gymnasium 1.x's NEXT_STEP mode: the step after an episode ends resets that
// environment (its action is ignored), returning the first observation of the next episode with
// reward 0 and both flags false, and reset_now[i] set.
//
// Seeds: environment i is seeded base + i (or the seeds reset() is given); its episode k runs in
// the world seed seeds::navEpisode(seed_i, k).
//
//   NavBatch batch(spec, 8, config, /*threads=*/2);
//   batch.reset({}, obs);                       // obs: 8 x observationSize() floats
//   batch.step(actions, obs, rewards, terminated, truncated, reset_now);

#include <cstdint>
#include <memory>
#include <vector>

#include "tmprl/learning/nav_env.hpp"

namespace tmprl::learning {

class NavBatch {
 public:
  /// `threads` <= 0: one per core, at most n.
  NavBatch(const world::WorldSpec& spec, int n, const NavEnvConfig& config, int threads = 0,
           std::uint64_t seed = 0, bool autoreset = true);
  ~NavBatch();
  NavBatch(const NavBatch&) = delete;
  NavBatch& operator=(const NavBatch&) = delete;

  int size() const { return static_cast<int>(envs_.size()); }
  int threads() const;
  int observationSize() const { return envs_.front()->observationSize(); }
  /// Floats per environment in the action array: 2, or 1 (an index) when discrete.
  int actionSize() const { return envs_.front()->config().discrete ? 1 : 2; }
  const NavEnvConfig& config() const { return envs_.front()->config(); }

  /// Starts every environment's next episode. `seeds` empty: each goes on with its own seed;
  /// else one per environment, and episodes count from 0 again. Writes n observations.
  void reset(const std::vector<std::uint64_t>& seeds, float* obs);
  /// Starts environment i's next episode alone (or at a new seed), writing its observation.
  void resetOne(int i, const std::uint64_t* seed, float* obs_i);
  /// Runs exactly the episode of world seed `episode_seed` in environment i (held-out
  /// evaluations); its own seed and episode count are left as they were.
  void resetEpisode(int i, std::uint64_t episode_seed, float* obs_i);
  /// One control period for every environment; `reset_now` (may be null) marks those that were
  /// autoreset instead of stepped. Each array holds n entries (obs: n x observationSize()).
  void step(const float* actions, float* obs, float* rewards, std::uint8_t* terminated,
            std::uint8_t* truncated, std::uint8_t* reset_now);
  /// `steps` calls of step() with the same actions, all in C++: what stepping the worlds costs
  /// without the caller between steps (python3 -m tmprl.bench nav's baseline). Returns the
  /// environment steps taken (autoresets not counted).
  std::int64_t run(int steps, const float* actions);

  NavEnv& env(int i) { return *envs_[static_cast<std::size_t>(i)]; }
  const NavEnv& env(int i) const { return *envs_[static_cast<std::size_t>(i)]; }
  /// Episodes environment i has begun since its seed was set.
  std::uint64_t episodesBegun(int i) const { return episode_counter_[static_cast<std::size_t>(i)]; }

 private:
  class Pool;
  std::uint64_t nextEpisodeSeed(int i);
  void stepOne(int i, const float* action, float* obs, float* reward, std::uint8_t* terminated,
               std::uint8_t* truncated, std::uint8_t* reset_now);

  std::unique_ptr<planning::MotionPlanner> planner_;  // the roadmap every environment shares
  std::vector<std::unique_ptr<NavEnv>> envs_;
  std::vector<std::uint64_t> seeds_;
  std::vector<std::uint64_t> episode_counter_;
  std::vector<char> needs_reset_;
  bool autoreset_ = true;
  std::unique_ptr<Pool> pool_;
};

}  // namespace tmprl::learning
