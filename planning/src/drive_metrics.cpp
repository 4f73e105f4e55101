#include "tmprl/planning/drive_metrics.hpp"

namespace tmprl::planning {

std::string touchedObstacle(const sim::World& world, int robot) {
  for (const auto& c : world.robotContacts(robot, 0.005))
    // "body": a person's, "robot:NAME": another robot's, counted by the contact events
    if (c.with != "body" && c.with.rfind("robot:", 0) != 0) return c.with;
  return "";
}

void DriveMetrics::tick(const sim::World& world, double elapsed, int robot) {
  world.recordPeople(elapsed, people_);
  const bool touching = !touchedObstacle(world, robot).empty();
  if (touching && !touching_) ++wall_touches_;
  touching_ = touching;
}

world::NavMetrics DriveMetrics::finish(const sim::World& world, const NavResult& r, const NavGoal& goal,
                                       int robot) {
  world::DriveRecord d(r.trajectory, people_);
  d.robot_radius = world.spec().robotModel(robot).footprint_radius;
  d.goal = goal.pose.position;
  if (goal.use_heading) d.goal_yaw = goal.pose.yaw;
  d.shortest_path = r.plan_status == PathStatus::Exact ? r.path_length : 0.0;
  d.success = r.outcome == NavOutcome::Reached;
  d.timeout = r.outcome == NavOutcome::Timeout;
  d.collisions.wall = wall_touches_;
  d.collisions.person = r.person_contacts.total();
  const world::NavMetrics m = world::computeNavMetrics(d);
  people_.clear();
  wall_touches_ = 0;
  touching_ = false;
  return m;
}

}  // namespace tmprl::planning
