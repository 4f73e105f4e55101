#pragma once
// Navigation and social-navigation metrics of one recorded drive (docs/metrics.md has every
// definition with its equation and its source). They are pure functions of what was recorded:
// the robot's poses, the people present at the same times, the shortest path, and the outcome.
// `tmprl navigate --json`, experiments, tmprl.env.NavEnv's end-of-episode info and the
// deployment report all call computeNavMetrics, so a figure means the same thing everywhere.
//
// Every distance to a person is a clearance: centre distance minus the robot's and the person's
// radii (0 when they touch), as Hall's zones are distances between bodies.
//
//   DriveRecord d(trajectory, people);
//   d.success = true; d.shortest_path = planner.cost(start, goal, doors);
//   NavMetrics m = computeNavMetrics(d);
//   double spl = m.spl;

#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tmprl/world/trajectory.hpp"

namespace tmprl::world {

/// Collisions of a drive, by what the robot hit: walls (and doors and furniture), people, robots.
struct Collisions {
  int wall = 0;
  int person = 0;
  int robot = 0;
  int total() const { return wall + person + robot; }
};

/// What a drive's metrics are computed from.
struct DriveRecord {
  DriveRecord(const Trajectory& trajectory, const PeopleRecord& people)
      : trajectory(trajectory), people(people) {}
  const Trajectory& trajectory;  ///< the robot's poses, at a regular rate (the controller's)
  const PeopleRecord& people;    ///< the people present at the same times (may be empty)
  double robot_radius = 0.25;    ///< m
  Vec2 goal = Vec2::Zero();      ///< where the drive was going (for path irregularity)
  /// The heading the goal asked for, if any: turning to it at the end is needed turning too.
  std::optional<double> goal_yaw;
  /// m, of the shortest collision-free path from the start to the goal (the motion planner's);
  /// 0 or less when unknown, and SPL is then NaN.
  double shortest_path = 0.0;
  bool success = false;  ///< the goal was reached
  bool timeout = false;  ///< the drive ran out of time
  Collisions collisions;
};

/// Proxemic zones (Hall 1966), as clearances in metres.
constexpr double kIntimateZone = 0.45;
constexpr double kPersonalZone = 1.2;
constexpr double kSocialZone = 3.6;
/// Personal-space compliance threshold (iGibson's social navigation task), m of clearance.
constexpr double kPersonalSpaceCompliance = 0.5;

struct NavMetrics {
  bool success = false;
  bool timeout = false;
  Collisions collisions;
  double time = 0.0;           ///< s from the first sample to the last
  double path_length = 0.0;    ///< m driven
  double shortest_path = 0.0;  ///< m (as given)
  double spl = 0.0;            ///< S * l / max(p, l); NaN when l is unknown
  /// rad/m of turning beyond what facing the goal (and then its heading, if asked) needs
  double path_irregularity = 0.0;
  /// m: the least clearance to any person over the drive; +inf with nobody present.
  double min_person_distance = std::numeric_limits<double>::infinity();
  /// fraction of the drive's time with no person within kPersonalSpaceCompliance (1 with nobody).
  double personal_space_compliance = 1.0;
  double time_intimate = 0.0;  ///< s with the nearest person's clearance in [0, 0.45)
  double time_personal = 0.0;  ///< s in [0.45, 1.2)
  double time_social = 0.0;    ///< s in [1.2, 3.6)
  /// s: the least time to collision with a person at constant velocities; +inf when never on course.
  double min_time_to_collision = std::numeric_limits<double>::infinity();
  double mean_jerk = 0.0;  ///< m/s^3: mean magnitude of the third derivative of position
};

NavMetrics computeNavMetrics(const DriveRecord& drive);

/// The metrics as named numbers, in one fixed order, under the names every output uses (JSON
/// keys, CSV columns, Python's info): success and timeout as 0/1, collisions by type and in
/// total, then the rest. +inf stays +inf (JSON writers print null), NaN stays NaN.
std::vector<std::pair<std::string, double>> metricFields(const NavMetrics& m);

/// The time until two discs moving at constant velocities first touch: positions p (relative,
/// other minus robot), velocity v (relative), radii summing to r. 0 when they already overlap;
/// +inf when they never will.
double timeToCollision(const Vec2& p, const Vec2& v, double r);

}  // namespace tmprl::world
