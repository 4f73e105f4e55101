// The lidar on a real floor (BWI 3NE), against ray marching through the map's own grid.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "reference/grid_ray.hpp"
#include "support/test_helpers.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/ros_map.hpp"

using namespace tmprl::sim;
using namespace tmprl::world;
namespace fs = std::filesystem;

TEST(RealMap, LidarAgreesWithRayMarchingThroughTheGridWithinOneCell) {
  const WorldSpec spec = loadWorld(tmprl::test::worldPath("bwi-3ne"));
  const OccupancyMap m =
      loadOccupancyMap(fs::path(TMPRL_SOURCE_DATA_DIR) / "worlds" / "maps" / "bwi-3ne" / "3ne.yaml");
  World world(spec, 1);
  // 3ne.pgm has its doorways free, so the doors are opened first.
  world.stepFor(world.requestAllOpen() - world.time() + world.dt());
  for (const Pose2& at :
       {Pose2{Vec2(2.0, 15.3), 0.3}, Pose2{Vec2(-5.5, 11.5), 0.0}, Pose2{Vec2(23.5, 11.7), 1.0}}) {
    const LidarScan scan = world.scanFrom(at);
    int agree = 0;
    for (int i = 0; i < static_cast<int>(scan.ranges.size()); ++i) {
      const double march =
          tmprl::reference::marchRay(m, at.position, at.yaw + scan.angleOf(i), scan.range_max);
      if (std::abs(march - scan.ranges[i]) <= m.resolution)
        ++agree;
      else {
        const double a = at.yaw + scan.angleOf(i);
        const Vec2 hit = at.position + scan.ranges[i] * Vec2(std::cos(a), std::sin(a));
        int c, r;
        m.cellOf(hit, c, r);
        std::string around;
        for (int y = r - 2; y <= r + 2; ++y, around += "|")
          for (int x = c - 2; x <= c + 2; ++x) around += m.blocked(x, y) ? '#' : '.';
        ADD_FAILURE() << "ray " << i << ": lidar " << scan.ranges[i] << ", march " << march << " bullet "
                      << world.bulletRayRange(at.position, a, 20) << " hit " << hit.transpose() << " "
                      << around;
      }
    }
    EXPECT_EQ(agree, static_cast<int>(scan.ranges.size())) << "at " << at.position.transpose();
  }
}
