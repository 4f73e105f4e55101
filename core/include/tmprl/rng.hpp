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
  /// n standard normals into out by Marsaglia and Tsang's ziggurat (128 layers): one 64-bit draw
  /// each, its low 7 bits choosing the layer and its high 32 the point (so the two are
  /// independent), with a logarithm or an exponential only in the wedges and the tail, about one
  /// draw in forty. Faster than normal() by several times and not the same numbers: for a
  /// lidar scan's noise (docs/simulation.md, "Lidar").
  void zigguratNormals(double* out, std::size_t n);

 private:
  std::uint64_t s_[4];
};

}  // namespace tmprl
