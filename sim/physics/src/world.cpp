#include "tmprl/sim/world.hpp"

#include "people.hpp"
#include "planar_caster.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace tmprl::sim {

using world::cross;
namespace {

// What a collision object is, kept in its user index; its number in user index 2.
// Worlds with more wall boxes than this put them into Bullet as one compound body (buildPhysics).
constexpr std::size_t kCompoundWalls = 512;
constexpr double kWallTile = 8.0;  // metres, the side of a compound's square

enum ObjectKind : int { kWall = 1, kDoor = 2, kObstacle = 3, kRobot = 4, kRuntimeObstacle = 5, kPerson = 6 };

// How often walkers steer (the social force); they move every physics step.
constexpr double kSteeringRateHz = 10.0;
// m beyond touching within which a walker is a body in Bullet: more than robot and walker can
// close in a step.
constexpr double kContactZone = 1.0;

// A robot-person touch is a contact point this close (metres; negative is penetration).
constexpr double kTouchDistance = 0.005;

// How far an open door is moved: out of the scan plane and of every contact.
constexpr double kOpenDoorDrop = 50.0;

// Hinged leaves. A leaf meets the robot only: walls and furniture it is hung clear of (the
// loader checks its sweep), and people it stops for from the pedestrian model (updateLeaves).
constexpr int kLeafGroup = 1 << 6;
constexpr int kLeafMask = btBroadphaseProxy::DefaultFilter;
constexpr double kLeafArrived = 0.004;                    // rad from its target at which a leaf has arrived
constexpr double kWithinOpen = 2.0 * world::kPi / 180.0;  // rad: a swing's time is until it is this near
constexpr double kLeafTouch = 0.002;                      // m: a contact this close stops a leaf
constexpr double kSweepMargin = 0.05;  // m a body must keep from a sweep for the leaf to move on

btTransform planarTransform(const Vec2& p, double yaw, double z) {
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(p.x(), p.y(), z));
  t.setRotation(btQuaternion(btVector3(0, 0, 1), yaw));
  return t;
}

// Box margins are kept small: Bullet rounds a box's edges by its margin, and a door is only a
// few centimetres thick.
double boxMargin(const btVector3& half) {
  return std::min(0.005, 0.2 * std::min({half.x(), half.y(), half.z()}));
}

}  // namespace

// The lidar's exact caster and the scene it casts against, rebuilt for each scan.
struct World::Caster {
  PlanarCaster caster;
  PlanarScene scene;
};

// Every Bullet object of one world, in build order; torn down in reverse. The world removes
// its objects before they are destroyed.
struct World::Physics {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> statics;
  std::vector<btRigidBody*> doors;                         // by door index
  std::vector<std::unique_ptr<btHingeConstraint>> hinges;  // by door index; null for vanishing doors
  std::unique_ptr<btDefaultMotionState> robot_state;
  std::unique_ptr<btRigidBody> robot;
  std::map<int, std::unique_ptr<btRigidBody>> runtime;     // added at run time, by handle
  std::vector<std::unique_ptr<btCollisionObject>> people;  // by walker; in the world while present
  std::vector<char> person_in_world;

  ~Physics() {
    for (int i = world.getNumConstraints() - 1; i >= 0; --i) world.removeConstraint(world.getConstraint(i));
    for (int i = world.getNumCollisionObjects() - 1; i >= 0; --i)
      world.removeCollisionObject(world.getCollisionObjectArray()[i]);
  }

  btRigidBody* addStatic(std::unique_ptr<btCollisionShape> shape, const btTransform& t, int kind, int index) {
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
    info.m_startWorldTransform = t;
    info.m_friction = 0.3;
    info.m_restitution = 0.0;
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(kind);
    body->setUserIndex2(index);
    world.addRigidBody(body.get());
    // Asleep, a static body keeps its pairs with the (always active) robot, but Bullet stops
    // recomputing its bounding box every step: on a real map with hundreds of wall boxes that
    // was 40% of the step. A door that moves updates its own box (applyDoorState).
    body->setActivationState(ISLAND_SLEEPING);
    shapes.push_back(std::move(shape));
    statics.push_back(std::move(body));
    return statics.back().get();
  }

  static std::unique_ptr<btCollisionShape> box(double hx, double hy, double hz) {
    const btVector3 half(hx, hy, hz);
    auto shape = std::make_unique<btBoxShape>(half);
    shape->setMargin(boxMargin(half));  // keeps the extents, shrinks the implicit box
    return shape;
  }

  static std::unique_ptr<btCollisionShape> obstacle(const ObstacleSpec& o, double height) {
    if (o.shape == ObstacleSpec::Shape::Box) return box(0.5 * o.size.x(), 0.5 * o.size.y(), 0.5 * height);
    auto shape = std::make_unique<btCylinderShapeZ>(btVector3(o.radius, o.radius, 0.5 * height));
    shape->setMargin(std::min(0.005, 0.2 * o.radius));
    return shape;
  }
};

std::string bulletVersion() {
  return std::to_string(BT_BULLET_VERSION / 100) + "." + std::to_string(BT_BULLET_VERSION % 100);
}

