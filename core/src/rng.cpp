#include "tmprl/rng.hpp"

#include "splitmix.hpp"

#include <cmath>
#include <vector>

namespace tmprl {
namespace {

std::uint64_t rotl(std::uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}

}  // namespace

Rng::Rng(std::uint64_t seed) {
  std::uint64_t state = seed;
  for (auto& word : s_) word = detail::splitmix64(state);
}

std::uint64_t Rng::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

double Rng::uniform(double lo, double hi) {
  return lo + (hi - lo) * uniform();
}

std::uint64_t Rng::below(std::uint64_t n) {
  // Lemire's nearly divisionless method would be faster; rejection keeps it exact and simple.
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
  std::uint64_t x;
  do {
    x = next();
  } while (x >= limit);
  return x % n;
}

double Rng::normal() {
  // Marsaglia's polar method; the second variate is dropped so the stream has no hidden state.
  double u, v, s;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  return u * std::sqrt(-2.0 * std::log(s) / s);
}

void Rng::normals(double* out, std::size_t n) {
  // normal()'s draws and arithmetic in two passes. First every candidate pair in turn, kept or
  // not without a branch (a rejected one is overwritten by the next), until n are kept: the
  // stream ends where n calls of normal() leave it. Then the logarithms and roots, which do
  // not depend on one another and so overlap in the pipeline.
  std::vector<double> us(n), ss(n), logs(n);
  std::size_t kept = 0;
  while (kept < n) {
    const double u = 2.0 * uniform() - 1.0;
    const double v = 2.0 * uniform() - 1.0;
    const double s = u * u + v * v;
    us[kept] = u;
    ss[kept] = s;
    kept += static_cast<std::size_t>(s < 1.0 && s != 0.0);
  }
  for (std::size_t i = 0; i < n; ++i) logs[i] = std::log(ss[i]);
  for (std::size_t i = 0; i < n; ++i) out[i] = us[i] * std::sqrt(-2.0 * logs[i] / ss[i]);
}

}  // namespace tmprl
