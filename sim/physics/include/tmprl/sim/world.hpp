#pragma once
// sim::World: the Bullet world built from a WorldSpec. It owns every Bullet object (behind
// a private implementation, so no Bullet type leaks out), steps at a fixed dt in simulated
// time, drives the differential-drive base, runs the door controller and takes lidar scans
// at the lidar's rate.
//
// The robot is a dynamic upright cylinder that moves in the plane only (no gravity, no ground
// contact): each step its velocity is set from the wheels, and Bullet's contacts stop it at
// walls and closed doors. An open door is moved out of the scan plane and out of reach.
//
//   World world(loadWorld("worlds/small.yaml"), /*seed=*/7);
//   world.command(0.8, 0.0);
//   world.stepFor(2.0);                      // two simulated seconds
//   const LidarScan& scan = world.scan();    // latest scan at the lidar's rate

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tmprl/sim/diff_drive.hpp"
#include "tmprl/sim/door_controller.hpp"
#include "tmprl/sim/lidar.hpp"
#include "tmprl/sim/social_force.hpp"
#include "tmprl/world/trajectory.hpp"
#include "tmprl/world/world_spec.hpp"

namespace tmprl::sim {

using world::ObstacleSpec;
using world::WorldSpec;

/// The Bullet version the simulator was built with, e.g. "3.24".
std::string bulletVersion();

/// How the lidar finds its ranges: the exact planar caster (default), or one Bullet rayTest
/// per ray, which is the slow reference it is checked and benchmarked against.
enum class LidarBackend { PlanarCaster, BulletRayTest };

struct WorldConfig {
  double dt = 0.01;  ///< physics step, seconds (100 Hz)
  LidarBackend lidar_backend = LidarBackend::PlanarCaster;
  bool lidar_enabled = true;  ///< take scans at the lidar's rate while stepping
  bool lidar_noise = true;    ///< add the model's Gaussian range noise
  int solver_iterations = 10;
  /// The time of day at time zero, seconds since midnight (09:00); the clock runs on from it.
  double time_of_day = world::kDefaultTimeOfDay;
  /// Unix midnight (UTC) of the calendar's day 0, for doors driven by traces; unset: the first
  /// midnight of the earliest trace.
  std::optional<std::int64_t> date;
  SocialForceParams pedestrians;  ///< how people walk (docs/people.md)
  /// Jump over quiet time (docs/simulation.md, "Quiet time"): while nothing can move before the
  /// next event, advance() and stepFor() skip the steps up to it without simulating them, and
  /// leave the world exactly as stepping would. Off: every step is simulated (to compare).
  bool quiet_jumps = true;
};

/// One walker of the world: a person of `people:` or a member of a crowd ("NAME.K").
struct PersonState {
  std::string name;
  Vec2 position = Vec2::Zero();  ///< metres
  Vec2 velocity = Vec2::Zero();  ///< m/s
  double radius = 0.25;
  bool present = false;  ///< in the world now (a crowd outside its window is not)
};

/// Contact events between the robot and people since construction or reset: one per person per
/// touch. A touch is the robot's when, as it began, the robot was moving toward the person
/// faster than kRobotMovingInto; else it is the person's (walking into a stopped robot, or one
/// moving away).
struct PersonContacts {
  int robot_moving = 0;
  int robot_stopped = 0;
  int total() const { return robot_moving + robot_stopped; }
};
constexpr double kRobotMovingInto = 0.05;  ///< m/s

/// A touch between two robots of a fleet, as it began (docs/fleet.md): robots a < b, and whether
/// each drove into the other (its wheels carried it toward the other faster than kRobotMovingInto).
struct RobotTouch {
  double time = 0.0;  ///< simulated seconds
  int a = 0, b = 0;
  bool a_moving = false, b_moving = false;
};

/// What the robot touches at one moment.
struct Contact {
  std::string with;       ///< "wall", "door:<name>", "obstacle:<name>", "robot:<name>" or "body"
  double distance = 0.0;  ///< negative when penetrating, metres
};

/// Where a hinged door's leaf is (docs/simulation.md, "Doors"). Shut, Open and Blocked leaves
/// hold still as static bodies; Opening and Closing ones are driven by the hinge's motor.
enum class LeafState { Shut, Opening, Open, Closing, Blocked };
const char* toString(LeafState s);

namespace detail {  // the world's parts (src/): each in its own file
struct BulletWorld;
class Fleet;
class DoorLeaves;
class PeopleBridge;
}  // namespace detail

class World {
 public:
  World(WorldSpec spec, std::uint64_t seed, WorldConfig config = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldSpec& spec() const { return spec_; }
  const WorldConfig& config() const { return config_; }

  // --- time ---------------------------------------------------------------------------------
  /// One physics step of dt: doors, motors, Bullet, then the lidar if a scan is due.
  void step();
  /// Steps until at least `seconds` more simulated time has passed, jumping over quiet time;
  /// returns the steps advanced.
  std::int64_t stepFor(double seconds);
  /// Advances by one step, or, while the world is quiet, by as many as it can skip before the
  /// next event (an even number, at most `max_steps`): the world is then exactly as that many
  /// step() calls would leave it. Returns the steps advanced (1 or more; 0 if max_steps < 1).
  std::int64_t advance(std::int64_t max_steps);
  /// Whether nothing can move now (docs/simulation.md, "Quiet time"): the robot has stood still
  /// through the last step with its wheels stopped and commanded to stay, touching nothing; no
  /// leaf swings or waits on its closer; nothing moves in Bullet; the world has no people.
  bool quiet() const;
  /// The steps that advance() skipped since construction or reset (a statistic).
  std::int64_t stepsSkipped() const { return skipped_; }
  double time() const { return static_cast<double>(steps_) * config_.dt; }
  std::int64_t steps() const { return steps_; }
  double dt() const { return config_.dt; }
  /// The time of day now: the time of day at t = 0 plus time(), in seconds since the first
  /// midnight (it runs past 86400 into the next day; world::formatTimeOfDay shows it).
  double timeOfDay() const { return time_of_day_at_start_ + time(); }
  /// The time of day at t = 0 (the config's, or the last reset's).
  double timeOfDayAtStart() const { return time_of_day_at_start_; }
  /// The calendar (docs/deployment.md): unix seconds (UTC) now, midnight of the calendar's day 0
  /// plus setDay's days plus timeOfDay(). Day 0's midnight is the config's `date`, or else the
  /// first midnight of the earliest door-state trace of the world (else 0).
  double unixTime() const { return static_cast<double>(date_ + day_ * world::kDaySeconds) + timeOfDay(); }
  /// Which day of the calendar the clock's first midnight is (0: day 0); kept across resets.
  void setDay(int day) { day_ = day; }
  /// Unix midnight of the calendar's day 0.
  std::int64_t calendarOrigin() const { return date_; }
  int day() const { return day_; }

  // --- the robot ----------------------------------------------------------------------------
  // In a world of several robots (a fleet, docs/fleet.md) these are robot 0's; the overloads
  // below that take a robot's number are any robot's.
  void command(double v, double omega);
  const DiffDriveBase& base() const;
  Pose2 robotPose() const;
  /// The body's actual velocity after the last step (differs from the wheels' in contact).
  Twist robotTwist() const;
  /// Puts the robot at a pose, at rest (for tests and scenario set-up).
  void teleportRobot(const Pose2& pose);
  /// Current contacts of the robot with anything, within `threshold` metres.
  std::vector<Contact> robotContacts(double threshold = 0.005) const;
  bool robotInContact(double threshold = 0.005) const { return !robotContacts(threshold).empty(); }

  // --- the fleet ----------------------------------------------------------------------------
  /// The robots, numbered from 0 in the order of the world's `robots:` (one, robot 0, without).
  int robotCount() const;
  const std::string& robotName(int robot) const;
  /// The number of the robot of this name, or -1.
  int robotIndex(const std::string& name) const;
  void command(int robot, double v, double omega);
  const DiffDriveBase& base(int robot) const;
  Pose2 robotPose(int robot) const;
  Twist robotTwist(int robot) const;
  void teleportRobot(int robot, const Pose2& pose);
  std::vector<Contact> robotContacts(int robot, double threshold) const;
  /// Robot `robot`'s latest scan; every robot's lidar sees the other robots.
  const LidarScan& scan(int robot) const { return scans_.at(robot); }
  LidarScan scanNow(int robot);
  /// Robot `robot`'s touches with people (personContacts() counts every robot's).
  const PersonContacts& personContacts(int robot) const;
  /// The touches between robots since construction or reset, in the order they began.
  const std::vector<RobotTouch>& robotTouches() const;

  // --- doors --------------------------------------------------------------------------------
  /// open_door: asks the door controller; returns when the door will open (+inf for never).
  double requestOpen(int door);
  /// Asks every door to open; returns when the last of them will (doors that never open aside;
  /// now, if none will).
  double requestAllOpen();
  /// Whether the doorway is open: a vanishing door once its delay has passed, a hinged one once
  /// its leaf has reached its open angle (and until it starts to close).
  bool doorOpen(int door) const;
  const DoorController& doors() const;
  /// A hinged door's leaf: its state, its angle from shut (rad, toward open) and its pose as
  /// Bullet has it. A vanishing door's leaf is Shut at angle 0 until it opens, then Open.
  LeafState leafState(int door) const;
  double leafAngle(int door) const;
  Pose2 leafPose(int door) const;
  /// Opens a door at once, with no draw, and holds it open (someone propped it): a vanishing
  /// door is gone, a hinged leaf stands at its open angle and no closer shuts it. For scenarios
  /// and learners that want the doorways free (tmprl.env.NavEnv's doors="open").
  void propOpen(int door);
  /// Shuts a door now (someone closes it): a hinged leaf swings shut, a vanishing door is back at
  /// once. A later requestOpen draws a new delay.
  void closeDoor(int door);
  /// True while a hinged door's leaf is stopped against the robot or a person.
  bool doorBlocked(int door) const { return leafState(door) == LeafState::Blocked; }

  // --- people ---------------------------------------------------------------------------------
  /// Every walker of the world, present or not. People take their places at the first step after
  /// construction or reset (so that a robot teleported to its start is not stood on).
  std::vector<PersonState> people() const;
  int peoplePresent() const;
  /// Appends those present now to `out`, stamped `t` (the caller's clock: a drive's time).
  void recordPeople(double t, world::PeopleRecord& out) const;
  /// Every robot's touches with people (robot 0's in a world of one robot).
  const PersonContacts& personContacts() const;

  // --- lidar --------------------------------------------------------------------------------
  /// The latest scan taken at the lidar's rate (empty before the first).
  const LidarScan& scan() const { return scans_.front(); }
  /// Counts scans taken since construction or reset.
  std::int64_t scanCount() const { return scan_count_; }
  /// Takes a scan now from the robot's pose, noise as configured (does not replace scan()).
  LidarScan scanNow();
  /// Takes a noise-free scan from any pose, ignoring the robot's own body.
  LidarScan scanFrom(const Pose2& sensor);
  /// Bullet's own rayTest from `from` along `angle`, in the scan plane, ignoring the robot:
  /// the reference the planar caster is checked against, and the benchmark's baseline.
  double bulletRayRange(const Vec2& from, double angle, double range_max) const;

  // --- dynamic obstacles --------------------------------------------------------------------
  /// Adds a rigid obstacle now (e.g. a corridor blocked mid-episode); returns its handle.
  int addObstacle(const ObstacleSpec& obstacle);
  void removeObstacle(int handle);

  // --- episodes -----------------------------------------------------------------------------
  /// Rebuilds the world pristine: robot at the start, at rest; doors closed; time zero (the
  /// clock at time_of_day); people away until the first step; obstacles added at run time
  /// removed. The random streams go on.
  void reset();
  /// As reset(), with every random stream re-derived from `seed`.
  void reset(std::uint64_t seed);
  /// As reset(seed), with the clock starting at `time_of_day` (seconds since midnight).
  void reset(std::uint64_t seed, double time_of_day);

 private:
  struct Caster;  // the lidar's planar caster and its scratch scene (world_lidar.cpp)
  void buildPhysics();
  enum class Noise { Off, On };
  /// Robot `robot`'s lidar from `sensor`, its own body aside; with noise, the scan after the
  /// `skipped` ones that quiet time did not take (quiet_time.cpp): each noisy scan has its own
  /// noise stream, by its number (seeds::lidarScan).
  void takeScan(LidarScan& out, int robot, const Pose2& sensor, Noise noise, std::int64_t skipped = 0);
  /// How many of the next steps (at most max_steps, an even number) can be skipped: 0 unless quiet.
  std::int64_t skippable(std::int64_t max_steps) const;
  void skip(std::int64_t n);
  void buildScene(int robot, const Vec2& origin);
  /// bulletRayRange, ignoring robot `robot`'s body.
  double bulletRayRange(int robot, const Vec2& from, double angle, double range_max) const;

  WorldSpec spec_;
  WorldConfig config_;
  // The parts: Bullet's objects (rebuilt on reset), the robot's base, the doors, the people
  // (null in a world without people).
  std::unique_ptr<detail::BulletWorld> bullet_;
  std::unique_ptr<detail::Fleet> fleet_;
  std::unique_ptr<detail::DoorLeaves> doors_;
  std::unique_ptr<detail::PeopleBridge> people_;
  struct LidarNoise {
    std::uint64_t seed = 0;   // seeds::lidar
    std::uint64_t scans = 0;  // noisy scans numbered so far, taken or skipped
  };
  std::vector<LidarNoise> lidar_noise_;  // by robot
  std::int64_t steps_ = 0;
  std::int64_t scan_period_steps_ = 10;     // robot 0's
  std::vector<std::int64_t> scan_periods_;  // by robot
  std::int64_t scan_count_ = 0;
  std::int64_t skipped_ = 0;
  std::vector<LidarScan> scans_;                  // by robot
  std::vector<std::unique_ptr<Caster>> casters_;  // by robot
  double time_of_day_at_start_ = world::kDefaultTimeOfDay;
  std::int64_t date_ = 0;  // unix midnight of the calendar's day 0
  int day_ = 0;
  std::vector<char> door_closed_;  // scratch
  std::vector<int> opened_;        // scratch
  std::vector<ObstacleSpec> runtime_obstacles_;
};

}  // namespace tmprl::sim