World::World(WorldSpec spec, std::uint64_t seed, WorldConfig config)
    : spec_(std::move(spec)),
      config_(config),
      base_(spec_.robot),
      doors_(std::vector<OpenTimeSpec>{}, Rng(0)) {
  if (!(config_.dt > 0.0)) throw std::invalid_argument("WorldConfig::dt must be > 0");
  doors_ = DoorController(spec_.doors, Rng::stream(seed, "doors"));
  lidar_rng_ = Rng::stream(seed, "lidar");
  start_of_day_ = config_.start_of_day;
  steer_period_steps_ = std::max<std::int64_t>(1, std::llround(1.0 / (kSteeringRateHz * config_.dt)));
  if (spec_.hasPeople()) {
    people_ = std::make_unique<People>(spec_, config_.pedestrians);
    people_rng_ = Rng::stream(seed, "people");
    touching_.assign(people_->walkers().size(), 0);
  }
  const LidarSpec& lidar = spec_.robot.lidar;
  scan_period_steps_ = std::max<std::int64_t>(1, std::llround(1.0 / (lidar.rate_hz * config_.dt)));
  double angle_min, increment;
  lidarAngles(lidar, angle_min, increment);
  caster_ = std::make_unique<Caster>(Caster{PlanarCaster(angle_min, increment, lidar.rays), {}});
  buildPhysics();
}

World::~World() = default;

