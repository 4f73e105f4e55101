// sim::World's lidar: a scan is the exact planar caster over Bullet's own collision objects at
// their current poses, cut by the scan plane (and the walkers where the pedestrian model has
// them); Bullet's rayTest is the slow reference it is checked and benchmarked against.
#include <cmath>

#include "bullet_world.hpp"
#include "fleet.hpp"
#include "people_bridge.hpp"
#include "tmprl/seeds.hpp"
#include "world_caster.hpp"

namespace tmprl::sim {

using world::cross;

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

// The other robots of a fleet are bodies like any other: their cylinders cut the plane.
void World::buildScene(int sensing, const Vec2& origin) {
  PlanarScene& scene = casters_[sensing]->scene;
  scene.clear();
  const LidarSpec& lidar = spec_.robotModel(sensing).lidar;
  const double plane = lidar.height;
  const btCollisionObjectArray& objects = bullet_->world.getCollisionObjectArray();
  const btCollisionObject* robot = fleet_->base(sensing).body();
  const double range = lidar.range_max;
  for (int i = 0; i < objects.size(); ++i) {
    const btCollisionObject* obj = objects[i];
    if (obj == robot || obj->getUserIndex() == detail::kPerson) continue;  // walkers: below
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
  for (const auto& w : people_->people().walkers())
    if (w.present() && plane <= w.body.height) scene.circles.push_back({w.position, w.body.radius});
}

void World::takeScan(LidarScan& out, int robot, const Pose2& sensor, Noise noise, std::int64_t skipped) {
  const LidarSpec& lidar = spec_.robotModel(robot).lidar;
  if (config_.lidar_backend == LidarBackend::PlanarCaster) buildScene(robot, sensor.position);
  out.time = time();
  out.pose = sensor;
  lidarAngles(lidar, out.angle_min, out.angle_increment);
  out.range_max = lidar.range_max;
  if (config_.lidar_backend == LidarBackend::PlanarCaster) {
    casters_[robot]->caster.cast(casters_[robot]->scene, sensor, lidar.range_max, out.ranges);
  } else {
    out.ranges.resize(lidar.rays);
    for (int i = 0; i < lidar.rays; ++i)
      out.ranges[i] = static_cast<float>(
          bulletRayRange(robot, sensor.position, sensor.yaw + out.angleOf(i), lidar.range_max));
  }
  if (noise == Noise::Off) return;
  LidarNoise& n = lidar_noise_[robot];
  n.scans += static_cast<std::uint64_t>(skipped);
  Rng rng = seeds::lidarScan(n.seed, n.scans++);
  addRangeNoise(lidar, rng, out.ranges);
}

LidarScan World::scanNow() {
  return scanNow(0);
}

LidarScan World::scanNow(int robot) {
  LidarScan s;
  takeScan(s, robot, robotPose(robot), config_.lidar_noise ? Noise::On : Noise::Off);
  return s;
}

LidarScan World::scanFrom(const Pose2& sensor) {
  LidarScan s;
  takeScan(s, 0, sensor, Noise::Off);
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
  return bulletRayRange(0, from, angle, range_max);
}

double World::bulletRayRange(int robot, const Vec2& from, double angle, double range_max) const {
  const double z = spec_.robotModel(robot).lidar.height;
  const btVector3 a(from.x(), from.y(), z);
  const btVector3 b(from.x() + range_max * std::cos(angle), from.y() + range_max * std::sin(angle), z);
  RayIgnoring cb(a, b, fleet_->base(robot).body());
  bullet_->world.rayTest(a, b, cb);
  return cb.hasHit() ? cb.m_closestHitFraction * range_max : range_max;
}

}  // namespace tmprl::sim
