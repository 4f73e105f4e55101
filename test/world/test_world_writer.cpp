// The world writer (tmprl import-ros writes its worlds with it): a world written out and read
// back is the same world, part by part: walls, regions, doors with their approach poses and
// open times by the hour, landmarks, the start, obstacles, people and crowds.
#include <gtest/gtest.h>

#include "support/test_helpers.hpp"
#include "tmprl/world/world_loader.hpp"
#include "tmprl/world/world_writer.hpp"

using namespace tmprl::world;

namespace {

void expectPose(const Pose2& a, const Pose2& b, const std::string& what) {
  EXPECT_NEAR(a.position.x(), b.position.x(), 1e-12) << what;
  EXPECT_NEAR(a.position.y(), b.position.y(), 1e-12) << what;
  EXPECT_NEAR(std::remainder(a.yaw - b.yaw, 2 * M_PI), 0.0, 1e-12) << what;
}

void expectOpenTime(const OpenTimeSpec& a, const OpenTimeSpec& b, const std::string& what) {
  EXPECT_EQ(a.never, b.never) << what;
  if (!a.never) {
    EXPECT_EQ(a.mean, b.mean) << what;
    EXPECT_EQ(a.stddev, b.stddev) << what;
  }
}

void expectWindows(const std::vector<TimeWindow>& a, const std::vector<TimeWindow>& b,
                   const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].from, b[i].from) << what;
    EXPECT_EQ(a[i].to, b[i].to) << what;
  }
}

void expectSameWorld(const WorldSpec& a, const WorldSpec& b) {
  ASSERT_EQ(a.walls.size(), b.walls.size());
  for (std::size_t i = 0; i < a.walls.size(); ++i) {
    EXPECT_EQ(a.walls[i].from, b.walls[i].from) << "wall " << i;
    EXPECT_EQ(a.walls[i].to, b.walls[i].to) << "wall " << i;
    EXPECT_EQ(a.walls[i].thickness, b.walls[i].thickness) << "wall " << i;
  }
  ASSERT_EQ(a.regions.size(), b.regions.size());
  for (std::size_t i = 0; i < a.regions.size(); ++i) {
    EXPECT_EQ(a.regions[i].name, b.regions[i].name);
    EXPECT_EQ(a.regions[i].kind, b.regions[i].kind);
    EXPECT_EQ(a.regions[i].polygon, b.regions[i].polygon) << a.regions[i].name;
  }
  ASSERT_EQ(a.doors.size(), b.doors.size());
  for (std::size_t i = 0; i < a.doors.size(); ++i) {
    const DoorSpec &x = a.doors[i], &y = b.doors[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.center, y.center) << x.name;
    EXPECT_NEAR(std::remainder(x.yaw - y.yaw, M_PI), 0.0, 1e-12) << x.name;
    EXPECT_EQ(x.width, y.width) << x.name;
    EXPECT_EQ(x.thickness, y.thickness) << x.name;
    EXPECT_EQ(x.regions, y.regions) << x.name;
    for (int k = 0; k < 2; ++k)
      expectPose(x.approach[k], y.approach[k], x.name + " approach " + std::to_string(k));
    expectOpenTime(x.open_time, y.open_time, x.name);
    EXPECT_EQ(x.model, y.model) << x.name;
    if (x.model == DoorModel::Hinge) {
      EXPECT_EQ(x.swing.hinge_end, y.swing.hinge_end) << x.name;
      EXPECT_EQ(x.swing.side, y.swing.side) << x.name;
      EXPECT_EQ(x.swing.toward, y.swing.toward) << x.name;
      EXPECT_NEAR(x.swing.open_angle, y.swing.open_angle, 1e-9) << x.name;
      EXPECT_EQ(x.swing.swing_time, y.swing.swing_time) << x.name;
      EXPECT_EQ(x.swing.max_torque, y.swing.max_torque) << x.name;
      EXPECT_EQ(x.swing.mass, y.swing.mass) << x.name;
      EXPECT_EQ(x.swing.closes_after, y.swing.closes_after) << x.name;
    }
    ASSERT_EQ(x.open_windows.size(), y.open_windows.size()) << x.name;
    for (std::size_t w = 0; w < x.open_windows.size(); ++w) {
      expectWindows({x.open_windows[w].window}, {y.open_windows[w].window}, x.name);
      expectOpenTime(x.open_windows[w].open_time, y.open_windows[w].open_time, x.name);
    }
  }
  ASSERT_EQ(a.landmarks.size(), b.landmarks.size());
  for (std::size_t i = 0; i < a.landmarks.size(); ++i) {
    EXPECT_EQ(a.landmarks[i].name, b.landmarks[i].name);
    expectPose(a.landmarks[i].pose, b.landmarks[i].pose, a.landmarks[i].name);
  }
  expectPose(a.start, b.start, "start");
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    const ObstacleSpec &x = a.obstacles[i], &y = b.obstacles[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.shape, y.shape) << x.name;
    expectPose(x.pose, y.pose, x.name);
    if (x.shape == ObstacleSpec::Shape::Box) {
      EXPECT_EQ(x.size, y.size) << x.name;
    }
    if (x.shape == ObstacleSpec::Shape::Cylinder) {
      EXPECT_EQ(x.radius, y.radius) << x.name;
    }
  }
  ASSERT_EQ(a.people.size(), b.people.size());
  for (std::size_t i = 0; i < a.people.size(); ++i) {
    EXPECT_EQ(a.people[i].name, b.people[i].name);
    EXPECT_EQ(a.people[i].route, b.people[i].route);
    EXPECT_EQ(a.people[i].speed, b.people[i].speed);
    EXPECT_EQ(a.people[i].loop, b.people[i].loop);
    expectWindows(a.people[i].active, b.people[i].active, a.people[i].name);
    EXPECT_EQ(a.people[i].body.radius, b.people[i].body.radius);
  }
  ASSERT_EQ(a.crowds.size(), b.crowds.size());
  for (std::size_t i = 0; i < a.crowds.size(); ++i) {
    const CrowdSpec &x = a.crowds[i], &y = b.crowds[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.count, y.count);
    EXPECT_EQ(x.regions, y.regions);
    EXPECT_EQ(x.speed_min, y.speed_min);
    EXPECT_EQ(x.speed_max, y.speed_max);
    EXPECT_EQ(x.max_pause, y.max_pause);
    expectWindows(x.active, y.active, x.name);
  }
}

