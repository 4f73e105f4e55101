// The exact planar ray caster behind the lidar.
//
// For a scan from origin o with rays at angles theta_i = angle0 + i * increment, each segment
// [a, b] is visited once: the angular interval it subtends from o gives the range of ray
// indices that can meet it, and only those rays are intersected with it. A ray meets segment
// a + s (b - a) at t = cross(a - o, e) / cross(d, e), e = b - a, when 0 <= s <= 1. A circle
// subtends atan2(c - o) +- asin(r / |c - o|) and is met at t = d.(c - o) - sqrt(r^2 - h^2).
// Work per scan is O(shapes + rays * depth), instead of rays * shapes.
#include <algorithm>
#include <cmath>

#include "planar_caster.hpp"

namespace tmprl::sim {

using world::cross;
using world::kPi;

void lidarAngles(const LidarSpec& spec, double& angle_min, double& increment) {
  const bool full = spec.fov >= 2.0 * kPi - 1e-9;
  if (full || spec.rays == 1) {
    angle_min = 0.0;
    increment = full ? 2.0 * kPi / spec.rays : 0.0;
  } else {
    angle_min = -0.5 * spec.fov;
    increment = spec.fov / (spec.rays - 1);
  }
}

namespace {

// The ray indices whose angles fall in the world-angle interval [lo, hi] (hi - lo < 2pi).
// A full circle gives one range of indices taken modulo n; a partial fov gives up to two
// (the interval may straddle the angle where the fov's start wraps around).
struct IndexRanges {
  long first[2], last[2];
  int count = 0;
};

IndexRanges raysInInterval(double lo, double hi, double angle0, double increment, int n, bool full) {
  IndexRanges out;
  double start = std::fmod(lo - angle0, 2.0 * kPi);
  if (start < 0) start += 2.0 * kPi;
  const double end = start + (hi - lo);
  const double eps = 1e-9;  // so that grazing rays are not lost
  auto add = [&](double s0, double s1) {
    long first = static_cast<long>(std::ceil((s0 - eps) / increment));
    long last = static_cast<long>(std::floor((s1 + eps) / increment));
    if (!full) {
      first = std::max(first, 0L);
      last = std::min(last, static_cast<long>(n - 1));
    }
    if (last >= first) {
      out.first[out.count] = first;
      out.last[out.count] = last;
      ++out.count;
    }
  };
  add(start, end);
  if (!full && end > 2.0 * kPi) add(start - 2.0 * kPi, end - 2.0 * kPi);
  return out;
}

}  // namespace

PlanarCaster::PlanarCaster(double angle_min, double increment, int n)
    : angle_min_(angle_min), increment_(increment), n_(n), full_(std::abs(increment * n - 2.0 * kPi) < 1e-9) {
  for (int i = 0; i < n; ++i) {
    const double a = angle_min + increment * i;
    relative_.emplace_back(std::cos(a), std::sin(a));
  }
  dirs_.resize(n);
  best_.resize(n);
}

void PlanarCaster::cast(const PlanarScene& scene, const Pose2& sensor, double range_max,
                        std::vector<float>& out) {
  const Vec2 o = sensor.position;
  const double c = std::cos(sensor.yaw), s = std::sin(sensor.yaw);
  for (int i = 0; i < n_; ++i) {
    const Vec2& r = relative_[i];
    dirs_[i] = Vec2(c * r.x() - s * r.y(), s * r.x() + c * r.y());
  }
  std::fill(best_.begin(), best_.end(), range_max);
  const double angle0 = sensor.yaw + angle_min_;
  const double range2 = range_max * range_max;
  auto visit = [&](long first, long last, auto&& hit) {
    for (long k = first; k <= last; ++k) {
      const int i = static_cast<int>(full_ ? k % n_ : k);
      const double t = hit(dirs_[i]);
      if (t >= 0.0 && t < best_[i]) best_[i] = t;
    }
  };

  for (const auto& seg : scene.segments) {
    const Vec2 a = seg.a - o, b = seg.b - o;
    const Vec2 e = b - a;
    // Cull: nearest point farther than the range.
    const double len2 = e.squaredNorm();
    const double tt = len2 > 0 ? std::clamp(-a.dot(e) / len2, 0.0, 1.0) : 0.0;
    if ((a + tt * e).squaredNorm() > range2) continue;
    const double side = cross(a, b);
    if (std::abs(side) < 1e-14) continue;  // seen edge-on: no width to hit (its neighbours cover it)
    // Angular interval swept from a to b, counter-clockwise when side > 0.
    double lo = std::atan2(a.y(), a.x()), hi = std::atan2(b.y(), b.x());
    if (side < 0) std::swap(lo, hi);
    if (hi < lo) hi += 2.0 * kPi;
    const IndexRanges r = raysInInterval(lo, hi, angle0, increment_, n_, full_);
    const double num = cross(a, e);
    for (int k = 0; k < r.count; ++k)
      visit(r.first[k], r.last[k], [&](const Vec2& d) {
        const double den = cross(d, e);
        if (std::abs(den) < 1e-15) return -1.0;
        const double u = cross(a, d) / den;  // position along the segment
        return (u >= -1e-12 && u <= 1.0 + 1e-12) ? num / den : -1.0;
      });
  }
  for (const auto& circle : scene.circles) {
    const Vec2 p = circle.c - o;
    const double dist = p.norm();
    if (dist - circle.r > range_max || dist <= circle.r) continue;  // out of range, or sensor inside
    const double mid = std::atan2(p.y(), p.x());
    const double half = std::asin(std::min(1.0, circle.r / dist));
    const IndexRanges r = raysInInterval(mid - half, mid + half, angle0, increment_, n_, full_);
    const double r2 = circle.r * circle.r;
    for (int k = 0; k < r.count; ++k)
      visit(r.first[k], r.last[k], [&](const Vec2& d) {
        const double along = d.dot(p);
        const double h2 = p.squaredNorm() - along * along;
        return h2 > r2 ? -1.0 : along - std::sqrt(r2 - h2);
      });
  }
  out.resize(n_);
  for (int i = 0; i < n_; ++i) out[i] = static_cast<float>(best_[i]);
}

void addRangeNoise(const LidarSpec& spec, Rng& rng, std::vector<float>& ranges) {
  if (spec.noise_stddev <= 0.0) return;
  std::size_t returns = 0;
  for (float r : ranges) returns += r < spec.range_max ? 1 : 0;
  if (returns == 0) return;
  // One normal per return, in ray order, from the ziggurat.
  thread_local std::vector<double> noise;
  noise.resize(returns);
  rng.zigguratNormals(noise.data(), returns);
  std::size_t k = 0;
  for (auto& r : ranges) {
    if (r >= spec.range_max) continue;
    const double noisy = r + spec.noise_stddev * noise[k++];
    r = static_cast<float>(std::clamp(noisy, spec.range_min, spec.range_max));
  }
}

}  // namespace tmprl::sim