void World::buildPhysics() {
  physics_ = std::make_unique<Physics>();
  Physics& ph = *physics_;
  ph.world.setGravity(btVector3(0, 0, 0));
  ph.world.setForceUpdateAllAabbs(false);
  ph.world.getSolverInfo().m_numIterations = config_.solver_iterations;
  const double h = spec_.wall_height;

  // Bullet walks every collision object each step (activation, kinematic state, bounding
  // boxes), and so does the lidar's scene, so a whole floor's thousand wall boxes cost more than
  // the robot's contacts. Above kCompoundWalls the walls are grouped by the kWallTile square
  // their centre falls in, one compound body per square: Bullet pairs the robot with the few
  // squares it overlaps, and the lidar skips squares beyond its range. Smaller worlds (the
  // office, 3NE) keep one body per box, as their recorded results were made with.
  if (spec_.walls.size() <= kCompoundWalls) {
    for (std::size_t i = 0; i < spec_.walls.size(); ++i) {
      const auto& w = spec_.walls[i];
      const Vec2 u = w.axis();
      ph.addStatic(Physics::box(w.halfLength(), w.halfWidth(), 0.5 * h),
                   planarTransform(w.center(), std::atan2(u.y(), u.x()), 0.5 * h), kWall,
                   static_cast<int>(i));
    }
  } else {
    std::map<std::pair<long, long>, std::unique_ptr<btCompoundShape>> tiles;
    for (const auto& w : spec_.walls) {
      const Vec2 u = w.axis(), c = w.center();
      auto& tile =
          tiles[{std::lround(std::floor(c.x() / kWallTile)), std::lround(std::floor(c.y() / kWallTile))}];
      if (!tile) tile = std::make_unique<btCompoundShape>(true);
      auto box = Physics::box(w.halfLength(), w.halfWidth(), 0.5 * h);
      tile->addChildShape(planarTransform(c, std::atan2(u.y(), u.x()), 0.5 * h), box.get());
      ph.shapes.push_back(std::move(box));
    }
    btTransform identity;
    identity.setIdentity();
    for (auto& [key, tile] : tiles) ph.addStatic(std::move(tile), identity, kWall, -1);
  }
  for (std::size_t i = 0; i < spec_.obstacles.size(); ++i) {
    const auto& o = spec_.obstacles[i];
    ph.addStatic(Physics::obstacle(o, h), planarTransform(o.pose.position, o.pose.yaw, 0.5 * h), kObstacle,
                 static_cast<int>(i));
  }
  ph.doors.clear();
  ph.hinges.clear();
  for (std::size_t i = 0; i < spec_.doors.size(); ++i) {
    const auto& d = spec_.doors[i];
    if (d.model == world::DoorModel::Vanish) {
      ph.doors.push_back(ph.addStatic(Physics::box(0.5 * d.width, 0.5 * d.thickness, 0.5 * h),
                                      planarTransform(d.center, d.yaw, 0.5 * h), kDoor, static_cast<int>(i)));
      ph.hinges.push_back(nullptr);
      continue;
    }
    // A hinged leaf: a box whose local x runs from the hinge (at -width/2) to its free end. It
    // starts shut and static; it is a dynamic body on its hinge only while the motor turns it.
    const Pose2 shut = d.leafPose(0.0);
    auto shape = Physics::box(0.5 * d.width, 0.5 * d.thickness, 0.5 * h);
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
    info.m_startWorldTransform = planarTransform(shut.position, shut.yaw, 0.5 * h);
    info.m_friction = 0.3;
    info.m_restitution = 0.0;
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(kDoor);
    body->setUserIndex2(static_cast<int>(i));
    ph.world.addRigidBody(body.get(), kLeafGroup, kLeafMask);
    body->forceActivationState(ISLAND_SLEEPING);
    ph.hinges.push_back(std::make_unique<btHingeConstraint>(*body, btVector3(-0.5 * d.width, 0, 0),
                                                            btVector3(0, 0, d.swingSign())));
    ph.doors.push_back(body.get());
    ph.shapes.push_back(std::move(shape));
    ph.statics.push_back(std::move(body));
  }

  // The robot: an upright cylinder, moving in the plane only.
  const RobotModel& m = spec_.robot;
  auto shape =
      std::make_unique<btCylinderShapeZ>(btVector3(m.footprint_radius, m.footprint_radius, 0.5 * m.height));
  shape->setMargin(0.01);
  btVector3 inertia(0, 0, 0);
  shape->calculateLocalInertia(m.mass, inertia);
  ph.robot_state = std::make_unique<btDefaultMotionState>(
      planarTransform(spec_.start.position, spec_.start.yaw, 0.5 * m.height));
  btRigidBody::btRigidBodyConstructionInfo info(m.mass, ph.robot_state.get(), shape.get(), inertia);
  info.m_friction = 0.3;
  info.m_restitution = 0.0;
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  ph.robot = std::make_unique<btRigidBody>(info);
  ph.robot->setUserIndex(kRobot);
  ph.robot->setActivationState(DISABLE_DEACTIVATION);
  ph.robot->setLinearFactor(btVector3(1, 1, 0));
  ph.robot->setAngularFactor(btVector3(0, 0, 1));
  // Continuous collision as a second guard against tunnelling through thin doors.
  ph.robot->setCcdMotionThreshold(0.5 * m.footprint_radius);
  ph.robot->setCcdSweptSphereRadius(0.8 * m.footprint_radius);
  ph.world.addRigidBody(ph.robot.get());
  ph.shapes.push_back(std::move(shape));

  for (int d = 0; d < static_cast<int>(spec_.doors.size()); ++d)
    if (spec_.doors[d].model == world::DoorModel::Vanish) applyDoorState(d);
  leaves_.assign(spec_.doors.size(), Leaf{});
  for (std::size_t i = 0; i < spec_.doors.size(); ++i) {
    // The motor's profile: up to `cruise` at the torque's acceleration a, then slowing at
    // `brake` b (half of a) so that it stops on its target. Unhindered, it comes within
    // kWithinOpen of open in  T = θ/v + v/(2a) + v/(2b) - sqrt(2 b δ)/b;  cruise v solves that
    // for T = swing_time (docs/simulation.md, "Doors").
    const auto& d = spec_.doors[i];
    if (d.model != world::DoorModel::Hinge) continue;
    const world::SwingSpec& sw = d.swing;
    const double inertia =
        sw.mass * (d.width * d.width + d.thickness * d.thickness) / 12.0 + sw.mass * 0.25 * d.width * d.width;
    const double accel = sw.max_torque / inertia;
    Leaf& leaf = leaves_[i];
    leaf.brake = 0.5 * accel;
    const double k = 0.5 / accel + 0.5 / leaf.brake;
    const double t = sw.swing_time + std::sqrt(2.0 * leaf.brake * kWithinOpen) / leaf.brake;
    const double disc = t * t - 4.0 * k * sw.open_angle;
    // Too weak a motor for the swing time: as fast as it can (the swing takes longer).
    leaf.cruise = disc > 0.0 ? (t - std::sqrt(disc)) / (2.0 * k) : t / (2.0 * k);
    leaf.robot_side = (spec_.start.position - d.center).dot(d.normal()) < 0.0 ? -1 : 1;
  }

  // People: a collision object per walker, in the world while present. The pedestrian model
  // moves them (people.hpp); the robot's contacts and the lidar see them where they are. The
  // robot cannot push them: they yield to it by themselves, and it stops against them.
  if (!people_) return;
  const auto& walkers = people_->walkers();
  for (std::size_t i = 0; i < walkers.size(); ++i) {
    const world::PedestrianBody& b = walkers[i].body;
    auto person = std::make_unique<btCylinderShapeZ>(btVector3(b.radius, b.radius, 0.5 * b.height));
    person->setMargin(0.01);
    auto body = std::make_unique<btCollisionObject>();
    body->setCollisionShape(person.get());
    body->setWorldTransform(planarTransform(Vec2::Zero(), 0.0, 0.5 * b.height));
    body->setFriction(0.0);
    body->setRestitution(0.0);
    body->setUserIndex(kPerson);
    body->setUserIndex2(static_cast<int>(i));
    ph.people.push_back(std::move(body));
    ph.shapes.push_back(std::move(person));
  }
  ph.person_in_world.assign(walkers.size(), 0);
}

void World::applyDoorState(int door) {
  const auto& d = spec_.doors[door];
  const double z = 0.5 * spec_.wall_height - (doors_.isOpen(door) ? kOpenDoorDrop : 0.0);
  btRigidBody* body = physics_->doors[door];
  body->setWorldTransform(planarTransform(d.center, d.yaw, z));
  physics_->world.updateSingleAabb(body);
}

// --- doors ------------------------------------------------------------------------------------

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

bool World::doorOpen(int door) const {
  if (spec_.doors[door].model == world::DoorModel::Vanish) return doors_.isOpen(door);
  return leaves_[door].state == LeafState::Open;
}

