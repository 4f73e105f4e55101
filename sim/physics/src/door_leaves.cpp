#include "door_leaves.hpp"

#include <algorithm>
#include <cmath>

namespace tmprl::sim::detail {
namespace {

// How far an open door is moved: out of the scan plane and of every contact.
constexpr double kOpenDoorDrop = 50.0;

// A leaf meets the robot only: walls and furniture it is hung clear of (the loader checks its
// sweep), and people it stops for from the pedestrian model (touchedAhead).
constexpr int kLeafGroup = 1 << 6;
constexpr int kLeafMask = btBroadphaseProxy::DefaultFilter;
constexpr double kLeafArrived = 0.004;                    // rad from its target at which a leaf has arrived
constexpr double kWithinOpen = 2.0 * world::kPi / 180.0;  // rad: a swing's time is until it is this near
constexpr double kLeafTouch = 0.002;                      // m: a contact this close stops a leaf
constexpr double kLeafFriction = 0.3;                     // a held leaf's, as a wall's
constexpr double kSweepMargin = 0.05;  // m a body must keep from a sweep for the leaf to move on
constexpr double kCloseBehind = 3.0;   // m from a doorway within which a robot coming holds the closer

// Whether p is within `reach` of some point of a leaf at any angle (of the disc of its width about
// the hinge): the cheap test before the exact ones, which take an arctangent and a sine. Every
// point of the leaf's box lies within width + thickness of the hinge, and of its sweep within width.
bool withinReach(const world::DoorSpec& door, const Vec2& p, double reach) {
  const double r = door.width + reach;
  return (p - door.hinge()).squaredNorm() < r * r;
}

}  // namespace

void DoorLeaves::build(BulletWorld& bullet) {
  const double h = spec_.wall_height;
  bullet.doors.clear();
  for (std::size_t i = 0; i < spec_.doors.size(); ++i) {
    const auto& d = spec_.doors[i];
    if (d.model == world::DoorModel::Vanish) {
      bullet.doors.push_back(bullet.addStatic(BulletWorld::box(0.5 * d.width, 0.5 * d.thickness, 0.5 * h),
                                              planarTransform(d.center, d.yaw, 0.5 * h), kDoor,
                                              static_cast<int>(i)));
      continue;
    }
    // A hinged leaf: a box whose local x runs from the hinge (at -width/2) to its free end. It
    // starts shut and static; it is a kinematic body only while its motor turns it (drive).
    const Pose2 shut = d.leafPose(0.0);
    auto shape = BulletWorld::box(0.5 * d.width, 0.5 * d.thickness, 0.5 * h);
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
    info.m_startWorldTransform = planarTransform(shut.position, shut.yaw, 0.5 * h);
    info.m_friction = kLeafFriction;
    info.m_restitution = 0.0;
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(kDoor);
    body->setUserIndex2(static_cast<int>(i));
    bullet.world.addRigidBody(body.get(), kLeafGroup, kLeafMask);
    body->forceActivationState(ISLAND_SLEEPING);
    bullet.doors.push_back(body.get());
    bullet.shapes.push_back(std::move(shape));
    bullet.statics.push_back(std::move(body));
  }
}

void DoorLeaves::buildProfiles(const std::vector<Vec2>& starts) {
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
    leaf.accel = accel;
    leaf.brake = 0.5 * accel;
    const double k = 0.5 / accel + 0.5 / leaf.brake;
    const double t = sw.swing_time + std::sqrt(2.0 * leaf.brake * kWithinOpen) / leaf.brake;
    const double disc = t * t - 4.0 * k * sw.open_angle;
    // Too weak a motor for the swing time: as fast as it can (the swing takes longer).
    leaf.cruise = disc > 0.0 ? (t - std::sqrt(disc)) / (2.0 * k) : t / (2.0 * k);
    for (const Vec2& start : starts)
      leaf.robot_side.push_back((start - d.center).dot(d.normal()) < 0.0 ? -1 : 1);
  }
}

void DoorLeaves::applyVanishing(BulletWorld& bullet, int door) {
  const auto& d = spec_.doors[door];
  const double z = 0.5 * spec_.wall_height - (controller_.isOpen(door) ? kOpenDoorDrop : 0.0);
  btRigidBody* body = bullet.doors[door];
  body->setWorldTransform(planarTransform(d.center, d.yaw, z));
  bullet.world.updateSingleAabb(body);
}

void DoorLeaves::applyAllVanishing(BulletWorld& bullet) {
  for (int d = 0; d < static_cast<int>(spec_.doors.size()); ++d)
    if (spec_.doors[d].model == world::DoorModel::Vanish) applyVanishing(bullet, d);
}

