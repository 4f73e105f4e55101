#include "bullet_world.hpp"

#include <cmath>

namespace tmprl::sim::detail {
namespace {

// Worlds with more wall boxes than this put them into Bullet as one compound body per square.
constexpr std::size_t kCompoundWalls = 512;
constexpr double kWallTile = 8.0;  // metres, the side of a compound's square

// Box margins are kept small: Bullet rounds a box's edges by its margin, and a door is only a
// few centimetres thick.
double boxMargin(const btVector3& half) {
  return std::min(0.005, 0.2 * std::min({half.x(), half.y(), half.z()}));
}

}  // namespace

btTransform planarTransform(const Vec2& p, double yaw, double z) {
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(p.x(), p.y(), z));
  t.setRotation(btQuaternion(btVector3(0, 0, 1), yaw));
  return t;
}

// The world removes its objects before they are destroyed.
BulletWorld::~BulletWorld() {
  for (int i = world.getNumConstraints() - 1; i >= 0; --i) world.removeConstraint(world.getConstraint(i));
  for (int i = world.getNumCollisionObjects() - 1; i >= 0; --i)
    world.removeCollisionObject(world.getCollisionObjectArray()[i]);
}

// Quiet time. With the robot still and touching nothing, a btDiscreteDynamicsWorld step integrates
// zero velocities (which, the robot's transform having stood still through the last step, leaves
// it to the bit), finds no contact and solves nothing. What it still changes is in the
// btDbvtBroadphase (Bullet 3.24, btDbvtBroadphase::collide and setAabb):
//  - the robot's box is set each step, unchanged: m_updates_call goes up by one and is halved
//    (an integer) in collide, as m_updates_done is; with m_updates_done at 0, m_updates_call
//    stands still at 0 (0 -> 1 -> 0) or at 1 (1 -> 2 -> 1), and m_updates_ratio at 0;
//  - collide optimises the dynamic tree by one pass: with the robot its only leaf, the leaf is
//    taken out and put back (the same tree) and the tree's path counter m_opath goes up by one;
//    the fixed tree is optimised only while m_fixedleft > 0;
//  - m_stageCurrent alternates between the two stages, and the robot's proxy is listed in the
//    stage before it: after an even number of steps both are where they were;
//  - m_pid goes up by one; the pair clean-up, and its counter m_cid, run only if m_needcleanup.
// So a resting step is a fixed point of everything but m_opath, m_pid and the stage's parity,
// which skipRestingSteps advances. The tests QuietTime.* compare skipped and stepped worlds bit
// for bit, and cli.quiet_jumps_change_no_outcome an experiment's files with quiet_jumps on and off.
bool BulletWorld::atRest() const {
  const btDbvtBroadphase& bp = broadphase;
  return world.getNumConstraints() == 0 && bp.m_sets[0].m_leaves == 1 && bp.m_fixedleft == 0 &&
         !bp.m_needcleanup && !bp.m_deferedcollide && bp.m_updates_call <= 1 && bp.m_updates_done == 0 &&
         bp.m_updates_ratio == 0 && bp.m_dupdates == 0;
}

void BulletWorld::skipRestingSteps(std::int64_t n) {
  broadphase.m_sets[0].m_opath += static_cast<decltype(broadphase.m_sets[0].m_opath)>(n);
  broadphase.m_pid += static_cast<decltype(broadphase.m_pid)>(n);
}

btRigidBody* BulletWorld::addStatic(std::unique_ptr<btCollisionShape> shape, const btTransform& t, int kind,
                                    int index) {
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
  // was 40% of the step. A door that moves updates its own box.
  body->setActivationState(ISLAND_SLEEPING);
  shapes.push_back(std::move(shape));
  statics.push_back(std::move(body));
  return statics.back().get();
}

std::unique_ptr<btCollisionShape> BulletWorld::box(double hx, double hy, double hz) {
  const btVector3 half(hx, hy, hz);
  auto shape = std::make_unique<btBoxShape>(half);
  shape->setMargin(boxMargin(half));  // keeps the extents, shrinks the implicit box
  return shape;
}

std::unique_ptr<btCollisionShape> BulletWorld::obstacle(const ObstacleSpec& o, double height) {
  if (o.shape == ObstacleSpec::Shape::Box) return box(0.5 * o.size.x(), 0.5 * o.size.y(), 0.5 * height);
  auto shape = std::make_unique<btCylinderShapeZ>(btVector3(o.radius, o.radius, 0.5 * height));
  shape->setMargin(std::min(0.005, 0.2 * o.radius));
  return shape;
}

void BulletWorld::addStaticGeometry(const world::WorldSpec& spec) {
  const double h = spec.wall_height;
  // Bullet walks every collision object each step (activation, kinematic state, bounding
  // boxes), and so does the lidar's scene, so a whole floor's thousand wall boxes cost more than
  // the robot's contacts. Above kCompoundWalls the walls are grouped by the kWallTile square
  // their centre falls in, one compound body per square: Bullet pairs the robot with the few
  // squares it overlaps, and the lidar skips squares beyond its range. Smaller worlds (the
  // office, 3NE) keep one body per box, as their recorded results were made with.
  if (spec.walls.size() <= kCompoundWalls) {
    for (std::size_t i = 0; i < spec.walls.size(); ++i) {
      const auto& w = spec.walls[i];
      const Vec2 u = w.axis();
      addStatic(box(w.halfLength(), w.halfWidth(), 0.5 * h),
                planarTransform(w.center(), std::atan2(u.y(), u.x()), 0.5 * h), kWall, static_cast<int>(i));
    }
  } else {
    std::map<std::pair<long, long>, std::unique_ptr<btCompoundShape>> tiles;
    for (const auto& w : spec.walls) {
      const Vec2 u = w.axis(), c = w.center();
      auto& tile =
          tiles[{std::lround(std::floor(c.x() / kWallTile)), std::lround(std::floor(c.y() / kWallTile))}];
      if (!tile) tile = std::make_unique<btCompoundShape>(true);
      auto b = box(w.halfLength(), w.halfWidth(), 0.5 * h);
      tile->addChildShape(planarTransform(c, std::atan2(u.y(), u.x()), 0.5 * h), b.get());
      shapes.push_back(std::move(b));
    }
    btTransform identity;
    identity.setIdentity();
    for (auto& [key, tile] : tiles) addStatic(std::move(tile), identity, kWall, -1);
  }
  for (std::size_t i = 0; i < spec.obstacles.size(); ++i) {
    const auto& o = spec.obstacles[i];
    addStatic(obstacle(o, h), planarTransform(o.pose.position, o.pose.yaw, 0.5 * h), kObstacle,
              static_cast<int>(i));
  }
}

}  // namespace tmprl::sim::detail
