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

void Rng::normalPairs(double* out, std::size_t n) {
  // The candidates in turn, each kept or not without a branch (a rejected one is overwritten by
  // the next); then the logarithms and roots, which do not depend on one another.
  const std::size_t pairs = (n + 1) / 2;
  std::vector<double> us(pairs), vs(pairs), ss(pairs), logs(pairs);
  std::size_t kept = 0;
  while (kept < pairs) {
    const double u = 2.0 * uniform() - 1.0;
    const double v = 2.0 * uniform() - 1.0;
    const double s = u * u + v * v;
    us[kept] = u;
    vs[kept] = v;
    ss[kept] = s;
    kept += static_cast<std::size_t>(s < 1.0 && s != 0.0);
  }
  for (std::size_t i = 0; i < pairs; ++i) logs[i] = std::log(ss[i]);
  for (std::size_t i = 0; i < pairs; ++i) {
    const double f = std::sqrt(-2.0 * logs[i] / ss[i]);
    out[2 * i] = us[i] * f;
    if (2 * i + 1 < n) out[2 * i + 1] = vs[i] * f;
  }
}

}  // namespace tmprl
