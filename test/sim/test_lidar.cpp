#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planar_caster.hpp"
#include "support/test_helpers.hpp"
#include "tmprl/seeds.hpp"
#include "tmprl/sim/lidar.hpp"
#include "tmprl/sim/world.hpp"

using tmprl::Rng;
using namespace tmprl::sim;
using namespace tmprl::world;

namespace {

WorldConfig noiseless() {
  WorldConfig c;
  c.lidar_noise = false;
  return c;
}

// Brute-force reference built from the spec, not from Bullet: every ray against every edge of
// every wall and closed-door box.
std::vector<PlanarScene::Segment> specBoxEdges(const WorldSpec& w, bool doors_closed) {
  std::vector<PlanarScene::Segment> edges;
  auto box = [&](const Vec2& c, const Vec2& u, double hl, double hw) {
    const Vec2 n(-u.y(), u.x());
    const Vec2 k[4] = {c - hl * u - hw * n, c + hl * u - hw * n, c + hl * u + hw * n, c - hl * u + hw * n};
    for (int i = 0; i < 4; ++i) edges.push_back({k[i], k[(i + 1) % 4]});
  };
  for (const auto& wall : w.walls) box(wall.center(), wall.axis(), wall.halfLength(), wall.halfWidth());
  if (doors_closed)
    for (const auto& door : w.doors) box(door.center, door.axis(), 0.5 * door.width, 0.5 * door.thickness);
  return edges;
}

// Debian's Bullet is single precision, so the box corners the caster reads back from Bullet are
// exact only to float resolution (~2e-6 m at 30 m). Along a grazing ray that error grows by
// 1 / sin(incidence), so rays are compared by their error across the surface they hit:
// |range - reference| * |sin(incidence)| on the reference's edge.
void expectSameHit(const std::vector<PlanarScene::Segment>& edges, const Vec2& o, double angle, double got,
                   double range_max, const std::string& what) {
  const Vec2 d(std::cos(angle), std::sin(angle));
  double best = range_max;
  const PlanarScene::Segment* hit = nullptr;
  for (const auto& e : edges) {
    const Vec2 ab = e.b - e.a;
    const double den = cross(d, ab);
    if (std::abs(den) < 1e-15) continue;
    const double t = cross(e.a - o, ab) / den;
    const double u = cross(e.a - o, d) / den;
    if (t >= 0 && u >= 0 && u <= 1 && t < best) {
      best = t;
      hit = &e;
    }
  }
  if (!hit) {
    ASSERT_EQ(got, static_cast<float>(range_max)) << what;
    return;
  }
  const double sin_incidence = std::abs(cross(d, (hit->b - hit->a).normalized()));
  ASSERT_LT(std::abs(got - best) * sin_incidence, 1e-5)
      << what << ": range " << got << ", reference " << best;
}

double clearance(const WorldSpec& w, const Vec2& p) {
  double c = 1e9;
  for (const auto& wall : w.walls)
    c = std::min(c, distanceToRect(p, wall.center(), wall.axis(), wall.halfLength(), wall.halfWidth()));
  return c;
}

std::vector<Pose2> randomFreePoses(const WorldSpec& w, int n, std::uint64_t seed, double min_clearance) {
  Rng rng(seed);
  auto [lo, hi] = w.bounds();
  std::vector<Pose2> poses;
  while (static_cast<int>(poses.size()) < n) {
    const Vec2 p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
    if (w.regionAt(p) >= 0 && clearance(w, p) >= min_clearance) poses.push_back({p, rng.uniform(-kPi, kPi)});
  }
  return poses;
}

}  // namespace

TEST(Lidar, RangesMatchAnalyticWallDistances) {
  World world(tmprl::test::twoRooms(), 1, noiseless());
  const Vec2 o(2.0, 3.0);
  const LidarScan scan = world.scanFrom({o, 0.0});
  ASSERT_EQ(scan.ranges.size(), 360u);
  // The west room's inner faces: x = 0.05 and 4.95 (4.975 on the closed door, y in
  // [2.55, 3.45] between the walls' extended ends), y = 0.05 and 5.95.
  for (int i = 0; i < 360; ++i) {
    const double a = scan.angleOf(i);
    const double c = std::cos(a), s = std::sin(a);
    double t = 1e9;
    if (c > 1e-12) {
      const double tw = (4.95 - o.x()) / c, yw = o.y() + tw * s;
      t = std::min(t, (yw > 2.55 && yw < 3.45) ? (4.975 - o.x()) / c : tw);
    }
    if (c < -1e-12) t = std::min(t, (0.05 - o.x()) / c);
    if (s > 1e-12) t = std::min(t, (5.95 - o.y()) / s);
    if (s < -1e-12) t = std::min(t, (0.05 - o.y()) / s);
    EXPECT_NEAR(scan.ranges[i], t, 0.01) << "ray " << i;
    EXPECT_NEAR(scan.ranges[i], t, 1e-5) << "ray " << i << " (exact to float precision)";
  }
}