LeafState World::leafState(int door) const {
  if (spec_.doors[door].model == world::DoorModel::Vanish)
    return doors_.isOpen(door) ? LeafState::Open : LeafState::Shut;
  return leaves_[door].state;
}

double World::leafAngle(int door) const {
  if (spec_.doors[door].model == world::DoorModel::Vanish)
    return doors_.isOpen(door) ? spec_.doors[door].swing.open_angle : 0.0;
  return leaves_[door].angle;
}

Pose2 World::leafPose(int door) const {
  const btTransform& t = physics_->doors[door]->getWorldTransform();
  const btMatrix3x3& b = t.getBasis();
  return Pose2{Vec2(t.getOrigin().x(), t.getOrigin().y()), std::atan2(b[1][0], b[0][0])};
}

void World::closeDoor(int door) {
  doors_.close(door);
  if (spec_.doors[door].model == world::DoorModel::Vanish)
    applyDoorState(door);
  else if (leaves_[door].state != LeafState::Shut)
    startSwing(door, 0.0);
}

// The motor of each moving leaf: toward its target at `cruise`, slowing at `brake` so that it
// comes to rest there (v = sqrt(2 brake |e|) near the end), with at most max_torque.
void World::driveLeaves() {
  for (std::size_t d = 0; d < leaves_.size(); ++d) {
    const Leaf& leaf = leaves_[d];
    if (leaf.state != LeafState::Opening && leaf.state != LeafState::Closing) continue;
    const double e = leaf.target - leaf.angle;
    const double v = std::copysign(std::min(leaf.cruise, std::sqrt(2.0 * leaf.brake * std::abs(e))), e);
    physics_->hinges[d]->enableAngularMotor(true, v, spec_.doors[d].swing.max_torque * config_.dt);
  }
}

// What the step did to each hinged leaf: where it turned to, whether it met the robot or a
// person (it stops there, Blocked, until its sweep is clear again), whether it arrived, and,
// for a door with a closer, whether the robot has gone through and cleared it.
void World::updateLeaves() {
  Physics& ph = *physics_;
  const Vec2 robot = robotPose().position;
  const double radius = spec_.robot.footprint_radius;
  for (int d = 0; d < static_cast<int>(leaves_.size()); ++d) {
    const auto& spec = spec_.doors[d];
    if (spec.model != world::DoorModel::Hinge) continue;
    Leaf& leaf = leaves_[d];
    if (leaf.state == LeafState::Opening || leaf.state == LeafState::Closing) {
      const Pose2 pose = leafPose(d);
      leaf.angle = spec.swingSign() * world::wrapAngle(pose.yaw - spec.leafPose(0.0).yaw);
      // Only a body ahead of the leaf stops it; one behind it (pushing it on) does not.
      const double heading = leaf.target > leaf.angle ? 1.0 : -1.0;
      auto ahead = [&](const Vec2& p) { return heading * (spec.angleAboutHinge(p) - leaf.angle) > 0.0; };
      bool touched = false;
      btCollisionDispatcher& disp = ph.dispatcher;
      for (int m = 0; m < disp.getNumManifolds() && !touched && ahead(robot); ++m) {
        const btPersistentManifold* man = disp.getManifoldByIndexInternal(m);
        const btCollisionObject* a = man->getBody0();
        const btCollisionObject* b = man->getBody1();
        if (!((a == ph.doors[d] && b == ph.robot.get()) || (b == ph.doors[d] && a == ph.robot.get())))
          continue;
        for (int c = 0; c < man->getNumContacts(); ++c)
          if (man->getContactPoint(c).getDistance() <= kLeafTouch) touched = true;
      }
      if (people_ && !touched) {
        const Vec2 h = spec.hinge(), tip = h + spec.width * spec.leafDirection(leaf.angle);
        for (const auto& w : people_->walkers())
          if (w.present() && ahead(w.position) &&
              world::distanceToSegment(w.position, h, tip) <
                  w.body.radius + 0.5 * spec.thickness + kLeafTouch)
            touched = true;
      }
      if (touched)
        holdLeaf(d, LeafState::Blocked, leaf.angle);
      else if (std::abs(leaf.target - leaf.angle) < kLeafArrived)
        holdLeaf(d, leaf.target > 0.0 ? LeafState::Open : LeafState::Shut, leaf.target);
    } else if (leaf.state == LeafState::Blocked) {
      if (sweepClear(d, leaf.angle, leaf.target)) {
        leaf.state = leaf.target > 0.0 ? LeafState::Opening : LeafState::Closing;
        putOnHinge(d);
      }
    }
    if (!std::isfinite(spec.swing.closes_after)) continue;
    // The closer: the robot goes through (crosses the door's line within the doorway), then
    // leaves the sweep and the doorway; the leaf swings shut so as to be shut closes_after later.
    const Vec2 rel = robot - spec.center;
    const int side = rel.dot(spec.normal()) < 0.0 ? -1 : 1;
    if (side != leaf.robot_side && std::abs(rel.dot(spec.axis())) < 0.5 * spec.width) leaf.passed = true;
    leaf.robot_side = side;
    if (leaf.state != LeafState::Open || !leaf.passed) continue;
    const bool clear = sweepClear(d, 0.0, spec.swing.open_angle) &&
                       world::distanceToRect(robot, spec.center, spec.axis(), 0.5 * spec.width,
                                             0.5 * spec.thickness) >= radius + kSweepMargin;
    if (!clear) {
      leaf.clear_since = -1.0;
      continue;
    }
    if (leaf.clear_since < 0.0) leaf.clear_since = time();
    if (time() - leaf.clear_since >= std::max(0.0, spec.swing.closes_after - spec.swing.swing_time) - 1e-9) {
      doors_.close(d);  // a later open_door asks afresh
      leaf.passed = false;
      leaf.clear_since = -1.0;
      startSwing(d, 0.0);
    }
  }
}