WorldSpec roundTrip(const WorldSpec& w) {
  const std::string robot = std::string(TMPRL_SOURCE_DATA_DIR) + "/models/segbot.yaml";
  return parseWorld(worldToYaml(w, robot, "written by the round-trip test"), "round-trip.yaml",
                    std::string(TMPRL_SOURCE_DATA_DIR) + "/worlds");
}

}  // namespace

TEST(WorldWriter, TheDayWorldReadsBackTheSame) {
  const WorldSpec w = loadWorld(tmprl::test::worldPath("office-day"));
  ASSERT_FALSE(w.crowds.empty());
  ASSERT_TRUE(
      std::any_of(w.doors.begin(), w.doors.end(), [](const DoorSpec& d) { return !d.open_windows.empty(); }));
  expectSameWorld(w, roundTrip(w));
}

TEST(WorldWriter, HingedLeavesAndVanishingDoorsReadBackTheSame) {
  std::string text = tmprl::test::kTwoRooms;
  const std::string old = "    open_time: {mean: 2, stddev: 0.5}\n";
  text.replace(text.find(old), old.size(),
               "    open_time: {mean: 2, stddev: 0.5}\n    hinge: end\n    swings_into: west\n"
               "    open_angle: 100\n    swing_time: 2.5\n    max_torque: 40\n    leaf_mass: 12\n"
               "    closes_after: 6\n");
  const WorldSpec hinged = parseWorld(text, "two_rooms.yaml", ".");
  ASSERT_EQ(hinged.doors[0].model, DoorModel::Hinge);
  EXPECT_EQ(hinged.doors[0].swing.hinge_end, 1);
  EXPECT_EQ(hinged.regions[hinged.doors[0].regions[hinged.doors[0].swing.side]].name, "west");
  expectSameWorld(hinged, roundTrip(hinged));
  const WorldSpec vanishing = tmprl::test::twoRooms("door_model: vanish\n");
  ASSERT_EQ(vanishing.doors[0].model, DoorModel::Vanish);
  expectSameWorld(vanishing, roundTrip(vanishing));
}

TEST(WorldWriter, ObstaclesApproachPosesAndAPoseStartReadBackTheSame) {
  const WorldSpec w = tmprl::test::twoRooms(
      "obstacles:\n"
      "  - {name: pillar, box: {center: [2.5, 1.0], size: [0.4, 0.6], yaw: 30}}\n"
      "  - {name: bin, cylinder: {center: [8.0, 5.0], radius: 0.3}}\n");
  WorldSpec moved = w;
  moved.doors[0].approach[0] = {{4.1, 3.05}, 0.1};
  moved.start.yaw = 1.25;  // at its landmark, turned
  const WorldSpec back = roundTrip(moved);
  ASSERT_EQ(back.obstacles.size(), 2u);
  EXPECT_EQ(back.start_landmark, moved.start_landmark);
  expectSameWorld(moved, back);
  moved.start = {{2.0, 4.5}, -0.5};  // a pose of its own
  moved.start_landmark = -1;
  expectSameWorld(moved, roundTrip(moved));
}