TEST(Lidar, PlanarCasterIsExactAgainstBruteForce) {
  const WorldSpec w = loadWorld(tmprl::test::worldPath("office"));
  World world(w, 1, noiseless());
  const auto edges = specBoxEdges(w, true);
  for (const Pose2& p : randomFreePoses(w, 60, 11, 0.01)) {
    const LidarScan scan = world.scanFrom(p);
    for (int i = 0; i < static_cast<int>(scan.ranges.size()); ++i)
      expectSameHit(edges, p.position, p.yaw + scan.angleOf(i), scan.ranges[i], scan.range_max,
                    "ray " + std::to_string(i));
  }
}

TEST(Lidar, PlanarCasterIsExactOverCompoundWallsNearAndBeyondItsRange) {
  // A 60 m x 40 m hall with 600 small pillars on a 2 m grid: more than 512 wall boxes, so they
  // go into Bullet as compound bodies of 8 m squares, and the lidar skips the squares beyond its
  // 20 m range. Between the pillars rays run far; every one still matches the brute force over
  // every box.
  std::string text =
      "walls:\n  - [0, 0, 60, 0]\n  - [60, 0, 60, 40]\n  - [60, 40, 0, 40]\n  - [0, 40, 0, 0]\n";
  for (int i = 0; i < 600; ++i) {
    const std::string x = std::to_string(1 + 2 * (i % 30)), y = std::to_string(1 + 2 * (i / 30));
    text += "  - {from: [" + x + ", " + y + "], to: [" + x + ", " + y + "], thickness: 0.04}\n";
  }
  text += "regions:\n  - {name: hall, rect: [0, 0, 60, 40]}\nstart: {pose: [2, 2, 0]}\n";
  const WorldSpec w = parseWorld(text, "hall.yaml", ".");
  ASSERT_GT(w.walls.size(), 512u);
  World world(w, 1, noiseless());
  const auto edges = specBoxEdges(w, false);
  for (const Pose2& p : randomFreePoses(w, 30, 12, 0.05)) {
    const LidarScan scan = world.scanFrom(p);
    for (int i = 0; i < static_cast<int>(scan.ranges.size()); ++i)
      expectSameHit(edges, p.position, p.yaw + scan.angleOf(i), scan.ranges[i], scan.range_max,
                    "ray " + std::to_string(i));
  }
}

TEST(Lidar, PartialFieldOfView) {
  WorldSpec w = loadWorld(tmprl::test::worldPath("office"));
  w.robot.lidar.fov = degToRad(270);
  w.robot.lidar.rays = 271;
  World world(w, 1, noiseless());
  const auto edges = specBoxEdges(w, true);
  for (const Pose2& p : randomFreePoses(w, 30, 12, 0.01)) {
    const LidarScan scan = world.scanFrom(p);
    EXPECT_NEAR(scan.angle_min, -degToRad(135), 1e-12);
    EXPECT_NEAR(scan.angleOf(270), degToRad(135), 1e-12);
    for (int i = 0; i < 271; ++i)
      expectSameHit(edges, p.position, p.yaw + scan.angleOf(i), scan.ranges[i], scan.range_max,
                    "ray " + std::to_string(i));
  }
}

