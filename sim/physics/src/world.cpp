// sim::World: composes its parts (docs/architecture.md): the BulletWorld that owns every Bullet
// object, the robot's base, the doors and their leaves, the people; the lidar is in
// world_lidar.cpp. Each step runs them in a fixed order, on simulated time.
#include "tmprl/sim/world.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "bullet_world.hpp"
#include "door_leaves.hpp"
#include "fleet.hpp"
#include "people_bridge.hpp"
#include "tmprl/seeds.hpp"
#include "world_caster.hpp"

namespace tmprl::sim {

using detail::BulletWorld;

std::string bulletVersion() {
  return std::to_string(BT_BULLET_VERSION / 100) + "." + std::to_string(BT_BULLET_VERSION % 100);
}

const char* toString(LeafState s) {
  switch (s) {
    case LeafState::Shut:
      return "shut";
    case LeafState::Opening:
      return "opening";
    case LeafState::Open:
      return "open";
    case LeafState::Closing:
      return "closing";
    case LeafState::Blocked:
      return "blocked";
  }
  return "?";
}

World::World(WorldSpec spec, std::uint64_t seed, WorldConfig config)
    : spec_(std::move(spec)), config_(config) {
  if (!(config_.dt > 0.0)) throw std::invalid_argument("WorldConfig::dt must be > 0");
  fleet_ = std::make_unique<detail::Fleet>(spec_);
  doors_ = std::make_unique<detail::DoorLeaves>(spec_, seeds::doors(seed));
  for (int r = 0; r < fleet_->size(); ++r) lidar_noise_.push_back({seeds::lidar(seed, r), 0});
  time_of_day_at_start_ = config_.time_of_day;
  date_ = config_.date ? *config_.date : spec_.calendarOrigin();
  if (spec_.hasPeople())
    people_ =
        std::make_unique<detail::PeopleBridge>(spec_, config_.pedestrians, config_.dt, seeds::people(seed));
  for (int r = 0; r < fleet_->size(); ++r) {
    const LidarSpec& lidar = spec_.robotModel(r).lidar;
    scan_periods_.push_back(std::max<std::int64_t>(1, std::llround(1.0 / (lidar.rate_hz * config_.dt))));
    double angle_min, increment;
    lidarAngles(lidar, angle_min, increment);
    casters_.push_back(std::make_unique<Caster>(Caster{PlanarCaster(angle_min, increment, lidar.rays), {}}));
  }
  scan_period_steps_ = scan_periods_.front();
  scans_.resize(fleet_->size());
  buildPhysics();
}

World::~World() = default;

// Every Bullet object in a fixed order (the order its results were recorded with): the walls and
// obstacles, the doors, the robots; then the vanishing doors where their state puts them, the
// leaves' motor profiles, and a body per walker.
void World::buildPhysics() {
  bullet_ = std::make_unique<BulletWorld>();
  BulletWorld& b = *bullet_;
  b.world.setGravity(btVector3(0, 0, 0));
  b.world.setForceUpdateAllAabbs(false);
  b.world.getSolverInfo().m_numIterations = config_.solver_iterations;
  b.addStaticGeometry(spec_);
  doors_->build(b);
  fleet_->build(b);
  doors_->applyAllVanishing(b);
  std::vector<Vec2> starts;
  for (int r = 0; r < fleet_->size(); ++r) starts.push_back(spec_.robotStart(r).position);
  doors_->buildProfiles(starts);
  if (people_) people_->build(b);
}

void World::step() {
  fleet_->applyCommands(config_.dt);
  if (people_) {
    door_closed_.resize(spec_.doors.size());
    for (int d = 0; d < static_cast<int>(spec_.doors.size()); ++d) door_closed_[d] = !doorOpen(d);
    people_->before({*bullet_, fleet_->discs(), fleet_->bodies(), steps_, timeOfDay(), config_.dt},
                    door_closed_);
  }
  doors_->drive({*bullet_, fleet_->discs(), fleet_->bodies(), people_ ? &people_->people() : nullptr, time()},
                config_.dt);
  bullet_->world.stepSimulation(config_.dt, 1, config_.dt);
  fleet_->moved();
  ++steps_;
  const RobotDiscs& robots = fleet_->discs();
  if (people_) people_->after({*bullet_, robots, fleet_->bodies(), steps_, timeOfDay(), config_.dt});
  fleet_->countTouches(*bullet_, time());
  doors_->update({*bullet_, robots, fleet_->bodies(), people_ ? &people_->people() : nullptr, time()},
                 opened_);
  if (!config_.lidar_enabled) return;
  for (int r = 0; r < fleet_->size(); ++r)
    if (steps_ % scan_periods_[r] == 0)
      takeScan(scans_[r], r, robotPose(r), config_.lidar_noise ? Noise::On : Noise::Off);
  if (steps_ % scan_period_steps_ == 0) ++scan_count_;
}

std::int64_t World::stepFor(double seconds) {
  const std::int64_t n = std::max<std::int64_t>(0, std::llround(std::ceil(seconds / config_.dt - 1e-9)));
  for (std::int64_t i = 0; i < n;) i += advance(n - i);
  return n;
}

// --- the robot ----------------------------------------------------------------------------------

void World::command(double v, double omega) {
  command(0, v, omega);
}
const DiffDriveBase& World::base() const {
  return base(0);
}
Pose2 World::robotPose() const {
  return robotPose(0);
}
Twist World::robotTwist() const {
  return robotTwist(0);
}
void World::teleportRobot(const Pose2& pose) {
  teleportRobot(0, pose);
}
std::vector<Contact> World::robotContacts(double threshold) const {
  return robotContacts(0, threshold);
}

// --- the fleet ----------------------------------------------------------------------------------

int World::robotCount() const {
  return fleet_->size();
}
const std::string& World::robotName(int robot) const {
  return fleet_->name(robot);
}
int World::robotIndex(const std::string& name) const {
  return fleet_->find(name);
}
void World::command(int robot, double v, double omega) {
  fleet_->base(robot).drive().command(v, omega);
}
const DiffDriveBase& World::base(int robot) const {
  return fleet_->base(robot).drive();
}
Pose2 World::robotPose(int robot) const {
  return fleet_->base(robot).pose();
}
Twist World::robotTwist(int robot) const {
  return fleet_->base(robot).twist();
}
void World::teleportRobot(int robot, const Pose2& pose) {
  fleet_->base(robot).teleport(*bullet_, pose);
}
const std::vector<RobotTouch>& World::robotTouches() const {
  return fleet_->touches();
}

std::vector<Contact> World::robotContacts(int robot, double threshold) const {
  std::vector<Contact> out;
  detail::forEachContact(bullet_->dispatcher, fleet_->base(robot).body(),
                         [&](const btCollisionObject* other, double closest) {
                           if (!(closest <= threshold)) return;
                           Contact c;
                           c.distance = closest;
                           const int idx = other->getUserIndex2();
                           switch (other->getUserIndex()) {
                             case detail::kWall:
                               c.with = "wall";
                               break;
                             case detail::kDoor:
                               c.with = "door:" + spec_.doors[idx].name;
                               break;
                             case detail::kObstacle:
                               c.with = "obstacle:" + spec_.obstacles[idx].name;
                               break;
                             case detail::kRuntimeObstacle:
                               c.with = "obstacle:" + runtime_obstacles_[idx].name;
                               break;
                             case detail::kRobot:
                               c.with = "robot:" + fleet_->name(idx);
                               break;
                             default:
                               c.with = "body";
                               break;
                           }
                           out.push_back(c);
                         });
  return out;
}

// --- doors --------------------------------------------------------------------------------------

double World::requestOpen(int door) {
  return doors_->controller().request(door, time(), timeOfDay(), unixTime());
}
double World::requestAllOpen() {
  double latest = time();
  for (int d = 0; d < static_cast<int>(spec_.doors.size()); ++d) {
    const double at = requestOpen(d);
    if (std::isfinite(at)) latest = std::max(latest, at);
  }
  return latest;
}
const DoorController& World::doors() const {
  return doors_->controller();
}
bool World::doorOpen(int door) const {
  return doors_->open(door);
}
LeafState World::leafState(int door) const {
  return doors_->state(door);
}
double World::leafAngle(int door) const {
  return doors_->angle(door);
}
Pose2 World::leafPose(int door) const {
  return doors_->pose(*bullet_, door);
}
void World::propOpen(int door) {
  doors_->propOpen(*bullet_, door, time());
}
void World::closeDoor(int door) {
  doors_->close(*bullet_, door);
}

// --- people -------------------------------------------------------------------------------------

std::vector<PersonState> World::people() const {
  std::vector<PersonState> out;
  if (!people_) return out;
  for (const auto& w : people_->people().walkers())
    out.push_back({w.name, w.position, w.velocity, w.body.radius, w.present()});
  return out;
}
void World::recordPeople(double t, world::PeopleRecord& out) const {
  if (!people_) return;
  for (const auto& w : people_->people().walkers())
    if (w.present()) out.push_back({t, w.name, w.position, w.body.radius});
}
int World::peoplePresent() const {
  return people_ ? people_->people().presentCount() : 0;
}
const PersonContacts& World::personContacts() const {
  static const PersonContacts none;
  return people_ ? people_->contacts() : none;
}
const PersonContacts& World::personContacts(int robot) const {
  static const PersonContacts none;
  if (robot < 0 || robot >= fleet_->size()) throw std::out_of_range("no robot " + std::to_string(robot));
  return people_ ? people_->contacts(robot) : none;
}

// --- dynamic obstacles --------------------------------------------------------------------------

int World::addObstacle(const ObstacleSpec& o) {
  const int handle = static_cast<int>(runtime_obstacles_.size());
  runtime_obstacles_.push_back(o);
  const double h = spec_.wall_height;
  std::unique_ptr<btCollisionShape> shape = BulletWorld::obstacle(o, h);
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
  info.m_startWorldTransform = detail::planarTransform(o.pose.position, o.pose.yaw, 0.5 * h);
  auto body = std::make_unique<btRigidBody>(info);
  body->setUserIndex(detail::kRuntimeObstacle);
  body->setUserIndex2(handle);
  bullet_->world.addRigidBody(body.get());
  bullet_->shapes.push_back(std::move(shape));
  bullet_->runtime[handle] = std::move(body);
  return handle;
}

void World::removeObstacle(int handle) {
  auto it = bullet_->runtime.find(handle);
  if (it == bullet_->runtime.end()) return;
  bullet_->world.removeRigidBody(it->second.get());
  bullet_->runtime.erase(it);
}

// --- episodes -----------------------------------------------------------------------------------

void World::reset() {
  runtime_obstacles_.clear();
  if (people_) people_->reset();
  doors_->controller().reset();
  fleet_->reset();
  steps_ = 0;
  scan_count_ = 0;
  skipped_ = 0;
  std::fill(scans_.begin(), scans_.end(), LidarScan{});
  // Rebuilding every Bullet object leaves no contact cache or solver state behind, so an
  // episode after reset is exactly an episode in a new world.
  bullet_.reset();
  buildPhysics();
}

void World::reset(std::uint64_t seed) {
  reset(seed, time_of_day_at_start_);
}

void World::reset(std::uint64_t seed, double time_of_day) {
  doors_->controller().reseed(seeds::doors(seed));
  for (int r = 0; r < fleet_->size(); ++r) lidar_noise_[r] = {seeds::lidar(seed, r), 0};
  time_of_day_at_start_ = time_of_day;
  reset();
  if (people_) people_->reseed(seeds::people(seed));
}

}  // namespace tmprl::sim
