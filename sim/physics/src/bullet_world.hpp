#pragma once
// The one owner of a sim::World's Bullet objects (private to tmprl::sim): the dynamics world and
// every shape and body in it, in build order, torn down in reverse. The world's parts (the
// robot's base, the door leaves, the people bridge) hold pointers into it and the logic that
// moves them; they never own a Bullet object.

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <vector>

#include "tmprl/world/world_spec.hpp"

namespace tmprl::sim::detail {

using world::ObstacleSpec;
using world::Vec2;

/// What a collision object is, kept in its user index; its number in user index 2.
enum ObjectKind : int { kWall = 1, kDoor = 2, kObstacle = 3, kRobot = 4, kRuntimeObstacle = 5, kPerson = 6 };

/// A transform in the plane: position, yaw about z, and height z.
btTransform planarTransform(const Vec2& p, double yaw, double z);

struct BulletWorld {
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> statics;
  std::vector<btRigidBody*> doors;                                  // by door index
  std::vector<std::unique_ptr<btDefaultMotionState>> robot_states;  // by robot
  std::vector<std::unique_ptr<btRigidBody>> robots;                 // by robot
  std::map<int, std::unique_ptr<btRigidBody>> runtime;              // added at run time, by handle
  std::vector<std::unique_ptr<btCollisionObject>> people;           // by walker; in the world while present
  std::vector<char> person_in_world;

  BulletWorld() = default;
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;
  ~BulletWorld();

  /// A static body (asleep: see the definition), kind and index in its user indices.
  btRigidBody* addStatic(std::unique_ptr<btCollisionShape> shape, const btTransform& t, int kind, int index);
  /// The walls (one body per box, or compound bodies by square on a large floor) and obstacles.
  void addStaticGeometry(const world::WorldSpec& spec);
  /// Whether a step of Bullet would now change nothing but its counters, given one robot that
  /// stands still touching nothing: no constraint, one dynamic proxy (the robot's), and the broadphase's
  /// bookkeeping at its fixed point (docs/simulation.md, "Quiet time").
  bool atRest() const;
  /// What `n` such steps (an even number) do: the broadphase's counters move on, nothing else.
  void skipRestingSteps(std::int64_t n);
  /// A box with the given half extents and a margin small enough for a door's thickness.
  static std::unique_ptr<btCollisionShape> box(double hx, double hy, double hz);
  /// An obstacle's shape: a box or an upright cylinder of the given height.
  static std::unique_ptr<btCollisionShape> obstacle(const ObstacleSpec& o, double height);
};

/// Calls fn(other, closest) for each contact manifold of `body` in the dispatcher's order: the
/// other body and the closest distance of its contact points (+inf with none; negative when
/// penetrating).
template <class Fn>
void forEachContact(btCollisionDispatcher& dispatcher, const btCollisionObject* body, Fn fn) {
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* man = dispatcher.getManifoldByIndexInternal(m);
    const btCollisionObject* other = man->getBody0() == body   ? man->getBody1()
                                     : man->getBody1() == body ? man->getBody0()
                                                               : nullptr;
    if (!other) continue;
    double closest = std::numeric_limits<double>::infinity();
    for (int p = 0; p < man->getNumContacts(); ++p)
      closest = std::min<double>(closest, man->getContactPoint(p).getDistance());
    fn(other, closest);
  }
}

}  // namespace tmprl::sim::detail
