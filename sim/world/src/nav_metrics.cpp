// The metrics of one recorded drive (docs/metrics.md): a pass over the robot's samples, each
// weighted by the time until the next, with the people of the latest record at or before it.
#include "tmprl/world/nav_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace tmprl::world {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A people record older than this (s) at a robot sample shows nobody (as peopleAt does).
constexpr double kPeopleMaxAge = 1.0;

// The people of one recorded time, with velocities from the record before (by name).
struct PeopleMoment {
  double t = 0.0;
  struct Person {
    Vec2 position;
    Vec2 velocity;
    double radius;
  };
  std::vector<Person> people;
};

std::vector<PeopleMoment> peopleMoments(const PeopleRecord& record) {
  std::vector<PeopleMoment> out;
  std::vector<const PersonSample*> previous, current;
  double previous_t = 0.0;
  for (std::size_t i = 0; i < record.size();) {
    const double t = record[i].t;
    current.clear();
    PeopleMoment moment;
    moment.t = t;
    for (; i < record.size() && record[i].t == t; ++i) {
      const PersonSample& p = record[i];
      current.push_back(&p);
      Vec2 velocity = Vec2::Zero();
      for (const PersonSample* q : previous)
        if (q->name == p.name && t > previous_t) velocity = (p.position - q->position) / (t - previous_t);
      moment.people.push_back({p.position, velocity, p.radius});
    }
    out.push_back(std::move(moment));
    previous.swap(current);
    previous_t = t;
  }
  return out;
}

// Total turning beyond what facing the goal from the start takes (and turning from that bearing to
// the goal's heading, when it has one), per metre driven.
double pathIrregularity(const Trajectory& tr, const Vec2& goal, const std::optional<double>& goal_yaw,
                        double length) {
  if (tr.size() < 2 || length <= 1e-9) return 0.0;
  double turned = 0.0;
  for (std::size_t k = 1; k < tr.size(); ++k)
    turned += std::abs(wrapAngle(tr[k].pose.yaw - tr[k - 1].pose.yaw));
  const Vec2 to_goal = goal - tr.front().pose.position;
  const double bearing = to_goal.norm() > 1e-9 ? std::atan2(to_goal.y(), to_goal.x()) : tr.front().pose.yaw;
  double needed = std::abs(wrapAngle(bearing - tr.front().pose.yaw));
  if (goal_yaw) needed += std::abs(wrapAngle(*goal_yaw - bearing));
  return std::max(0.0, turned - needed) / length;
}

// Mean |d^3 x / dt^3| by finite differences, each derivative placed at the midpoint of the two
// values it comes from (so uneven sampling is allowed).
double meanJerk(const Trajectory& tr) {
  std::vector<Vec2> d;
  std::vector<double> at;
  for (std::size_t k = 1; k < tr.size(); ++k) {
    const double dt = tr[k].t - tr[k - 1].t;
    if (dt <= 0.0) continue;
    d.push_back((tr[k].pose.position - tr[k - 1].pose.position) / dt);
    at.push_back(0.5 * (tr[k].t + tr[k - 1].t));
  }
  for (int order = 0; order < 2; ++order) {  // velocity -> acceleration -> jerk
    std::vector<Vec2> next;
    std::vector<double> next_at;
    for (std::size_t k = 1; k < d.size(); ++k) {
      const double dt = at[k] - at[k - 1];
      if (dt <= 0.0) continue;
      next.push_back((d[k] - d[k - 1]) / dt);
      next_at.push_back(0.5 * (at[k] + at[k - 1]));
    }
    d.swap(next);
    at.swap(next_at);
  }
  if (d.empty()) return 0.0;
  double sum = 0.0;
  for (const Vec2& j : d) sum += j.norm();
  return sum / static_cast<double>(d.size());
}

}  // namespace

double timeToCollision(const Vec2& p, const Vec2& v, double r) {
  const double c = p.squaredNorm() - r * r;
  if (c <= 0.0) return 0.0;
  const double a = v.squaredNorm();
  const double b = 2.0 * p.dot(v);
  if (a <= 1e-12 || b >= 0.0) return kInf;  // still, or moving apart
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return kInf;  // passing clear
  return (-b - std::sqrt(disc)) / (2.0 * a);
}

