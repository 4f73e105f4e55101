#include "people_bridge.hpp"

#include <cmath>

namespace tmprl::sim::detail {
namespace {

// How often walkers steer (the social force); they move every physics step.
constexpr double kSteeringRateHz = 10.0;
// m beyond touching within which a walker is a body in Bullet: more than robot and walker can
// close in a step.
constexpr double kContactZone = 1.0;
// A robot-person touch is a contact point this close (metres; negative is penetration).
constexpr double kTouchDistance = 0.005;

}  // namespace

PeopleBridge::PeopleBridge(const world::WorldSpec& spec, const SocialForceParams& params, double dt, Rng rng)
    : people_(spec, params), rng_(std::move(rng)) {
  steer_period_steps_ = std::max<std::int64_t>(1, std::llround(1.0 / (kSteeringRateHz * dt)));
  contacts_.assign(spec.robotCount(), PersonContacts{});
  touching_.assign(spec.robotCount(), std::vector<char>(people_.walkers().size(), 0));
}

void PeopleBridge::build(BulletWorld& bullet) const {
  const auto& walkers = people_.walkers();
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
    bullet.people.push_back(std::move(body));
    bullet.shapes.push_back(std::move(person));
  }
  bullet.person_in_world.assign(walkers.size(), 0);
}

void PeopleBridge::reset() {
  std::fill(contacts_.begin(), contacts_.end(), PersonContacts{});
  total_ = {};
  rng_ = people_.rng();  // the stream goes on
  for (auto& t : touching_) std::fill(t.begin(), t.end(), 0);
}

void PeopleBridge::before(const WalkContext& at, const std::vector<char>& door_closed) {
  BulletWorld& ph = at.bullet;
  if (at.steps == 0) people_.reset(rng_, at.time_of_day, at.robots);
  if (at.steps % steer_period_steps_ == 0) {
    entered_.clear();
    left_.clear();
    people_.steer(at.time_of_day, steer_period_steps_ * at.dt, at.robots, door_closed, entered_, left_);
    for (auto& t : touching_)
      for (int i : left_) t[i] = 0;
  }
  people_.move(at.dt, at.robots, door_closed);
  const auto& walkers = people_.walkers();
  for (std::size_t i = 0; i < walkers.size(); ++i) {
    const auto& w = walkers[i];
    const bool wanted = w.present() && people_.near(static_cast<int>(i), at.robots, kContactZone);
    btCollisionObject* body = ph.people[i].get();
    if (!wanted) {
      if (ph.person_in_world[i]) {
        ph.world.removeCollisionObject(body);
        ph.person_in_world[i] = 0;
      }
      continue;
    }
    btTransform& where = body->getWorldTransform();
    if (ph.person_in_world[i]) {
      const btVector3& o = where.getOrigin();
      if (o.x() == w.position.x() && o.y() == w.position.y()) continue;  // standing: nothing to update
      where.setOrigin(btVector3(w.position.x(), w.position.y(), o.z()));
      ph.world.updateSingleAabb(body);
      continue;
    }
    where = planarTransform(w.position, 0.0, 0.5 * w.body.height);
    // Walkers meet only the robots in Bullet: walls, doors and each other are the pedestrian
    // model's, which keeps them out of walls and apart.
    ph.world.addCollisionObject(body, btBroadphaseProxy::CharacterFilter, btBroadphaseProxy::DefaultFilter);
    ph.person_in_world[i] = 1;
  }
}

// A new touch is an event, the robot's when it was moving into the person faster than
// kRobotMovingInto, else the person's.
void PeopleBridge::after(const WalkContext& at) {
  const auto& walkers = people_.walkers();
  for (std::size_t r = 0; r < at.bodies.size(); ++r) {
    now_.assign(walkers.size(), 0);
    forEachContact(at.bullet.dispatcher, at.bodies[r], [&](const btCollisionObject* other, double closest) {
      if (other->getUserIndex() == kPerson && closest <= kTouchDistance) now_[other->getUserIndex2()] = 1;
    });
    const Vec2 here = at.robots[r].position;
    const btVector3& rv = at.bodies[r]->getLinearVelocity();
    std::vector<char>& touching = touching_[r];
    for (std::size_t i = 0; i < now_.size(); ++i) {
      if (now_[i] && !touching[i]) {
        const Vec2 toward = (walkers[i].position - here).normalized();
        const bool moving = Vec2(rv.x(), rv.y()).dot(toward) > kRobotMovingInto;
        ++(moving ? contacts_[r].robot_moving : contacts_[r].robot_stopped);
        ++(moving ? total_.robot_moving : total_.robot_stopped);
      }
      touching[i] = now_[i];
    }
  }
}

}  // namespace tmprl::sim::detail
