#pragma once
// One navigation goal being driven, as a state machine that the caller steps (private to
// tmprl::planning): the Navigator drives one robot's goal to its end; the FleetNavigator drives
// one goal per robot of a fleet in lockstep (docs/fleet.md). Each act() does what the control loop
// does at one moment (a control tick, or a step of braking) and says how many physics steps to
// run before the next; stepped() is called after each of them. Everything waits on the world's
// clock.

#include <memory>
#include <optional>
#include <vector>

#include "tmprl/planning/navigator.hpp"
#include "tmprl/planning/scan_points.hpp"
#include "traffic.hpp"

namespace tmprl::planning::detail {

class NavigationRun {
 public:
  /// `robot`: the fleet's robot that drives (0 in a world of one robot). With `traffic`, the run
  /// tells the fleet where it goes and gives way to the robots before it (docs/fleet.md).
  NavigationRun(sim::World& world, MotionPlanner& planner, const NavigatorConfig& config, const NavGoal& goal,
                DoorSet open, int robot = 0, Traffic* traffic = nullptr);

  /// Plans and takes the first action; the result once the goal has ended.
  std::optional<NavResult> begin();
  /// The next action, once stepsToWait() physics steps have run since the last.
  std::optional<NavResult> act();
  int stepsToWait() const { return wait_; }
  /// After each physics step: the distance driven and the time in contact.
  void stepped();
  int robot() const { return robot_; }

 private:
  enum class Phase { Driving, Facing, Yielding, Braking };
  std::optional<NavResult> drive();
  std::optional<NavResult> giveWay();
  /// The robot before this one, driving nearby, whose path comes through where this one stands:
  /// the one to give way to; -1 if none.
  int mustGiveWayTo() const;
  /// Whether another robot of the fleet stands or drives within a passing gap of `at`.
  bool robotAt(const Vec2& at) const;
  /// Drives off to a refuge clear of robot `other`'s path; false if none is found.
  bool startGivingWay(int other, double progress);
  /// The path on to the goal from `here` once the robot given way to has passed, or none yet.
  std::optional<std::vector<Vec2>> wayOn(const Vec2& here);
  /// Whether robot `other` no longer needs the way this one will take on.
  bool passed(int other) const;
  void publish(double progress);
  std::optional<NavResult> face();
  std::optional<NavResult> brake();
  void record();
  void send(double v, double omega);
  std::optional<NavResult> finish(NavOutcome outcome);
  void readScan();
  double cautionCap() const;
  std::vector<Vec2> unknownReturns();
  bool replan();
  void noteProgress(const PursuitOutput& out, const Pose2& pose, double now);
  std::optional<NavResult> whenBlocked(const PursuitOutput& out, double now);

  sim::World& world_;
  MotionPlanner& planner_;
  const NavigatorConfig& config_;
  const NavGoal& goal_;
  const DoorSet open_;
  const int robot_;
  Traffic* const traffic_;
  const ObstacleField& field_;
  const double dt_;
  const int steps_per_tick_;
  const std::optional<double> goal_yaw_;
  const double t0_;
  const sim::PersonContacts contacts0_;
  PlanOptions one_off_;
  NavResult result_;
  Phase phase_ = Phase::Driving;
  int wait_ = 0;                             // physics steps before the next act()
  double timeout_ = 0.0;                     // s: the goal's budget
  NavOutcome outcome_ = NavOutcome::NoPath;  // while braking: how the goal ends
  int braked_ = 0;                           // steps braked
  int give_way_to_ = -1;                     // the robot given way to, while yielding
  double yield_since_ = 0.0;
  bool at_refuge_ = false;
  std::vector<Vec2> way_on_;  // once it has passed: back from the refuge, then the rest of the path
  Vec2 face_target_ = Vec2::Zero();
  double faced_ = 0.0;  // s turned toward face_target_
  Vec2 last_position_;
  LazyScanPoints returns_;  // the latest scan's returns, as world points where asked
  double nearest_unknown_ =
      std::numeric_limits<double>::infinity();  // m to the nearest return ahead that the map does not explain
  std::int64_t scans_read_ = -1;
  std::shared_ptr<LocalController> controller_;
  double best_remaining_ = std::numeric_limits<double>::infinity(), last_progress_ = 0.0,
         last_replan_ = -std::numeric_limits<double>::infinity();
  double waiting_since_ = -1.0;  // when the robot last stopped for unknown obstacles, or -1
  std::vector<Vec2> waited_on_;  // the unknown returns when they last moved
  std::int64_t waited_scan_ = -1;
  std::int64_t blocked_at_scan_ = -1;  // the scan count when the robot last stopped for an obstacle
  double doorway_since_ = -1.0;        // when the robot began waiting at a doorway, or -1
};

}  // namespace tmprl::planning::detail
