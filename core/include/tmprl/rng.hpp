#pragma once
// The random generator. A run has one seed; each component gets its own named stream derived
// from it (doors, lidar noise, planner sampling, exploration...) by tmprl/seeds.hpp, the one
// place where streams are derived, so adding a draw in one component never shifts the draws of
// another. Never seeded from a clock.
//
// The generator is xoshiro256** seeded through splitmix64, and the normal variates use our
// own Marsaglia polar method, so sequences are identical across standard libraries.

#include <cstddef>
#include <cstdint>

namespace tmprl {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);

  std::uint64_t next();  ///< 64 uniform bits
  double uniform();      ///< in [0, 1)
  double uniform(double lo, double hi);
  std::uint64_t below(std::uint64_t n);  ///< uniform integer in [0, n), n > 0
  double normal();                       ///< standard normal
  double normal(double mean, double stddev) { return mean + stddev * normal(); }
  /// n standard normals into out, both of the polar method's variates of each accepted pair
  /// (u f, v f with f = sqrt(-2 ln s / s)), the last pair's second dropped when n is odd: half
  /// the draws, logarithms and roots of n calls of normal(). For a stream that ends with the
  /// batch, such as a lidar scan's noise (seeds::lidarScan), whose second variate is no hidden state.
  void normalPairs(double* out, std::size_t n);

 private:
  std::uint64_t s_[4];
};

}  // namespace tmprl