// Whether the robot and every person present keep clear of the leaf's sweep between two angles.
bool World::sweepClear(int door, double from, double to) const {
  const auto& spec = spec_.doors[door];
  const double pad = 0.5 * spec.thickness + kSweepMargin;
  if (spec.distanceToSweep(robotPose().position, from, to) < spec_.robot.footprint_radius + pad) return false;
  if (people_)
    for (const auto& w : people_->walkers())
      if (w.present() && spec.distanceToSweep(w.position, from, to) < w.body.radius + pad) return false;
  return true;
}

// Sets a leaf turning toward `target` on its hinge (a dynamic body while it moves). A blocked
// leaf takes the new target and moves once its sweep is clear.
void World::startSwing(int door, double target) {
  Leaf& leaf = leaves_[door];
  const LeafState was = leaf.state;
  leaf.target = target;
  if (target > 0.0 && was != LeafState::Opening) {
    leaf.passed = false;
    leaf.clear_since = -1.0;
  }
  if (was == LeafState::Blocked) return;
  leaf.state = target > 0.0 ? LeafState::Opening : LeafState::Closing;
  if (was == LeafState::Shut || was == LeafState::Open) putOnHinge(door);  // else already on it
}

// Makes a held leaf a dynamic body on its hinge, at rest, for the motor to turn.
void World::putOnHinge(int door) {
  Physics& ph = *physics_;
  btRigidBody* body = ph.doors[door];
  const world::SwingSpec& sw = spec_.doors[door].swing;
  ph.world.removeRigidBody(body);
  btVector3 inertia(0, 0, 0);
  body->getCollisionShape()->calculateLocalInertia(sw.mass, inertia);
  body->setMassProps(sw.mass, inertia);
  body->updateInertiaTensor();
  body->setLinearFactor(btVector3(1, 1, 0));
  body->setAngularFactor(btVector3(0, 0, 1));
  body->setLinearVelocity(btVector3(0, 0, 0));
  body->setAngularVelocity(btVector3(0, 0, 0));
  body->setDamping(0.0, 0.0);
  ph.world.addRigidBody(body, kLeafGroup, kLeafMask);
  body->forceActivationState(DISABLE_DEACTIVATION);
  ph.world.addConstraint(ph.hinges[door].get(), true);
}

// Stops a leaf where it is, `angle` from shut, as a static body (as rigid as a wall).
void World::holdLeaf(int door, LeafState state, double angle) {
  Leaf& leaf = leaves_[door];
  const bool moving = leaf.state == LeafState::Opening || leaf.state == LeafState::Closing;
  leaf.state = state;
  leaf.angle = angle;
  if (!moving) return;
  Physics& ph = *physics_;
  btRigidBody* body = ph.doors[door];
  ph.world.removeConstraint(ph.hinges[door].get());
  ph.world.removeRigidBody(body);
  body->setMassProps(0.0, btVector3(0, 0, 0));
  body->setLinearVelocity(btVector3(0, 0, 0));
  body->setAngularVelocity(btVector3(0, 0, 0));
  const Pose2 pose = spec_.doors[door].leafPose(angle);
  const btTransform t = planarTransform(pose.position, pose.yaw, 0.5 * spec_.wall_height);
  body->setWorldTransform(t);
  body->setInterpolationWorldTransform(t);
  ph.world.addRigidBody(body, kLeafGroup, kLeafMask);
  body->forceActivationState(ISLAND_SLEEPING);
  ph.world.updateSingleAabb(body);
}

void World::step() {
  Physics& ph = *physics_;
  base_.update(config_.dt);
  const Twist t = base_.twist();
  const Pose2 pose = robotPose();
  ph.robot->setLinearVelocity(btVector3(t.v * std::cos(pose.yaw), t.v * std::sin(pose.yaw), 0));
  ph.robot->setAngularVelocity(btVector3(0, 0, t.omega));
  if (people_) stepPeopleBefore();
  driveLeaves();
  ph.world.stepSimulation(config_.dt, 1, config_.dt);
  pose_.reset();
  ++steps_;
  if (people_) stepPeopleAfter();

  opened_.clear();
  doors_.update(time(), opened_);
  for (int d : opened_) {
    if (spec_.doors[d].model == world::DoorModel::Vanish)
      applyDoorState(d);
    else
      startSwing(d, spec_.doors[d].swing.open_angle);
  }
  updateLeaves();

  if (config_.lidar_enabled && steps_ % scan_period_steps_ == 0) {
    takeScan(scan_, robotPose(), config_.lidar_noise ? Noise::On : Noise::Off);
    ++scan_count_;
  }
}

