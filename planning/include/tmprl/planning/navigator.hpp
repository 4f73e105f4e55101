#pragma once
// Navigator: runs one navigation goal against the physics. It plans with the MotionPlanner,
// follows the path with PurePursuit at the controller's rate through the differential-drive
// base, watches progress on the simulated clock, and returns an outcome with the simulated
// time taken and the distance driven.
//
//   Reached  within the goal tolerance (and heading, if the goal has one), at rest
//   Blocked  a closed door stands on the path: the robot stopped in front of it, facing it,
//            without touching it (blocked_door says which; a hinged door's doorway is waited
//            on for doorway_wait first, until the lidar shows it clear); or the way stayed blocked by
//            obstacles the map does not know (people, a jammed corridor) for jam_timeout
//            seconds while the robot waited (blocked_door is -1)
//   NoPath   the planner finds no way to the goal (or the goal is in collision)
//   Stuck    no progress for stuck_timeout seconds: an unknown obstacle with no way around
//            it, or the robot boxed in
//   Timeout  the goal's time budget ran out
//
// Obstacles the lidar sees on the path that are not a known closed door are avoided: the
// Navigator replans with the scan's returns as extra obstacles, and waits (replanning every
// second) while none leaves a way through; waiting does not count as lack of progress. It also replans when
// the robot strays from the path. Everything runs on the world's clock; nothing reads the wall clock.
//
//   Navigator nav(world, planner);
//   NavResult r = nav.navigate({goal_pose});
//   if (r.outcome == NavOutcome::Blocked) world.requestOpen(door);

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tmprl/planning/motion_planner.hpp"
#include "tmprl/planning/pure_pursuit.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/trajectory.hpp"

namespace tmprl::planning {

enum class NavOutcome { Reached, Blocked, NoPath, Stuck, Timeout };
const char* toString(NavOutcome outcome);

struct NavGoal {
  Pose2 pose;
  bool use_heading = true;  ///< end facing pose.yaw
  /// The doors the planner may pass. Unset: the doors open in the world right now.
  std::optional<DoorSet> open;
};

struct NavigatorConfig {
  PursuitParams pursuit;  ///< footprint_radius is taken from the robot model
  double control_rate_hz = 20.0;
  double timeout = 0.0;        ///< s; 0 = 30 s + 3x the planned path at the desired speed
  double stuck_timeout = 8.0;  ///< s without progress
  /// Near an obstacle the map does not know (people, mostly), the speed is capped at
  /// desired_speed * clamp(gap / caution_distance, caution_min_scale, 1), gap being the distance
  /// from the footprint to the nearest such return ahead.
  double caution_distance = 2.0;  ///< m
  double caution_min_scale = 0.25;
  double jam_timeout = 60.0;      ///< s stopped for unknown obstacles (a crowd) before the goal ends Blocked
  double progress_step = 0.1;     ///< m: less than this toward the goal is no progress
  double replan_deviation = 0.5;  ///< m off the path triggers a replan
  double replan_wait = 1.0;       ///< s between replans while blocked by an unknown obstacle
  double door_match = 0.15;       ///< m: scan returns this close to a door's panel are the door
  /// s the robot waits at a hinged door's doorway that the plan passes but the lidar shows
  /// obstructed (its leaf still swinging, or shutting) before the goal ends Blocked
  double doorway_wait = 10.0;
  double settle_speed = 0.02;  ///< m/s: at rest below this
  bool record_trajectory = false;
  /// Called at every control tick before the command is sent, with the time since the goal
  /// began: for disturbances in tests and scenarios (push the robot, drop an obstacle).
  std::function<void(sim::World&, double elapsed)> on_tick;
  /// Called after every command the navigator gives the robot (v in m/s, omega in rad/s), at
  /// the world's step count then: to log a drive, or to replay it without the navigator.
  std::function<void(sim::World&, double v, double omega)> on_command;
  /// The local controller; unset: a PurePursuit with `pursuit`. Called on one goal at a time.
  std::shared_ptr<LocalController> controller;
};

struct NavResult {
  NavOutcome outcome = NavOutcome::NoPath;
  PathStatus plan_status = PathStatus::NoPath;  ///< of the first plan
  double sim_time = 0.0;                        ///< simulated seconds from start to outcome
  double path_length = 0.0;                     ///< m, of the first plan
  double distance_driven = 0.0;                 ///< m, integrated from the robot's motion
  int replans = 0;
  /// In a fleet (FleetNavigator, docs/fleet.md): how often the robot gave way to another, and the
  /// simulated seconds from each start of giving way until it went on (or the goal ended).
  int gave_way = 0;
  double giving_way_time = 0.0;
  double contact_time = 0.0;            ///< simulated seconds the robot touched anything
  sim::PersonContacts person_contacts;  ///< touches between the robot and people during the goal
  int blocked_door = -1;                ///< the door in the way, when Blocked
  Pose2 final_pose;
  std::vector<Vec2> path;        ///< the first plan's points
  world::Trajectory trajectory;  ///< at the control rate, when recorded
};

/// The doors open in the world right now (a goal's default `open`).
DoorSet openDoorsNow(const sim::World& world);

class Navigator {
 public:
  Navigator(sim::World& world, MotionPlanner& planner, NavigatorConfig config = {});
  const NavigatorConfig& config() const { return config_; }

  NavResult navigate(const NavGoal& goal);

 private:
  sim::World& world_;
  MotionPlanner& planner_;
  NavigatorConfig config_;
};

}  // namespace tmprl::planning