NavMetrics computeNavMetrics(const DriveRecord& drive) {
  const Trajectory& tr = drive.trajectory;
  NavMetrics m;
  m.success = drive.success;
  m.timeout = drive.timeout;
  m.collisions = drive.collisions;
  m.shortest_path = drive.shortest_path;
  if (tr.empty()) {
    m.spl = drive.shortest_path > 0.0 ? 0.0 : std::nan("");
    return m;
  }
  m.time = tr.back().t - tr.front().t;
  for (std::size_t k = 1; k < tr.size(); ++k)
    m.path_length += (tr[k].pose.position - tr[k - 1].pose.position).norm();
  const double l = drive.shortest_path;
  m.spl = l > 0.0 ? (drive.success ? l / std::max(m.path_length, l) : 0.0) : std::nan("");
  m.path_irregularity = pathIrregularity(tr, drive.goal, drive.goal_yaw, m.path_length);
  m.mean_jerk = meanJerk(tr);

  const std::vector<PeopleMoment> moments = peopleMoments(drive.people);
  std::size_t g = 0;  // the first moment after the sample
  double compliant = 0.0, weighed = 0.0;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const double t = tr[k].t;
    const double w = k + 1 < tr.size() ? tr[k + 1].t - t : 0.0;
    weighed += w;
    while (g < moments.size() && moments[g].t <= t + 1e-9) ++g;
    const PeopleMoment* now = g > 0 && t - moments[g - 1].t <= kPeopleMaxAge ? &moments[g - 1] : nullptr;
    double nearest = kInf;
    if (now) {
      const Vec2 p = tr[k].pose.position;
      const std::size_t k1 = k + 1 < tr.size() ? k + 1 : k, k0 = k1 > 0 ? k1 - 1 : 0;
      const double dt = tr[k1].t - tr[k0].t;
      const Vec2 v = dt > 0.0 ? Vec2((tr[k1].pose.position - tr[k0].pose.position) / dt) : Vec2(Vec2::Zero());
      for (const auto& person : now->people) {
        const double reach = drive.robot_radius + person.radius;
        nearest = std::min(nearest, std::max(0.0, (person.position - p).norm() - reach));
        m.min_time_to_collision = std::min(m.min_time_to_collision,
                                           timeToCollision(person.position - p, person.velocity - v, reach));
      }
    }
    m.min_person_distance = std::min(m.min_person_distance, nearest);
    if (nearest >= kPersonalSpaceCompliance) compliant += w;
    if (nearest < kIntimateZone)
      m.time_intimate += w;
    else if (nearest < kPersonalZone)
      m.time_personal += w;
    else if (nearest < kSocialZone)
      m.time_social += w;
  }
  m.personal_space_compliance =
      weighed > 0.0 ? compliant / weighed : (m.min_person_distance >= kPersonalSpaceCompliance ? 1.0 : 0.0);
  return m;
}

std::vector<std::pair<std::string, double>> metricFields(const NavMetrics& m) {
  return {{"success", m.success ? 1.0 : 0.0},
          {"timeout", m.timeout ? 1.0 : 0.0},
          {"collisions", m.collisions.total()},
          {"collisions_wall", m.collisions.wall},
          {"collisions_person", m.collisions.person},
          {"collisions_robot", m.collisions.robot},
          {"time_s", m.time},
          {"path_length_m", m.path_length},
          {"shortest_path_m", m.shortest_path},
          {"spl", m.spl},
          {"path_irregularity", m.path_irregularity},
          {"min_person_distance_m", m.min_person_distance},
          {"personal_space_compliance", m.personal_space_compliance},
          {"time_intimate_s", m.time_intimate},
          {"time_personal_s", m.time_personal},
          {"time_social_s", m.time_social},
          {"min_time_to_collision_s", m.min_time_to_collision},
          {"mean_jerk", m.mean_jerk}};
}

}  // namespace tmprl::world
