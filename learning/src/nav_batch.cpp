// NavBatch (nav_batch.hpp): environments on a pool of threads, with NEXT_STEP autoreset.
#include "tmprl/learning/nav_batch.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "tmprl/seeds.hpp"

namespace tmprl::learning {

// Persistent workers that, with the calling thread, share out the indices of one job at a time
// (each index to whichever thread takes it next). The first exception a job throws is rethrown
// to the caller once every thread has finished.
class NavBatch::Pool {
 public:
  explicit Pool(int threads) {
    for (int t = 1; t < threads; ++t) workers_.emplace_back([this] { loop(); });
  }
  ~Pool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
      ++generation_;
    }
    wake_.notify_all();
    for (auto& w : workers_) w.join();
  }
  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  void run(int n, const std::function<void(int)>& job) {
    if (workers_.empty() || n <= 1) {
      for (int i = 0; i < n; ++i) job(i);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job_ = &job;
      count_ = n;
      next_.store(0);
      busy_ = static_cast<int>(workers_.size());
      error_ = nullptr;
      ++generation_;
    }
    wake_.notify_all();
    work();
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
    job_ = nullptr;
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void work() {
    for (;;) {
      const int i = next_.fetch_add(1);
      if (i >= count_) return;
      try {
        (*job_)(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!error_) error_ = std::current_exception();
      }
    }
  }
  void loop() {
    std::uint64_t seen = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return generation_ != seen; });
      seen = generation_;
      if (stop_) return;
      lock.unlock();
      work();
      lock.lock();
      if (--busy_ == 0) done_.notify_one();
    }
  }

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::uint64_t generation_ = 0;
  bool stop_ = false;
  const std::function<void(int)>* job_ = nullptr;
  int count_ = 0;
  std::atomic<int> next_{0};
  int busy_ = 0;
  std::exception_ptr error_;
};

NavBatch::NavBatch(const world::WorldSpec& spec, int n, const NavEnvConfig& config, int threads,
                   std::uint64_t seed, bool autoreset)
    : autoreset_(autoreset) {
  if (n < 1) throw std::invalid_argument("a batch has at least one environment");
  planner_ = std::make_unique<planning::MotionPlanner>(spec, config.planner_seed);
  for (int i = 0; i < n; ++i) envs_.push_back(std::make_unique<NavEnv>(spec, config, planner_->share()));
  for (int i = 0; i < n; ++i) seeds_.push_back(seed + static_cast<std::uint64_t>(i));
  episode_counter_.assign(static_cast<std::size_t>(n), 0);
  needs_reset_.assign(static_cast<std::size_t>(n), 1);
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  pool_ = std::make_unique<Pool>(std::min(threads, n));
}

NavBatch::~NavBatch() = default;

int NavBatch::threads() const {
  return pool_->threads();
}

std::uint64_t NavBatch::nextEpisodeSeed(int i) {
  const auto k = static_cast<std::size_t>(i);
  return seeds::navEpisode(seeds_[k], episode_counter_[k]++);
}

void NavBatch::resetOne(int i, const std::uint64_t* seed, float* obs_i) {
  const auto k = static_cast<std::size_t>(i);
  if (seed) {
    seeds_[k] = *seed;
    episode_counter_[k] = 0;
  }
  envs_[k]->reset(nextEpisodeSeed(i), obs_i);
  needs_reset_[k] = 0;
}

void NavBatch::resetEpisode(int i, std::uint64_t episode_seed, float* obs_i) {
  envs_[static_cast<std::size_t>(i)]->reset(episode_seed, obs_i);
  needs_reset_[static_cast<std::size_t>(i)] = 0;
}

void NavBatch::reset(const std::vector<std::uint64_t>& seeds, float* obs) {
  if (!seeds.empty() && seeds.size() != envs_.size())
    throw std::invalid_argument("reset takes one seed per environment (" + std::to_string(envs_.size()) +
                                "), not " + std::to_string(seeds.size()));
  const int m = observationSize();
  pool_->run(size(),
             [&](int i) { resetOne(i, seeds.empty() ? nullptr : &seeds[i], obs + std::size_t(i) * m); });
}

void NavBatch::stepOne(int i, const float* action, float* obs, float* reward, std::uint8_t* terminated,
                       std::uint8_t* truncated, std::uint8_t* reset_now) {
  const auto k = static_cast<std::size_t>(i);
  if (needs_reset_[k]) {
    if (!autoreset_) throw std::logic_error("the episode has ended: call reset()");
    resetOne(i, nullptr, obs);
    *reward = 0.0f;
    *terminated = *truncated = 0;
    if (reset_now) *reset_now = 1;
    return;
  }
  const NavStep s = envs_[k]->step(action, obs);
  *reward = s.reward;
  *terminated = s.terminated;
  *truncated = s.truncated;
  if (reset_now) *reset_now = 0;
  needs_reset_[k] = s.terminated || s.truncated;
}

void NavBatch::step(const float* actions, float* obs, float* rewards, std::uint8_t* terminated,
                    std::uint8_t* truncated, std::uint8_t* reset_now) {
  const int m = observationSize(), a = actionSize();
  pool_->run(size(), [&](int i) {
    const auto k = static_cast<std::size_t>(i);
    stepOne(i, actions + k * a, obs + k * m, rewards + k, terminated + k, truncated + k,
            reset_now ? reset_now + k : nullptr);
  });
}

std::int64_t NavBatch::run(int steps, const float* actions) {
  const std::size_t n = envs_.size();
  std::vector<float> obs(n * static_cast<std::size_t>(observationSize())), rewards(n);
  std::vector<std::uint8_t> term(n), trunc(n), reset_now(n);
  std::int64_t stepped = 0;
  for (int s = 0; s < steps; ++s) {
    step(actions, obs.data(), rewards.data(), term.data(), trunc.data(), reset_now.data());
    for (std::uint8_t r : reset_now) stepped += r ? 0 : 1;
  }
  return stepped;
}

}  // namespace tmprl::learning
