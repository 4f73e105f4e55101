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

namespace {

// The ziggurat's 128 layers of equal area v under the density f(x) = exp(-x^2/2), the base
// layer holding the tail beyond r (Marsaglia and Tsang, "The Ziggurat Method for Generating
// Random Variables", 2000). Layer i's point x = j * w[i] for the signed 32-bit j; it lies inside
// the curve outright when |j| < k[i], and f[i] is the density at the layer's right edge.
struct Ziggurat {
  static constexpr double kR = 3.442619855899;          // where the tail begins
  static constexpr double kArea = 9.91256303526217e-3;  // of every layer
  std::uint32_t k[128];
  double w[128], f[128];

  Ziggurat() {
    const double m = 2147483648.0;  // 2^31
    double d = kR, t = kR;
    const double q = kArea / std::exp(-0.5 * d * d);
    k[0] = static_cast<std::uint32_t>((d / q) * m);
    k[1] = 0;
    w[0] = q / m;
    w[127] = d / m;
    f[0] = 1.0;
    f[127] = std::exp(-0.5 * d * d);
    for (int i = 126; i >= 1; --i) {
      d = std::sqrt(-2.0 * std::log(kArea / d + std::exp(-0.5 * d * d)));
      k[i + 1] = static_cast<std::uint32_t>((d / t) * m);
      t = d;
      f[i] = std::exp(-0.5 * d * d);
      w[i] = d / m;
    }
  }
};

const Ziggurat& ziggurat() {
  static const Ziggurat z;
  return z;
}

}  // namespace

void Rng::zigguratNormals(double* out, std::size_t n) {
  const Ziggurat& z = ziggurat();
  for (std::size_t k = 0; k < n; ++k) {
    for (;;) {
      const std::uint64_t bits = next();
      const int layer = static_cast<int>(bits & 127u);
      const auto j = static_cast<std::int32_t>(static_cast<std::uint32_t>(bits >> 32));
      const double x = j * z.w[layer];
      const std::uint32_t magnitude =
          j < 0 ? 0u - static_cast<std::uint32_t>(j) : static_cast<std::uint32_t>(j);
      if (magnitude < z.k[layer]) {  // inside the curve: most draws end here
        out[k] = x;
        break;
      }
      if (layer == 0) {  // the tail beyond r, by Marsaglia's exponential method
        double tx, ty;
        do {
          tx = -std::log(1.0 - uniform()) / Ziggurat::kR;
          ty = -std::log(1.0 - uniform());
        } while (ty + ty < tx * tx);
        out[k] = j > 0 ? Ziggurat::kR + tx : -(Ziggurat::kR + tx);
        break;
      }
      // The wedge between the layer's rectangle and the curve.
      if (z.f[layer] + uniform() * (z.f[layer - 1] - z.f[layer]) < std::exp(-0.5 * x * x)) {
        out[k] = x;
        break;
      }
    }
  }
}

}  // namespace tmprl