// A Shut or Open leaf is still; a Blocked one waits for a sweep that only the robot or a person
// can clear. The closer of an open leaf that the robot went through counts from when the sweep
// cleared, which closer() decides step by step: not quiet (it fires within closes_after).
bool DoorLeaves::quiet() const {
  for (std::size_t d = 0; d < leaves_.size(); ++d) {
    if (spec_.doors[d].model != world::DoorModel::Hinge) continue;
    const Leaf& leaf = leaves_[d];
    if (leaf.state == LeafState::Opening || leaf.state == LeafState::Closing) return false;
    if (leaf.state == LeafState::Open && leaf.passed && !leaf.propped &&
        std::isfinite(spec_.doors[d].swing.closes_after))
      return false;
  }
  return true;
}

bool DoorLeaves::open(int door) const {
  if (spec_.doors[door].model == world::DoorModel::Vanish) return controller_.isOpen(door);
  return leaves_[door].state == LeafState::Open;
}

LeafState DoorLeaves::state(int door) const {
  if (spec_.doors[door].model == world::DoorModel::Vanish)
    return controller_.isOpen(door) ? LeafState::Open : LeafState::Shut;
  return leaves_[door].state;
}

double DoorLeaves::angle(int door) const {
  if (spec_.doors[door].model == world::DoorModel::Vanish)
    return controller_.isOpen(door) ? spec_.doors[door].swing.open_angle : 0.0;
  return leaves_[door].angle;
}

Pose2 DoorLeaves::pose(const BulletWorld& bullet, int door) const {
  const btTransform& t = bullet.doors[door]->getWorldTransform();
  const btMatrix3x3& b = t.getBasis();
  return Pose2{Vec2(t.getOrigin().x(), t.getOrigin().y()), std::atan2(b[1][0], b[0][0])};
}

void DoorLeaves::propOpen(BulletWorld& bullet, int door, double now) {
  controller_.openNow(door, now);
  if (spec_.doors[door].model == world::DoorModel::Vanish) {
    applyVanishing(bullet, door);
    return;
  }
  Leaf& leaf = leaves_[door];
  const double open = spec_.doors[door].swing.open_angle;
  leaf.target = open;
  leaf.propped = true;
  if (leaf.state == LeafState::Opening || leaf.state == LeafState::Closing) {
    holdLeaf(bullet, door, LeafState::Open, open);  // off its hinge, static, at open
    return;
  }
  leaf.state = LeafState::Open;
  leaf.angle = open;
  const Pose2 pose = spec_.doors[door].leafPose(open);
  btRigidBody* body = bullet.doors[door];
  body->setWorldTransform(planarTransform(pose.position, pose.yaw, 0.5 * spec_.wall_height));
  bullet.world.updateSingleAabb(body);
}

void DoorLeaves::close(BulletWorld& bullet, int door) {
  leaves_[door].propped = false;
  controller_.close(door);
  if (spec_.doors[door].model == world::DoorModel::Vanish)
    applyVanishing(bullet, door);
  else if (leaves_[door].state != LeafState::Shut)
    startSwing(bullet, door, 0.0);
}

// The motor of each moving leaf: toward its target at `cruise`, slowing at `brake` so that it
// comes to rest there (v = sqrt(2 brake |e|) near the end), its speed changing by at most
// max_torque / I a second. The leaf is moved there kinematically, unless that step would bring it
// within touch of a robot or a person ahead of it: then it stops where it is, blocked.
void DoorLeaves::drive(const LeafContext& at, double dt) {
  for (int d = 0; d < static_cast<int>(leaves_.size()); ++d) {
    Leaf& leaf = leaves_[d];
    if (leaf.state != LeafState::Opening && leaf.state != LeafState::Closing) continue;
    const double e = leaf.target - leaf.angle;
    const double v = std::copysign(std::min(leaf.cruise, std::sqrt(2.0 * leaf.brake * std::abs(e))), e);
    const double speed = leaf.speed + std::clamp(v - leaf.speed, -leaf.accel * dt, leaf.accel * dt);
    // A step that would reach the target (or pass it) ends on it.
    const double next =
        std::abs(speed * dt) >= std::abs(e) && speed * e > 0.0 ? leaf.target : leaf.angle + speed * dt;
    if (blockedAhead(at, d, next)) {
      holdLeaf(at.bullet, d, LeafState::Blocked, leaf.angle);
      continue;
    }
    leaf.speed = speed;
    leaf.angle = next;
    const Pose2 pose = spec_.doors[d].leafPose(next);
    at.bullet.doors[d]->setWorldTransform(planarTransform(pose.position, pose.yaw, 0.5 * spec_.wall_height));
  }
}