std::int64_t World::stepFor(double seconds) {
  const std::int64_t n = std::max<std::int64_t>(0, std::llround(std::ceil(seconds / config_.dt - 1e-9)));
  for (std::int64_t i = 0; i < n; ++i) step();
  return n;
}

Pose2 World::robotPose() const {
  if (pose_) return *pose_;
  const btTransform& t = physics_->robot->getWorldTransform();
  const btMatrix3x3& b = t.getBasis();
  pose_ = Pose2{Vec2(t.getOrigin().x(), t.getOrigin().y()), std::atan2(b[1][0], b[0][0])};
  return *pose_;
}

Twist World::robotTwist() const {
  const btVector3 v = physics_->robot->getLinearVelocity();
  const Pose2 pose = robotPose();
  return Twist{v.x() * std::cos(pose.yaw) + v.y() * std::sin(pose.yaw),
               physics_->robot->getAngularVelocity().z()};
}

void World::teleportRobot(const Pose2& pose) {
  btRigidBody* robot = physics_->robot.get();
  const btTransform t = planarTransform(pose.position, pose.yaw, 0.5 * spec_.robot.height);
  robot->setWorldTransform(t);
  pose_.reset();
  robot->getMotionState()->setWorldTransform(t);
  robot->setInterpolationWorldTransform(t);
  robot->setLinearVelocity(btVector3(0, 0, 0));
  robot->setAngularVelocity(btVector3(0, 0, 0));
  robot->clearForces();
  physics_->world.updateSingleAabb(robot);
  base_.reset();
}

std::vector<Contact> World::robotContacts(double threshold) const {
  std::vector<Contact> out;
  btCollisionDispatcher& disp = physics_->dispatcher;
  const btCollisionObject* robot = physics_->robot.get();
  for (int m = 0; m < disp.getNumManifolds(); ++m) {
    const btPersistentManifold* man = disp.getManifoldByIndexInternal(m);
    const btCollisionObject* other = nullptr;
    if (man->getBody0() == robot)
      other = man->getBody1();
    else if (man->getBody1() == robot)
      other = man->getBody0();
    if (!other) continue;
    double closest = std::numeric_limits<double>::infinity();
    for (int p = 0; p < man->getNumContacts(); ++p)
      closest = std::min<double>(closest, man->getContactPoint(p).getDistance());
    if (!(closest <= threshold)) continue;
    Contact c;
    c.distance = closest;
    const int idx = other->getUserIndex2();
    switch (other->getUserIndex()) {
      case kWall:
        c.with = "wall";
        break;
      case kDoor:
        c.with = "door:" + spec_.doors[idx].name;
        break;
      case kObstacle:
        c.with = "obstacle:" + spec_.obstacles[idx].name;
        break;
      case kRuntimeObstacle:
        c.with = "obstacle:" + runtime_obstacles_[idx].name;
        break;
      default:
        c.with = "body";
        break;
    }
    out.push_back(c);
  }
  return out;
}

namespace {

// The lidar's view of one Bullet shape at transform t, cut by the scan plane: a box's edges that
// face the sensor, a cylinder's circle, a compound's children in turn.
void addToScene(PlanarScene& scene, const btCollisionShape* shape, const btTransform& t, double plane,
                const Vec2& origin) {
  const btVector3& c = t.getOrigin();
  if (shape->getShapeType() == BOX_SHAPE_PROXYTYPE) {
    const btVector3 half = static_cast<const btBoxShape*>(shape)->getHalfExtentsWithMargin();
    if (plane < c.z() - half.z() || plane > c.z() + half.z()) return;
    const btMatrix3x3& b = t.getBasis();
    const Vec2 ux(b[0][0], b[1][0]), uy(b[0][1], b[1][1]);
    const Vec2 ctr(c.x(), c.y());
    // Corners counter-clockwise; an edge faces the sensor when the sensor is on its right.
    const Vec2 corners[4] = {ctr - half.x() * ux - half.y() * uy, ctr + half.x() * ux - half.y() * uy,
                             ctr + half.x() * ux + half.y() * uy, ctr - half.x() * ux + half.y() * uy};
    for (int k = 0; k < 4; ++k) {
      const Vec2& a = corners[k];
      const Vec2& e = corners[(k + 1) % 4];
      if (cross(e - a, origin - a) < 0.0) scene.segments.push_back({a, e});
    }
  } else if (shape->getShapeType() == CYLINDER_SHAPE_PROXYTYPE) {
    const auto* cyl = static_cast<const btCylinderShape*>(shape);
    const double hz = cyl->getHalfExtentsWithMargin().z();
    if (plane < c.z() - hz || plane > c.z() + hz) return;
    scene.circles.push_back({Vec2(c.x(), c.y()), cyl->getRadius()});
  } else if (shape->getShapeType() == COMPOUND_SHAPE_PROXYTYPE) {
    const auto* compound = static_cast<const btCompoundShape*>(shape);
    for (int i = 0; i < compound->getNumChildShapes(); ++i)
      addToScene(scene, compound->getChildShape(i), t * compound->getChildTransform(i), plane, origin);
  }
  // World builds only boxes, upright cylinders and compounds of boxes; the lidar sees those.
}

}  // namespace

