// A world's fleet as written (docs/fleet.md): `robots:` gives each robot a name, a model and a
// start; robot 0 is the world's robot; bad fleets get file:line:col errors.
#include <gtest/gtest.h>

#include <string>

#include "support/test_helpers.hpp"
#include "tmprl/world/world_loader.hpp"
#include "tmprl/world/world_writer.hpp"

using namespace tmprl::world;
using tmprl::test::twoRoomsFleet;
using tmprl::test::twoRoomsFleetText;

namespace {

// The one error a fleet's text gives, formatted.
std::string errorOf(const std::string& robots) {
  try {
    twoRoomsFleet(robots);
  } catch (const LoadError& e) {
    if (e.diagnostics().size() != 1) return "errors: " + std::string(e.what());
    return e.diagnostics()[0].format();
  }
  return "no error";
}

}  // namespace

TEST(FleetSpec, EachRobotHasItsNameModelAndStartAndRobotZeroIsTheWorldsRobot) {
  const WorldSpec w = twoRoomsFleet(
      "robots:\n"
      "  - {name: alpha, start: {landmark: away}}\n"
      "  - {name: beta, start: {landmark: home, yaw: 90}}\n"
      "  - {name: gamma, start: {pose: [2, 1.5, 45]}}\n");
  ASSERT_EQ(w.robotCount(), 3);
  EXPECT_EQ(w.robotName(0), "alpha");
  EXPECT_EQ(w.robotName(2), "gamma");
  EXPECT_EQ(w.robots[0].start_landmark, w.landmarkIndex("away"));
  EXPECT_EQ(w.robotStart(1).position, Vec2(2, 3));
  EXPECT_NEAR(w.robotStart(1).yaw, kPi / 2, 1e-12);
  EXPECT_EQ(w.robotStart(2).position, Vec2(2, 1.5));
  EXPECT_EQ(w.robots[2].start_landmark, -1);
  // Robot 0 is the world's robot at its start: everything that knows one robot knows it.
  EXPECT_EQ(w.start.position, Vec2(8, 3));
  EXPECT_EQ(w.start_landmark, w.landmarkIndex("away"));
  EXPECT_EQ(w.robotModel(1).footprint_radius, w.robot.footprint_radius);
}

TEST(FleetSpec, AWorldWithoutRobotsHasOneRobotAsBefore) {
  const WorldSpec w = tmprl::test::twoRooms();
  EXPECT_TRUE(w.robots.empty());
  EXPECT_EQ(w.robotCount(), 1);
  EXPECT_EQ(w.robotName(0), "robot");
  EXPECT_EQ(w.robotStart(0).position, w.start.position);
}

TEST(FleetSpec, BadFleetsAreErrorsAtTheirPlace) {
  // The fleet's section begins on line 22 of the two rooms.
  EXPECT_EQ(
      errorOf("robots:\n  - {name: a, start: {landmark: home}}\n  - {name: a, start: {landmark: away}}\n"),
      "two_rooms.yaml:24:12: error: duplicate robot name 'a' (robots[1].name)");
  EXPECT_EQ(
      errorOf("robots:\n  - {name: a, start: {landmark: home}}\n  - {name: b, start: {pose: [2.55, 3]}}\n"),
      "two_rooms.yaml:24:22: error: robot 'b' starts 0.05 m from robot 'a', closer than 0.1 m between "
      "their bodies (robots[1].start)");
  EXPECT_EQ(
      errorOf("robots:\n  - {name: a, start: {landmark: hall}}\n"),
      "two_rooms.yaml:23:33: error: robot 'a': start names an unknown landmark 'hall' (known: home, away) "
      "(robots[0].start.landmark)");
  EXPECT_EQ(errorOf("robots:\n  - {name: a, start: {pose: [5.2, 1.5]}}\n"),
            "two_rooms.yaml:23:22: error: robot 'a': start pose is 0.15 m from an obstacle, closer than the "
            "robot's radius 0.25 m (robots[0].start)");
  EXPECT_EQ(errorOf("robots:\n  - {name: a}\n"),
            "two_rooms.yaml:23:5: error: missing required key 'start' (robots[0])");
  EXPECT_EQ(errorOf("robots: []\n"), "two_rooms.yaml:22:9: error: a fleet needs at least one robot (robots)");
  EXPECT_EQ(
      errorOf("start: {landmark: home}\nrobots:\n  - {name: a, start: {landmark: home}}\n"),
      "two_rooms.yaml:22:8: error: a world with 'robots:' gives each robot its own start; remove 'start:' "
      "(start)");
}

TEST(FleetSpec, TheWriterWritesTheFleetBackAsItWasRead) {
  const std::string robots =
      "robots:\n"
      "  - {name: alpha, start: {landmark: away}}\n"
      "  - {name: beta, start: {landmark: home, yaw: 90}}\n"
      "  - {name: gamma, start: {pose: [2, 1.5, 45]}}\n";
  const WorldSpec w = twoRoomsFleet(robots);
  const std::string text = worldToYaml(w, "robot.yaml", "");
  EXPECT_NE(text.find(robots), std::string::npos) << text;
  EXPECT_EQ(text.find("\nstart:"), std::string::npos) << text;
}

// A variant (`extends:`): the office's day with three robots, its own name, the rest the day's.
TEST(FleetSpec, AVariantExtendsAWorldWithItsOwnRobots) {
  const WorldSpec day = loadWorld(tmprl::test::worldPath("office-day"));
  const WorldSpec fleet = loadWorld(tmprl::test::worldPath("office-fleet"));
  EXPECT_EQ(fleet.name, "office-fleet");
  ASSERT_EQ(fleet.robotCount(), 3);
  EXPECT_EQ(fleet.robotName(2), "gamma");
  EXPECT_EQ(fleet.robotStart(1).position, day.landmarks[day.landmarkIndex("printer")].pose.position);
  EXPECT_EQ(fleet.walls.size(), day.walls.size());
  EXPECT_EQ(fleet.doors.size(), day.doors.size());
  EXPECT_EQ(fleet.crowds.size(), day.crowds.size());
  EXPECT_EQ(fleet.start.position, fleet.robotStart(0).position);
}

TEST(FleetSpec, AVariantMayNotRedrawTheBuilding) {
  const std::string dir = std::string(TMPRL_SOURCE_DATA_DIR) + "/worlds";
  try {
    parseWorld("extends: office-day.yaml\nwalls: []\n", "variant.yaml", dir);
    FAIL() << "expected a LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.diagnostics().front().format(), "variant.yaml:2:1: error: unknown key 'walls' (walls)");
  }
  try {
    parseWorld("extends: nowhere.yaml\n", "variant.yaml", dir);
    FAIL() << "expected a LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.diagnostics().back().format(),
              "variant.yaml:1:10: error: cannot load the world 'nowhere.yaml' this one extends (extends)");
  }
}