// Bullet's rayTest against convex shapes (a subsimplex convex cast) is itself accurate only to
// about a centimetre across the surface, which grows along grazing rays. So the cross-check is
// statistical: nearly every ray agrees within 1 cm, and the typical ray within millimetres.
TEST(Lidar, AgreesWithBulletRayTest) {
  const WorldSpec w = loadWorld(tmprl::test::worldPath("office"));
  World world(w, 1, noiseless());
  std::vector<double> diffs;
  for (const Pose2& p : randomFreePoses(w, 40, 13, w.robot.footprint_radius)) {
    const LidarScan scan = world.scanFrom(p);
    for (int i = 0; i < static_cast<int>(scan.ranges.size()); ++i)
      diffs.push_back(std::abs(world.bulletRayRange(p.position, p.yaw + scan.angleOf(i), scan.range_max) -
                               scan.ranges[i]));
  }
  std::sort(diffs.begin(), diffs.end());
  const double within_1cm =
      static_cast<double>(std::lower_bound(diffs.begin(), diffs.end(), 0.01) - diffs.begin()) / diffs.size();
  EXPECT_GT(within_1cm, 0.97);
  EXPECT_LT(diffs[diffs.size() / 2], 0.005);
}

TEST(Lidar, SeesDoorsInTheirCurrentState) {
  World world(tmprl::test::twoRooms(), 1, noiseless());
  EXPECT_NEAR(world.scanFrom({{2, 3}, 0}).ranges[0], 2.975, 1e-5);  // the closed door
  world.requestOpen(0);
  world.stepFor(60.0);
  ASSERT_TRUE(world.doorOpen(0));
  EXPECT_NEAR(world.scanFrom({{2, 3}, 0}).ranges[0], 7.95, 1e-5);  // through it, to the east wall
}

TEST(Lidar, SeesObstaclesAddedAtRunTime) {
  World world(tmprl::test::twoRooms(), 1, noiseless());
  ObstacleSpec bin;
  bin.name = "bin";
  bin.shape = ObstacleSpec::Shape::Cylinder;
  bin.pose.position = Vec2(3.5, 3.0);
  bin.radius = 0.3;
  const int h = world.addObstacle(bin);
  EXPECT_NEAR(world.scanFrom({{2, 3}, 0}).ranges[0], 1.2, 1e-5);
  EXPECT_NEAR(world.bulletRayRange({2, 3}, 0.0, 20.0), 1.2, 0.01);
  world.removeObstacle(h);
  EXPECT_NEAR(world.scanFrom({{2, 3}, 0}).ranges[0], 2.975, 1e-5);
}

TEST(Lidar, NoiseHasTheModelsStandardDeviation) {
  World exact(tmprl::test::twoRooms(), 1, noiseless());
  World noisy(tmprl::test::twoRooms(), 1, {});
  const LidarScan truth = exact.scanNow();
  double s = 0, s2 = 0;
  int n = 0;
  for (int k = 0; k < 50; ++k) {
    const LidarScan scan = noisy.scanNow();
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      const double e = scan.ranges[i] - truth.ranges[i];
      s += e;
      s2 += e * e;
      ++n;
    }
  }
  EXPECT_NEAR(s / n, 0.0, 0.001);
  EXPECT_NEAR(std::sqrt(s2 / n), noisy.spec().robot.lidar.noise_stddev, 0.0005);
}

// Scan n's noise is drawn from a stream of its own, seeds::lidarScan(lidar seed, n), numbered
// from the world's seeding: so a scan that quiet time skips costs nothing (docs/simulation.md).
TEST(Lidar, EachScanHasTheNoiseOfItsOwnNumber) {
  World exact(tmprl::test::twoRooms(), 1, noiseless());
  World noisy(tmprl::test::twoRooms(), 1, {});
  const LidarScan truth = exact.scanNow();
  std::vector<std::vector<float>> got;
  for (std::uint64_t n = 0; n < 4; ++n) {
    std::vector<float> want = truth.ranges;
    Rng rng = tmprl::seeds::lidarScan(tmprl::seeds::lidar(1), n);
    tmprl::sim::addRangeNoise(noisy.spec().robot.lidar, rng, want);
    got.push_back(noisy.scanNow().ranges);
    EXPECT_EQ(got.back(), want) << "scan " << n;
  }
  EXPECT_NE(got[0], got[1]) << "two scans drew the same noise";
  noisy.reset(1);
  EXPECT_EQ(noisy.scanNow().ranges, got[0]) << "reset(seed) numbers the scans from 0 again";
}

TEST(Lidar, ScansAtItsRateWhileStepping) {
  World world(tmprl::test::twoRooms(), 1, {});
  world.stepFor(1.0);
  EXPECT_EQ(world.scanCount(), 10);  // 10 Hz
  EXPECT_NEAR(world.scan().time, 1.0, 1e-9);
}