void DoorLeaves::update(const LeafContext& at, std::vector<int>& opened) {
  opened.clear();
  controller_.update(at.time, opened);
  for (int d : opened) {
    if (spec_.doors[d].model == world::DoorModel::Vanish)
      applyVanishing(at.bullet, d);
    else
      startSwing(at.bullet, d, spec_.doors[d].swing.open_angle);
  }
  for (int d = 0; d < static_cast<int>(leaves_.size()); ++d) {
    if (spec_.doors[d].model != world::DoorModel::Hinge) continue;
    stepLeaf(at, d);
    if (std::isfinite(spec_.doors[d].swing.closes_after)) closer(at, d);
  }
}

// After the step, for a hinged leaf: whether the robot drove into it or a person walked into it
// ahead of it (it stops there, Blocked, until its sweep is clear again), whether it arrived.
void DoorLeaves::stepLeaf(const LeafContext& at, int d) {
  Leaf& leaf = leaves_[d];
  if (leaf.state == LeafState::Opening || leaf.state == LeafState::Closing) {
    if (touchedAhead(at, d))
      holdLeaf(at.bullet, d, LeafState::Blocked, leaf.angle);
    else if (std::abs(leaf.target - leaf.angle) < kLeafArrived)
      holdLeaf(at.bullet, d, leaf.target > 0.0 ? LeafState::Open : LeafState::Shut, leaf.target);
  } else if (leaf.state == LeafState::Blocked) {
    if (sweepClear(at, d, leaf.angle, leaf.target)) {
      leaf.state = leaf.target > 0.0 ? LeafState::Opening : LeafState::Closing;
      putOnHinge(at.bullet, d);
    }
  }
}

// Whether p is ahead of the leaf: on the side it turns toward.
bool DoorLeaves::turnsToward(int d, const Vec2& p) const {
  const Leaf& leaf = leaves_[d];
  const double heading = leaf.target > leaf.angle ? 1.0 : -1.0;
  return heading * (spec_.doors[d].angleAboutHinge(p) - leaf.angle) > 0.0;
}

// Whether turning the leaf on to `next` would bring it within touch of a robot or a person ahead
// of it (on the side it turns toward; one behind it does not stop it).
bool DoorLeaves::blockedAhead(const LeafContext& at, int d, double next) const {
  const auto& spec = spec_.doors[d];
  const double pad = 0.5 * spec.thickness + kLeafTouch;
  auto stops = [&](const Vec2& p, double radius) {
    return withinReach(spec, p, radius + pad) && turnsToward(d, p) &&
           spec.distanceToSweep(p, leaves_[d].angle, next) < radius + pad;
  };
  for (const RobotDisc& r : at.robots)
    if (stops(r.position, r.radius)) return true;
  if (at.people)
    for (const auto& w : at.people->walkers())
      if (w.present() && stops(w.position, w.body.radius)) return true;
  return false;
}

// Whether a robot (a Bullet contact) or a person (from the pedestrian model) touches the leaf
// ahead of it: one behind it, pushing it on, does not stop it.
bool DoorLeaves::touchedAhead(const LeafContext& at, int d) const {
  const auto& spec = spec_.doors[d];
  const Leaf& leaf = leaves_[d];
  bool touched = false;
  for (std::size_t r = 0; r < at.bodies.size() && !touched; ++r)
    if (withinReach(spec, at.robots[r].position, at.robots[r].radius + spec.thickness + kLeafTouch) &&
        turnsToward(d, at.robots[r].position))
      forEachContact(at.bullet.dispatcher, at.bodies[r], [&](const btCollisionObject* other, double closest) {
        if (other == at.bullet.doors[d] && closest <= kLeafTouch) touched = true;
      });
  if (at.people && !touched) {
    const Vec2 h = spec.hinge(), tip = h + spec.width * spec.leafDirection(leaf.angle);
    for (const auto& w : at.people->walkers())
      if (w.present() && withinReach(spec, w.position, w.body.radius + spec.thickness + kLeafTouch) &&
          turnsToward(d, w.position) &&
          world::distanceToSegment(w.position, h, tip) < w.body.radius + 0.5 * spec.thickness + kLeafTouch)
        touched = true;
  }
  return touched;
}

// The closer: a robot goes through (crosses the door's line within the doorway), then every robot
// keeps out of the sweep and the doorway, and no other robot is coming toward it (robotComing);
// the leaf swings shut so as to be shut closes_after later.
void DoorLeaves::closer(const LeafContext& at, int d) {
  const auto& spec = spec_.doors[d];
  Leaf& leaf = leaves_[d];
  for (std::size_t r = 0; r < at.robots.size(); ++r) {
    const Vec2 rel = at.robots[r].position - spec.center;
    const int side = rel.dot(spec.normal()) < 0.0 ? -1 : 1;
    if (side != leaf.robot_side[r] && std::abs(rel.dot(spec.axis())) < 0.5 * spec.width) {
      leaf.passed = true;
      leaf.passed_by = static_cast<int>(r);
    }
    leaf.robot_side[r] = side;
  }
  if (leaf.state != LeafState::Open || !leaf.passed || leaf.propped) return;
  bool clear = sweepClear(at, d, 0.0, spec.swing.open_angle);
  for (const RobotDisc& r : at.robots)
    clear = clear && world::distanceToRect(r.position, spec.center, spec.axis(), 0.5 * spec.width,
                                           0.5 * spec.thickness) >= r.radius + kSweepMargin;
  if (!clear || robotComing(at, d)) {
    leaf.clear_since = -1.0;
    return;
  }
  if (leaf.clear_since < 0.0) leaf.clear_since = at.time;
  if (at.time - leaf.clear_since >= std::max(0.0, spec.swing.closes_after - spec.swing.swing_time) - 1e-9) {
    controller_.close(d);  // a later open_door asks afresh
    leaf.passed = false;
    leaf.clear_since = -1.0;
    startSwing(at.bullet, d, 0.0);
  }
}