void World::buildScene(const Vec2& origin) {
  PlanarScene& scene = caster_->scene;
  scene.clear();
  const double plane = spec_.robot.lidar.height;
  const btCollisionObjectArray& objects = physics_->world.getCollisionObjectArray();
  const btCollisionObject* robot = physics_->robot.get();
  const double range = spec_.robot.lidar.range_max;
  for (int i = 0; i < objects.size(); ++i) {
    const btCollisionObject* obj = objects[i];
    if (obj == robot || obj->getUserIndex() == kPerson) continue;  // walkers: below
    const btCollisionShape* shape = obj->getCollisionShape();
    if (shape->getShapeType() == COMPOUND_SHAPE_PROXYTYPE) {
      // A square of walls wholly beyond the lidar's range cannot shorten a ray: exact to skip.
      btVector3 lo, hi;
      shape->getAabb(obj->getWorldTransform(), lo, hi);
      const double dx = std::max({lo.x() - origin.x(), 0.0, origin.x() - hi.x()});
      const double dy = std::max({lo.y() - origin.y(), 0.0, origin.y() - hi.y()});
      if (dx * dx + dy * dy > range * range) continue;
    }
    addToScene(scene, shape, obj->getWorldTransform(), plane, origin);
  }
  // Walkers, where the pedestrian model has them (near the robot, their bodies are there too).
  if (!people_) return;
  for (const auto& w : people_->walkers())
    if (w.present() && plane <= w.body.height) scene.circles.push_back({w.position, w.body.radius});
}

void World::takeScan(LidarScan& out, const Pose2& sensor, Noise noise) {
  const LidarSpec& lidar = spec_.robot.lidar;
  if (config_.lidar_backend == LidarBackend::PlanarCaster) buildScene(sensor.position);
  out.time = time();
  out.pose = sensor;
  lidarAngles(lidar, out.angle_min, out.angle_increment);
  out.range_max = lidar.range_max;
  if (config_.lidar_backend == LidarBackend::PlanarCaster) {
    caster_->caster.cast(caster_->scene, sensor, lidar.range_max, out.ranges);
  } else {
    out.ranges.resize(lidar.rays);
    for (int i = 0; i < lidar.rays; ++i)
      out.ranges[i] =
          static_cast<float>(bulletRayRange(sensor.position, sensor.yaw + out.angleOf(i), lidar.range_max));
  }
  if (noise == Noise::On) addRangeNoise(lidar, lidar_rng_, out.ranges);
}

double World::requestAllOpen() {
  double latest = time();
  for (int d = 0; d < static_cast<int>(spec_.doors.size()); ++d) {
    const double at = requestOpen(d);
    if (std::isfinite(at)) latest = std::max(latest, at);
  }
  return latest;
}

LidarScan World::scanNow() {
  LidarScan s;
  takeScan(s, robotPose(), config_.lidar_noise ? Noise::On : Noise::Off);
  return s;
}

LidarScan World::scanFrom(const Pose2& sensor) {
  LidarScan s;
  takeScan(s, sensor, Noise::Off);
  return s;
}

namespace {
struct RayIgnoring : btCollisionWorld::ClosestRayResultCallback {
  RayIgnoring(const btVector3& from, const btVector3& to, const btCollisionObject* ignore)
      : ClosestRayResultCallback(from, to), ignore_(ignore) {}
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    if (proxy->m_clientObject == ignore_) return false;
    return ClosestRayResultCallback::needsCollision(proxy);
  }
  const btCollisionObject* ignore_;
};
}  // namespace

double World::bulletRayRange(const Vec2& from, double angle, double range_max) const {
  const double z = spec_.robot.lidar.height;
  const btVector3 a(from.x(), from.y(), z);
  const btVector3 b(from.x() + range_max * std::cos(angle), from.y() + range_max * std::sin(angle), z);
  RayIgnoring cb(a, b, physics_->robot.get());
  physics_->world.rayTest(a, b, cb);
  return cb.hasHit() ? cb.m_closestHitFraction * range_max : range_max;
}

int World::addObstacle(const ObstacleSpec& o) {
  const int handle = static_cast<int>(runtime_obstacles_.size());
  runtime_obstacles_.push_back(o);
  const double h = spec_.wall_height;
  std::unique_ptr<btCollisionShape> shape = Physics::obstacle(o, h);
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
  info.m_startWorldTransform = planarTransform(o.pose.position, o.pose.yaw, 0.5 * h);
  auto body = std::make_unique<btRigidBody>(info);
  body->setUserIndex(kRuntimeObstacle);
  body->setUserIndex2(handle);
  physics_->world.addRigidBody(body.get());
  physics_->shapes.push_back(std::move(shape));
  physics_->runtime[handle] = std::move(body);
  return handle;
}

void World::removeObstacle(int handle) {
  auto it = physics_->runtime.find(handle);
  if (it == physics_->runtime.end()) return;
  physics_->world.removeRigidBody(it->second.get());
  physics_->runtime.erase(it);
}

