#pragma once
// The pedestrian model: the social force model of Helbing and Molnár (1995), in the exponential
// form of Helbing, Farkas and Vicsek (2000), per unit mass. A person i at p_i with velocity v_i,
// heading for a target with preferred speed v0_i, accelerates by
//
//   a_i = (v0_i e_i - v_i) / tau                                   (driving: toward the target)
//       + sum_j A_p exp((r_i + r_j - d_ij) / B_p) n_ij w(phi_ij)  (other people)
//       +       A_r exp((r_i + r_R - d_iR) / B_r) n_iR w(phi_iR)  (the robot)
//       + sum_W A_w exp((r_i - d_iW) / B_w) n_iW                   (walls, obstacles, closed doors)
//
// with d the distance between centres (to the nearest point of a wall), n the unit vector
// pointing away from the other, and the anisotropy w(phi) = lambda + (1 - lambda)(1 + cos phi)/2,
// phi the angle between i's direction of motion and the direction to the other: what is ahead
// matters more than what is behind. |v_i| is capped at max_speed_factor * v0_i. The physics adds
// the contact forces: a person is a body like the robot, and never passes through anything.
// docs/people.md has the parameters and the reasons for them.

#include "tmprl/world/geometry.hpp"

namespace tmprl::sim {

struct SocialForceParams {
  double relaxation_time = 0.5;   ///< tau, s
  double person_strength = 2.1;   ///< A_p, m/s^2
  double person_range = 0.3;      ///< B_p, m
  double robot_strength = 6.0;    ///< A_r, m/s^2: people keep clear of the robot
  double robot_range = 0.4;       ///< B_r, m
  double wall_strength = 10.0;    ///< A_w, m/s^2
  double wall_range = 0.1;        ///< B_w, m
  double anisotropy = 0.35;       ///< lambda: 1 is isotropic
  double max_speed_factor = 1.3;  ///< |v| <= factor * v0
  double cutoff = 2.0;            ///< m beyond contact: farther neighbours and walls are ignored
  double arrival_distance = 0.4;  ///< m: a waypoint is reached this close
};

/// (v0 e - v) / tau, e the unit vector toward `target` (zero at the target).
world::Vec2 drivingAcceleration(const world::Vec2& position, const world::Vec2& velocity,
                                const world::Vec2& target, double preferred_speed,
                                const SocialForceParams& p);
/// The anisotropy factor w for a neighbour in direction `to_other` of a body moving with `velocity`.
double anisotropy(const world::Vec2& velocity, const world::Vec2& to_other, double lambda);
/// The repulsion of a disc (another person, or the robot) of radius `other_radius` at `other`.
world::Vec2 discRepulsion(const world::Vec2& position, const world::Vec2& velocity, double radius,
                          const world::Vec2& other, double other_radius, double strength, double range,
                          const SocialForceParams& p);
/// The repulsion of a wall whose nearest point to the person is `nearest`.
world::Vec2 wallRepulsion(const world::Vec2& position, double radius, const world::Vec2& nearest,
                          const SocialForceParams& p);
/// The velocity after one step of `dt` under acceleration `a`, capped at max_speed_factor * v0.
world::Vec2 integrateVelocity(const world::Vec2& velocity, const world::Vec2& a, double dt,
                              double preferred_speed, const SocialForceParams& p);

}  // namespace tmprl::sim