// Whether a robot of the fleet other than the one that went through last comes toward the
// doorway, near it: the closer waits for it (a door held open for the robot close behind).
bool DoorLeaves::robotComing(const LeafContext& at, int door) const {
  const auto& spec = spec_.doors[door];
  for (std::size_t r = 0; r < at.robots.size(); ++r) {
    if (static_cast<int>(r) == leaves_[door].passed_by) continue;
    const Vec2 to_door = spec.center - at.robots[r].position;
    if (to_door.norm() < kCloseBehind && at.robots[r].velocity.dot(to_door.normalized()) > kRobotMovingInto)
      return true;
  }
  return false;
}

// Whether every robot and every person present keep clear of the leaf's sweep between two angles.
bool DoorLeaves::sweepClear(const LeafContext& at, int door, double from, double to) const {
  const auto& spec = spec_.doors[door];
  const double pad = 0.5 * spec.thickness + kSweepMargin;
  for (const RobotDisc& r : at.robots)
    if (spec.distanceToSweep(r.position, from, to) < r.radius + pad) return false;
  if (at.people)
    for (const auto& w : at.people->walkers())
      if (w.present() && spec.distanceToSweep(w.position, from, to) < w.body.radius + pad) return false;
  return true;
}

// Sets a leaf turning toward `target` on its hinge (a dynamic body while it moves). A blocked
// leaf takes the new target and moves once its sweep is clear.
void DoorLeaves::startSwing(BulletWorld& bullet, int door, double target) {
  Leaf& leaf = leaves_[door];
  const LeafState was = leaf.state;
  leaf.target = target;
  if (target > 0.0 && was != LeafState::Opening) {
    leaf.passed = false;
    leaf.clear_since = -1.0;
  }
  if (was == LeafState::Blocked) return;
  leaf.state = target > 0.0 ? LeafState::Opening : LeafState::Closing;
  if (was == LeafState::Shut || was == LeafState::Open) putOnHinge(bullet, door);  // else already on it
}

// Makes a held leaf a kinematic body, at rest, for its motor to turn (drive).
void DoorLeaves::putOnHinge(BulletWorld& bullet, int door) {
  btRigidBody* body = bullet.doors[door];
  leaves_[door].speed = 0.0;
  bullet.world.removeRigidBody(body);
  body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  body->setFriction(0.0);  // a moving leaf pushes what leans on it, and drags nothing along
  body->setInterpolationWorldTransform(body->getWorldTransform());
  bullet.world.addRigidBody(body, kLeafGroup, kLeafMask);
  body->forceActivationState(DISABLE_DEACTIVATION);
}

// Stops a leaf where it is, `angle` from shut, as a static body (as rigid as a wall).
void DoorLeaves::holdLeaf(BulletWorld& bullet, int door, LeafState state, double angle) {
  Leaf& leaf = leaves_[door];
  const bool moving = leaf.state == LeafState::Opening || leaf.state == LeafState::Closing;
  leaf.state = state;
  leaf.angle = angle;
  if (!moving) return;
  leaf.speed = 0.0;
  btRigidBody* body = bullet.doors[door];
  bullet.world.removeRigidBody(body);
  body->setCollisionFlags(body->getCollisionFlags() & ~btCollisionObject::CF_KINEMATIC_OBJECT);
  body->setFriction(kLeafFriction);
  body->setLinearVelocity(btVector3(0, 0, 0));
  body->setAngularVelocity(btVector3(0, 0, 0));
  const Pose2 pose = spec_.doors[door].leafPose(angle);
  const btTransform t = planarTransform(pose.position, pose.yaw, 0.5 * spec_.wall_height);
  body->setWorldTransform(t);
  body->setInterpolationWorldTransform(t);
  bullet.world.addRigidBody(body, kLeafGroup, kLeafMask);
  body->forceActivationState(ISLAND_SLEEPING);
  bullet.world.updateSingleAabb(body);
}

}  // namespace tmprl::sim::detail
