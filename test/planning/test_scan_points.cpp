// Scan returns asked for by area: never one missing, bit for bit the points of the full list,
// and a controller that asks by area decides exactly as with every return.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "tmprl/planning/pure_pursuit.hpp"
#include "tmprl/planning/scan_points.hpp"
#include "tmprl/rng.hpp"

using namespace tmprl::planning;
using tmprl::world::LidarScan;

namespace {

bool sameBits(const Vec2& a, const Vec2& b) {
  return std::memcmp(a.data(), b.data(), 2 * sizeof(double)) == 0;
}

// A scan with some rays seeing nothing, returns from 5 cm to 20 m, at a random pose.
LidarScan randomScan(tmprl::Rng& rng) {
  LidarScan s;
  s.pose = {{rng.uniform(-5, 5), rng.uniform(-5, 5)}, rng.uniform(-3.2, 3.2)};
  s.angle_min = -tmprl::world::kPi;
  s.angle_increment = 2 * tmprl::world::kPi / 360;
  s.range_max = 20.0;
  for (int i = 0; i < 360; ++i)
    s.ranges.push_back(rng.below(10) == 0 ? 20.0f : static_cast<float>(rng.uniform(0.05, 19.9)));
  return s;
}

std::vector<Vec2> allReturns(const LidarScan& s) {
  std::vector<Vec2> all;
  for (int i = 0; i < static_cast<int>(s.ranges.size()); ++i)
    if (s.ranges[i] < s.range_max) all.push_back(s.point(i));
  return all;
}

}  // namespace

TEST(ScanPoints, WithinGivesEveryReturnInReachBitForBitAndInRayOrder) {
  tmprl::Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const LidarScan scan = randomScan(rng);
    const std::vector<Vec2> all = allReturns(scan);
    LazyScanPoints lazy;
    lazy.reset(scan);
    for (int query = 0; query < 5; ++query) {
      const Vec2 centre = scan.pose.position + Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1));
      const double radius = rng.uniform(0.1, 6.0);
      const std::vector<Vec2> got = lazy.within(centre, radius);
      // In ray order: a subsequence of the full list, each point to the bit.
      std::size_t k = 0;
      for (const Vec2& q : got) {
        while (k < all.size() && !sameBits(all[k], q)) ++k;
        ASSERT_LT(k, all.size()) << "a point not in the full list, or out of order";
        EXPECT_LE((q - centre).norm(), radius + 1e-6) << "beyond the radius";
        ++k;
      }
      // None missing.
      for (const Vec2& q : all) {
        if ((q - centre).norm() > radius) continue;
        EXPECT_TRUE(std::any_of(got.begin(), got.end(), [&](const Vec2& g) { return sameBits(g, q); }));
      }
    }
  }
}

// Asked for the returns ahead, from the scan's own pose or any other, the lazy points leave out
// none that lies ahead ((q - c) . heading > 0), and from the scan's pose they leave out the rays
// clearly behind before computing them.
TEST(ScanPoints, WithinAheadLeavesOutNoReturnAhead) {
  tmprl::Rng rng(12);
  std::size_t asked_from_scan = 0, left_out = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const LidarScan scan = randomScan(rng);
    LazyScanPoints lazy;
    lazy.reset(scan);
    for (int query = 0; query < 4; ++query) {
      const bool own = query % 2 == 0;
      const tmprl::world::Pose2 at =
          own ? scan.pose
              : tmprl::world::Pose2{scan.pose.position + Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1)),
                                    rng.uniform(-3.2, 3.2)};
      const double radius = rng.uniform(0.1, 6.0);
      const std::vector<Vec2> every = lazy.within(at.position, radius);
      const std::vector<Vec2> ahead = lazy.withinAhead(at.position, radius, at.yaw);
      for (const Vec2& q : every) {
        if ((q - at.position).dot(at.heading()) <= 0.0) continue;
        EXPECT_TRUE(std::any_of(ahead.begin(), ahead.end(), [&](const Vec2& g) { return sameBits(g, q); }))
            << "a return ahead was left out";
      }
      if (own) {
        ++asked_from_scan;
        left_out += every.size() - ahead.size();
      }
    }
  }
  EXPECT_GT(left_out, asked_from_scan) << "from the scan's own pose, returns behind are left out";
}

TEST(ScanPoints, PurePursuitAskingByAreaDecidesAsWithEveryReturn) {
  tmprl::Rng rng(5);
  int blocked = 0, changed = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    LidarScan scan = randomScan(rng);
    scan.pose = {{0, 0}, 0.0};
    // Walls a few metres off, and now and then a return near the path: stops and slow-downs.
    for (auto& r : scan.ranges)
      r = static_cast<float>(rng.below(40) == 0 ? rng.uniform(0.2, 3.0) : rng.uniform(2.5, 20.5));
    const std::vector<Vec2> all = allReturns(scan);
    std::vector<Vec2> path{{0, 0}};
    for (int k = 0; k < 6; ++k)
      path.push_back(path.back() + Vec2(rng.uniform(0.2, 1.5), rng.uniform(-0.6, 0.6)));
    const Pose2 pose{{rng.uniform(-0.2, 0.4), rng.uniform(-0.2, 0.2)}, rng.uniform(-0.3, 0.3)};
    const Twist twist{rng.uniform(0.0, 1.0), rng.uniform(-0.5, 0.5)};
    PurePursuit full, by_area, blind;
    full.setPath(path, std::nullopt);
    by_area.setPath(path, std::nullopt);
    blind.setPath(path, std::nullopt);
    LazyScanPoints lazy;
    lazy.reset(scan);
    for (int tick = 0; tick < 2; ++tick) {  // started_ changes on the first tick
      const PursuitOutput a = full.compute(pose, twist, all);
      const PursuitOutput b = by_area.computeFromScan(pose, twist, lazy);
      ASSERT_EQ(a.state, b.state);
      ASSERT_EQ(std::memcmp(&a.command, &b.command, sizeof a.command), 0);
      ASSERT_EQ(std::memcmp(&a.free_distance, &b.free_distance, sizeof(double)), 0);
      blocked += a.state == PursuitState::Blocked;
      changed +=
          a.state == PursuitState::Following && a.command.v != blind.compute(pose, twist, {}).command.v;
    }
  }
  EXPECT_GT(blocked, 20);  // the comparison saw stops
  EXPECT_GT(changed, 20);  // and returns that slowed the robot without stopping it
}
