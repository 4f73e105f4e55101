#include "robot_base.hpp"

#include <cmath>
#include <cstring>

namespace tmprl::sim::detail {

void RobotBase::build(BulletWorld& bullet, const world::Pose2& start, int index) {
  const world::RobotModel& m = model_;
  auto shape =
      std::make_unique<btCylinderShapeZ>(btVector3(m.footprint_radius, m.footprint_radius, 0.5 * m.height));
  shape->setMargin(0.01);
  btVector3 inertia(0, 0, 0);
  shape->calculateLocalInertia(m.mass, inertia);
  bullet.robot_states.push_back(
      std::make_unique<btDefaultMotionState>(planarTransform(start.position, start.yaw, 0.5 * m.height)));
  btRigidBody::btRigidBodyConstructionInfo info(m.mass, bullet.robot_states.back().get(), shape.get(),
                                                inertia);
  info.m_friction = 0.3;
  info.m_restitution = 0.0;
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  bullet.robots.push_back(std::make_unique<btRigidBody>(info));
  body_ = bullet.robots.back().get();
  body_->setUserIndex(kRobot);
  body_->setUserIndex2(index);
  body_->setActivationState(DISABLE_DEACTIVATION);
  body_->setLinearFactor(btVector3(1, 1, 0));
  body_->setAngularFactor(btVector3(0, 0, 1));
  // Continuous collision as a second guard against tunnelling through thin doors.
  body_->setCcdMotionThreshold(0.5 * m.footprint_radius);
  body_->setCcdSweptSphereRadius(0.8 * m.footprint_radius);
  bullet.world.addRigidBody(body_);
  bullet.shapes.push_back(std::move(shape));
  pose_.reset();
  stood_still_ = false;
}

void RobotBase::applyCommand(double dt) {
  before_step_ = body_->getWorldTransform();
  drive_.update(dt);
  const Twist t = drive_.twist();
  const world::Pose2 p = pose();
  body_->setLinearVelocity(btVector3(t.v * std::cos(p.yaw), t.v * std::sin(p.yaw), 0));
  body_->setAngularVelocity(btVector3(0, 0, t.omega));
}

namespace {
// The same bits in every component that Bullet uses (not the vectors' padding).
bool sameBits(const btTransform& a, const btTransform& b) {
  auto same = [](const btVector3& x, const btVector3& y) {
    return std::memcmp(x.m_floats, y.m_floats, 3 * sizeof(btScalar)) == 0;
  };
  return same(a.getOrigin(), b.getOrigin()) && same(a.getBasis()[0], b.getBasis()[0]) &&
         same(a.getBasis()[1], b.getBasis()[1]) && same(a.getBasis()[2], b.getBasis()[2]);
}
}  // namespace

void RobotBase::moved() {
  pose_.reset();
  stood_still_ = sameBits(before_step_, body_->getWorldTransform());
}

bool RobotBase::atRest() const {
  const WheelSpeeds& w = drive_.wheels();
  const Twist& c = drive_.commanded();
  // +0 wheels stay +0 under a zero command (a -0 would turn +0 in the next update).
  auto stopped = [](double x) { return x == 0.0 && !std::signbit(x); };
  return stood_still_ && stopped(w.left) && stopped(w.right) && c.v == 0.0 && c.omega == 0.0;
}

world::Pose2 RobotBase::pose() const {
  if (pose_) return *pose_;
  const btTransform& t = body_->getWorldTransform();
  const btMatrix3x3& b = t.getBasis();
  pose_ = world::Pose2{Vec2(t.getOrigin().x(), t.getOrigin().y()), std::atan2(b[1][0], b[0][0])};
  return *pose_;
}

Twist RobotBase::twist() const {
  const btVector3 v = body_->getLinearVelocity();
  const world::Pose2 p = pose();
  return Twist{v.x() * std::cos(p.yaw) + v.y() * std::sin(p.yaw), body_->getAngularVelocity().z()};
}

void RobotBase::teleport(BulletWorld& bullet, const world::Pose2& p) {
  const btTransform t = planarTransform(p.position, p.yaw, 0.5 * model_.height);
  body_->setWorldTransform(t);
  pose_.reset();
  body_->getMotionState()->setWorldTransform(t);
  body_->setInterpolationWorldTransform(t);
  body_->setLinearVelocity(btVector3(0, 0, 0));
  body_->setAngularVelocity(btVector3(0, 0, 0));
  body_->clearForces();
  bullet.world.updateSingleAabb(body_);
  drive_.reset();
  stood_still_ = false;
}

}  // namespace tmprl::sim::detail