void World::reset() {
  runtime_obstacles_.clear();
  person_contacts_ = {};
  if (people_) {
    people_rng_ = people_->rng();  // the stream goes on
    std::fill(touching_.begin(), touching_.end(), 0);
  }
  doors_.reset();
  base_.reset();
  steps_ = 0;
  scan_count_ = 0;
  scan_ = LidarScan{};
  // Rebuilding every Bullet object leaves no contact cache or solver state behind, so an
  // episode after reset is exactly an episode in a new world.
  physics_.reset();
  pose_.reset();
  buildPhysics();
}

void World::reset(std::uint64_t seed) {
  reset(seed, start_of_day_);
}

void World::reset(std::uint64_t seed, double start_of_day) {
  doors_.reseed(Rng::stream(seed, "doors"));
  lidar_rng_ = Rng::stream(seed, "lidar");
  start_of_day_ = start_of_day;
  reset();
  if (people_) people_rng_ = Rng::stream(seed, "people");
}

// --- people -----------------------------------------------------------------------------------

void World::stepPeopleBefore() {
  Physics& ph = *physics_;
  if (steps_ == 0) people_->reset(people_rng_, timeOfDay(), robotPose().position);
  door_closed_.resize(spec_.doors.size());
  for (int d = 0; d < static_cast<int>(spec_.doors.size()); ++d) door_closed_[d] = !doorOpen(d);
  const double radius = spec_.robot.footprint_radius;
  if (steps_ % steer_period_steps_ == 0) {
    entered_.clear();
    left_.clear();
    people_->steer(timeOfDay(), steer_period_steps_ * config_.dt, robotPose(), radius, door_closed_, entered_,
                   left_);
    for (int i : left_) touching_[i] = 0;
  }
  const Pose2 robot = robotPose();
  people_->move(config_.dt, robot, radius, door_closed_);
  // A walker near the robot is a body in Bullet, where the robot's contacts are found; farther,
  // only the lidar sees it (buildScene), from the pedestrian model.
  const auto& walkers = people_->walkers();
  for (std::size_t i = 0; i < walkers.size(); ++i) {
    const auto& w = walkers[i];
    const bool wanted =
        w.present() && people_->near(static_cast<int>(i), robot.position, radius, kContactZone);
    btCollisionObject* body = ph.people[i].get();
    if (!wanted) {
      if (ph.person_in_world[i]) {
        ph.world.removeCollisionObject(body);
        ph.person_in_world[i] = 0;
      }
      continue;
    }
    btTransform& at = body->getWorldTransform();
    if (ph.person_in_world[i]) {
      const btVector3& o = at.getOrigin();
      if (o.x() == w.position.x() && o.y() == w.position.y()) continue;  // standing: nothing to update
      at.setOrigin(btVector3(w.position.x(), w.position.y(), o.z()));
      ph.world.updateSingleAabb(body);
      continue;
    }
    at = planarTransform(w.position, 0.0, 0.5 * w.body.height);
    // Walkers meet only the robot in Bullet: walls, doors and each other are the pedestrian
    // model's, which keeps them out of walls and apart.
    ph.world.addCollisionObject(body, btBroadphaseProxy::CharacterFilter, btBroadphaseProxy::DefaultFilter);
    ph.person_in_world[i] = 1;
  }
}

void World::stepPeopleAfter() {
  Physics& ph = *physics_;
  const auto& walkers = people_->walkers();
  // Robot-person touches: a new one is an event, the robot's when it was moving into the person.
  std::vector<char> now(touching_.size(), 0);
  btCollisionDispatcher& disp = ph.dispatcher;
  const btCollisionObject* robot = ph.robot.get();
  for (int m = 0; m < disp.getNumManifolds(); ++m) {
    const btPersistentManifold* man = disp.getManifoldByIndexInternal(m);
    const btCollisionObject* other = man->getBody0() == robot   ? man->getBody1()
                                     : man->getBody1() == robot ? man->getBody0()
                                                                : nullptr;
    if (!other || other->getUserIndex() != kPerson) continue;
    for (int c = 0; c < man->getNumContacts(); ++c)
      if (man->getContactPoint(c).getDistance() <= kTouchDistance) now[other->getUserIndex2()] = 1;
  }
  const Vec2 here = robotPose().position;
  const btVector3 rv = ph.robot->getLinearVelocity();
  for (std::size_t i = 0; i < now.size(); ++i) {
    if (now[i] && !touching_[i]) {
      const Vec2 toward = (walkers[i].position - here).normalized();
      if (Vec2(rv.x(), rv.y()).dot(toward) > kRobotMovingInto)
        ++person_contacts_.robot_moving;
      else
        ++person_contacts_.robot_stopped;
    }
    touching_[i] = now[i];
  }
}

std::vector<PersonState> World::people() const {
  std::vector<PersonState> out;
  if (!people_) return out;
  for (const auto& w : people_->walkers())
    out.push_back({w.name, w.position, w.velocity, w.body.radius, w.present()});
  return out;
}

void World::recordPeople(double t, world::PeopleRecord& out) const {
  if (!people_) return;
  for (const auto& w : people_->walkers())
    if (w.present()) out.push_back({t, w.name, w.position, w.body.radius});
}

int World::peoplePresent() const {
  return people_ ? people_->presentCount() : 0;
}

}  // namespace tmprl::sim
