#include "tmprl/sim/social_force.hpp"

#include <cmath>

namespace tmprl::sim {

using world::Vec2;

Vec2 drivingAcceleration(const Vec2& position, const Vec2& velocity, const Vec2& target,
                         double preferred_speed, const SocialForceParams& p) {
  const Vec2 to = target - position;
  const double d = to.norm();
  const Vec2 desired = d > 1e-9 ? Vec2(preferred_speed * to / d) : Vec2::Zero();
  return (desired - velocity) / p.relaxation_time;
}

double anisotropy(const Vec2& velocity, const Vec2& to_other, double lambda) {
  const double speed = velocity.norm(), dist = to_other.norm();
  if (speed < 1e-9 || dist < 1e-9) return 1.0;
  const double cos_phi = velocity.dot(to_other) / (speed * dist);
  return lambda + (1.0 - lambda) * 0.5 * (1.0 + cos_phi);
}

Vec2 discRepulsion(const Vec2& position, const Vec2& velocity, double radius, const Vec2& other,
                   double other_radius, double strength, double range, const SocialForceParams& p) {
  const Vec2 away = position - other;
  const double d = away.norm();
  if (d < 1e-9 || d - radius - other_radius > p.cutoff) return Vec2::Zero();
  const Vec2 n = away / d;
  return strength * std::exp((radius + other_radius - d) / range) *
         anisotropy(velocity, -away, p.anisotropy) * n;
}

Vec2 wallRepulsion(const Vec2& position, double radius, const Vec2& nearest, const SocialForceParams& p) {
  const Vec2 away = position - nearest;
  const double d = away.norm();
  if (d < 1e-9 || d - radius > p.cutoff) return Vec2::Zero();
  return p.wall_strength * std::exp((radius - d) / p.wall_range) * (away / d);
}

Vec2 integrateVelocity(const Vec2& velocity, const Vec2& a, double dt, double preferred_speed,
                       const SocialForceParams& p) {
  Vec2 v = velocity + dt * a;
  const double cap = p.max_speed_factor * preferred_speed, speed = v.norm();
  if (speed > cap) v *= cap / speed;
  return v;
}

}  // namespace tmprl::sim
