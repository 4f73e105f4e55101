#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/test_helpers.hpp"
#include "tmprl/world/occupancy.hpp"

using namespace tmprl::world;
namespace fs = std::filesystem;

TEST(WorldLoader, LoadsTheShippedWorlds) {
  for (const char* name : {"small", "office"}) {
    SCOPED_TRACE(name);
    const WorldSpec w = loadWorld(tmprl::test::worldPath(name));
    EXPECT_FALSE(w.regions.empty());
    EXPECT_EQ(w.region_component.size(), w.regions.size());
    EXPECT_EQ(w.robot.name, "segbot");
  }
  const WorldSpec office = loadWorld(tmprl::test::worldPath("office"));
  EXPECT_EQ(office.regions.size(), 30u);
  EXPECT_EQ(office.doors.size(), 12u);
}

TEST(WorldLoader, SmallWorldContents) {
  const WorldSpec w = loadWorld(tmprl::test::worldPath("small"));
  ASSERT_EQ(w.doors.size(), 3u);
  const DoorSpec& door_a = w.doors[w.doorIndex("door_a")];
  EXPECT_EQ(w.regions[door_a.regions[0]].name, "corridor");
  EXPECT_DOUBLE_EQ(door_a.open_time.mean, 20.0);
  // Derived approach poses: 0.75 m either side of the doorway, facing the door.
  const Pose2& from_corridor = door_a.approach[0];
  EXPECT_NEAR(from_corridor.position.x(), 3.0, 1e-12);
  EXPECT_NEAR(from_corridor.position.y(), 1.25, 1e-12);
  EXPECT_NEAR(from_corridor.yaw, kPi / 2, 1e-12);
  // Explicit approach poses are kept, angles converted from degrees.
  const DoorSpec& door_ab = w.doors[w.doorIndex("door_ab")];
  EXPECT_NEAR(door_ab.approach[1].yaw, kPi, 1e-12);
  EXPECT_EQ(w.landmarks[w.landmarkIndex("desk_b")].region, w.regionIndex("room_b"));
  EXPECT_EQ(w.start_landmark, w.landmarkIndex("west_end"));
}

TEST(WorldLoader, ConnectivityComesFromTheGeometry) {
  const WorldSpec w = loadWorld(tmprl::test::worldPath("office"));
  // The lobby and the corridors form one group without doors; every room is its own.
  const int s1 = w.regionIndex("corridor_s1");
  for (const char* c : {"corridor_s8", "corridor_n3", "lobby_1", "lobby_4"})
    EXPECT_TRUE(w.connected(s1, w.regionIndex(c))) << c;
  EXPECT_FALSE(w.connected(s1, w.regionIndex("office_n1")));
  EXPECT_FALSE(w.connected(s1, w.regionIndex("target")));
  EXPECT_FALSE(w.connected(w.regionIndex("room_a"), w.regionIndex("room_b")));

  // An opening in a wall without a door joins two regions.
  const WorldSpec open = tmprl::test::twoRooms();
  EXPECT_FALSE(open.connected(0, 1));
  std::string text = tmprl::test::kTwoRooms;
  const std::string upper = "  - [5, 3.5, 5, 6]\n";
  text.replace(text.find(upper), upper.size(),
               "  - [5, 3.5, 5, 4.5]\n  - [5, 5.5, 5, 6]\n");  // an open gap above the door
  const WorldSpec gap = parseWorld(text, "gap.yaml", ".");
  EXPECT_TRUE(gap.connected(0, 1));
}

TEST(WorldLoader, RobotModelFile) {
  const RobotModel m = loadRobotModel(std::string(TMPRL_SOURCE_DATA_DIR) + "/models/segbot.yaml");
  EXPECT_EQ(m.lidar.rays, 360);
  EXPECT_NEAR(m.lidar.fov, 2 * kPi, 1e-12);
  EXPECT_NEAR(m.maxLinearSpeed(), 1.2, 1e-12);
}

TEST(WorldLoader, ErrorsCarryFileLineAndColumn) {
  try {
    parseWorld(std::string(tmprl::test::kTwoRooms) + "extra: 1\n", "mine.yaml", ".");
    FAIL() << "expected a LoadError";
  } catch (const LoadError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    const Diagnostic& d = e.diagnostics()[0];
    EXPECT_EQ(d.where.file, "mine.yaml");
    EXPECT_EQ(d.where.line, 23);
    EXPECT_EQ(d.where.column, 1);
    EXPECT_EQ(d.format(), "mine.yaml:23:1: error: unknown key 'extra' (extra)");
  }
}

TEST(WorldLoader, MissingFileIsALoadError) {
  EXPECT_THROW(loadWorld("/nonexistent/world.yaml"), LoadError);
}

// Every file in the broken-world corpus names, on its first line, the exact first diagnostic
// it must produce: `# expect: LINE:COL: error: MESSAGE (PATH)`.
TEST(WorldLoader, BrokenWorldCorpus) {
  const fs::path dir = fs::path(TMPRL_TEST_DATA_DIR) / "broken_worlds";
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 15u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    std::ifstream in(file);
    std::string first;
    std::getline(in, first);
    const std::string prefix = "# expect: ";
    ASSERT_EQ(first.rfind(prefix, 0), 0u) << "first line must state the expected error";
    const std::string expected = file.string() + ":" + first.substr(prefix.size());
    try {
      loadWorld(file);
      ADD_FAILURE() << "loaded without error";
    } catch (const LoadError& e) {
      ASSERT_FALSE(e.diagnostics().empty());
      EXPECT_EQ(e.diagnostics()[0].format(), expected);
    }
  }
}

TEST(Occupancy, RasterMarksWallsAndDoors) {
  const WorldSpec w = tmprl::test::twoRooms();
  // Grown by 3/4 of a cell, as the validator does, so a 5 cm door never falls between centres.
  const GridMap closed = rasterize(w, Doorways::Closed, 0.05, 0.0375);
  const GridMap open = rasterize(w, Doorways::Open, 0.05, 0.0375);
  auto at = [](const GridMap& g, double x, double y) {
    const int ix = static_cast<int>((x - g.origin.x()) / g.resolution);
    const int iy = static_cast<int>((y - g.origin.y()) / g.resolution);
    return g.blocked[g.index(ix, iy)];
  };
  EXPECT_EQ(at(closed, 5.01, 3.0), 1);  // the door
  EXPECT_EQ(at(open, 5.01, 3.0), 0);
  EXPECT_EQ(at(open, 5.01, 1.0), 1);  // the wall
  EXPECT_EQ(at(open, 2.0, 2.0), 0);
  EXPECT_EQ(at(open, 4.85, 1.0), 0) << "10 cm from the wall face: free";
  std::vector<int> labels;
  EXPECT_GE(labelComponents(closed, labels), 2);
}
