// Real maps: ROS map_server maps and BWI annotations (sim/ros_map.hpp), on BWI's own 3NE floor
// in worlds/maps/bwi-3ne/ and on small maps written here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "reference/grid_ray.hpp"
#include "support/test_helpers.hpp"
#include "tmprl/world/ros_map.hpp"
#include "tmprl/world/world_writer.hpp"

using namespace tmprl::world;
namespace fs = std::filesystem;

namespace {

fs::path mapDir() {
  return fs::path(TMPRL_SOURCE_DATA_DIR) / "worlds" / "maps" / "bwi-3ne";
}

// A scratch folder per test, removed afterwards.
struct Scratch {
  Scratch() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = tmprl::test::tempPath("rosmap-" + std::string(info->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  }
  fs::path dir;
};

// A 20 x 10 cell P5 map: a closed box of occupied border cells, free inside, and one unknown
// cell at column 17, row 2.
std::string boxPgm() {
  std::string px(200, static_cast<char>(255));
  for (int x = 0; x < 20; ++x) px[x] = px[9 * 20 + x] = 0;
  for (int y = 0; y < 10; ++y) px[y * 20] = px[y * 20 + 19] = 0;
  px[2 * 20 + 17] = static_cast<char>(148);
  return "P5\n# a comment\n20 10\n255\n" + px;
}

const char* kBoxYaml =
    "image: box.pgm\nresolution: 0.1\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\n";

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(OccupancyMap, ReadsMapServerSemanticsAndFrames) {
  Scratch s;
  s.write("box.pgm", boxPgm());
  const OccupancyMap m = loadOccupancyMap(s.write("box.yaml", kBoxYaml));
  ASSERT_EQ(m.width, 20);
  ASSERT_EQ(m.height, 10);
  EXPECT_EQ(m.at(0, 0), OccupancyMap::Occupied);
  EXPECT_EQ(m.at(1, 1), OccupancyMap::Free);
  EXPECT_EQ(m.at(17, 2), OccupancyMap::Unknown);
  EXPECT_EQ(m.at(5, 5), OccupancyMap::Free);
  // Row 0 is the top: pixel (0, 10) is the map's lower-left corner, the origin.
  EXPECT_TRUE(m.pixelToWorld(0, 10).isApprox(Vec2(1.0, 2.0)));
  EXPECT_TRUE(m.pixelToWorld(20, 0).isApprox(Vec2(3.0, 3.0)));
  int col = -1, row = -1;
  ASSERT_TRUE(m.cellOf(Vec2(1.55, 2.45), col, row));
  EXPECT_EQ(col, 5);
  EXPECT_EQ(row, 5);
  EXPECT_FALSE(m.cellOf(Vec2(0.9, 2.5), col, row));
  // negate: 1 swaps free and occupied.
  std::string neg = kBoxYaml;
  neg.replace(neg.find("negate: 0"), 9, "negate: 1");
  const OccupancyMap n = loadOccupancyMap(s.write("neg.yaml", neg));
  EXPECT_EQ(n.at(0, 0), OccupancyMap::Free);
  EXPECT_EQ(n.at(1, 1), OccupancyMap::Occupied);
}

TEST(OccupancyMap, MergesBlockedCellsIntoDisjointRectanglesThatCoverThemExactly) {
  const OccupancyMap m = loadOccupancyMap(mapDir() / "3ne.yaml");
  EXPECT_EQ(m.width, 1169);
  EXPECT_EQ(m.height, 517);
  const auto rects = mergeBlockedCells(m);
  // The greedy merge gave about 350 boxes for 3NE.
  EXPECT_GT(rects.size(), 250u);
  EXPECT_LT(rects.size(), 450u);
  std::vector<int> cover(m.cells.size(), 0);
  for (const auto& r : rects)
    for (int y = r.row0; y < r.row1; ++y)
      for (int x = r.col0; x < r.col1; ++x) ++cover[static_cast<std::size_t>(y) * m.width + x];
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x)
      ASSERT_EQ(cover[static_cast<std::size_t>(y) * m.width + x], m.blocked(x, y) ? 1 : 0) << x << "," << y;
  // The walls are those rectangles, squares included.
  const auto walls = rectangleWalls(m, rects);
  ASSERT_EQ(walls.size(), rects.size());
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const auto& r = rects[i];
    const Vec2 c = m.pixelToWorld(0.5 * (r.col0 + r.col1), 0.5 * (r.row0 + r.row1));
    ASSERT_TRUE(walls[i].center().isApprox(c, 1e-9));
    const double a = 4 * walls[i].halfLength() * walls[i].halfWidth();
    ASSERT_NEAR(a, (r.col1 - r.col0) * (r.row1 - r.row0) * m.resolution * m.resolution, 1e-9);
  }
}

TEST(RealMap, Bwi3neLoadsWithItsRegionsDoorsAndLandmarks) {
  const WorldSpec w = loadWorld(tmprl::test::worldPath("bwi-3ne"));
  EXPECT_EQ(w.regions.size(), 32u);
  EXPECT_EQ(w.doors.size(), 25u);
  EXPECT_EQ(w.landmarks.size(), 4u);  // BWI's two objects and the world file's two
  EXPECT_FALSE(w.map_file.empty());
  const OccupancyMap m = loadOccupancyMap(mapDir() / "3ne.yaml");
  for (const auto& d : w.doors) {
    SCOPED_TRACE(d.name);
    // Both ends reach a blocked cell of the map, and the doorway's middle is free.
    for (double sgn : {-1.0, 1.0}) {
      int col, row;
      ASSERT_TRUE(m.cellOf(d.center + sgn * 0.5 * d.width * d.axis(), col, row));
      EXPECT_TRUE(m.blocked(col, row));
    }
    int col, row;
    ASSERT_TRUE(m.cellOf(d.center, col, row));
    EXPECT_FALSE(m.blocked(col, row));
    // Every approach point stands in free space, clear of the map by the robot's radius.
    for (const auto& a : d.approach) {
      for (double ang = 0; ang < 2 * kPi; ang += kPi / 16)
        EXPECT_GE(tmprl::reference::marchRay(m, a.position, ang, 1.0), w.robot.footprint_radius)
            << "approach " << a.position.transpose();
    }
  }
  // l3_414b has three doors, and l3_414b is reached from the corridors only through doors.
  int doors_of_target = 0;
  for (const auto& d : w.doors) doors_of_target += d.sideOf(w.regionIndex("l3_414b")) >= 0;
  EXPECT_EQ(doors_of_target, 3);
  EXPECT_FALSE(w.connected(w.regionIndex("l3_400"), w.regionIndex("l3_414b")));
  EXPECT_TRUE(w.connected(w.regionIndex("l3_400"), w.regionIndex("l3_500")));
  // BWI's connectivity.yaml is reported where walls contradict it, not trusted.
  bool reported = false;
  for (const auto& n : w.notes) reported |= n.find("l3_404 and l3_402 connect") != std::string::npos;
  EXPECT_TRUE(reported);
}

TEST(RealMap, WrittenBackItLoadsToTheSameWorld) {
  Scratch s;
  const WorldSpec w = loadWorld(tmprl::test::worldPath("bwi-3ne"));
  const fs::path robot = fs::path(TMPRL_SOURCE_DATA_DIR) / "models" / "segbot.yaml";
  const WorldSpec back = loadWorld(s.write("3ne.yaml", worldToYaml(w, robot.string(), "round trip")));
  ASSERT_EQ(back.walls.size(), w.walls.size());
  ASSERT_EQ(back.regions.size(), w.regions.size());
  ASSERT_EQ(back.doors.size(), w.doors.size());
  EXPECT_EQ(back.region_component, w.region_component);
  for (std::size_t i = 0; i < w.doors.size(); ++i) {
    EXPECT_TRUE(back.doors[i].center.isApprox(w.doors[i].center, 1e-12));
    EXPECT_NEAR(back.doors[i].width, w.doors[i].width, 1e-12);
    EXPECT_EQ(back.doors[i].regions, w.doors[i].regions);
  }
}

TEST(RealMap, BadInputGetsItsMessage) {
  Scratch s;
  s.write("box.pgm", boxPgm());
  // A malformed map YAML.
  EXPECT_NE(messageOf([&] {
              loadOccupancyMap(s.write("a.yaml", "image: box.pgm\nresolution: [0.1\n"));
            }).find("a.yaml:"),
            std::string::npos);
  EXPECT_NE(messageOf([&] {
              loadOccupancyMap(s.write("b.yaml",
                                       "image: box.pgm\norigin: [0, 0, 0]\n"
                                       "occupied_thresh: 0.65\nfree_thresh: 0.2\n"));
            }).find("b.yaml:1:1: error: missing required key 'resolution'"),
            std::string::npos);
  // A missing image.
  std::string missing = kBoxYaml;
  missing.replace(0, 14, "image: no.pgm");
  EXPECT_NE(messageOf([&] {
              loadOccupancyMap(s.write("c.yaml", missing));
            }).find("c.yaml:1:8: error: cannot open image"),
            std::string::npos);
  // A truncated image.
  s.write("cut.pgm", boxPgm().substr(0, 60));
  std::string cut = kBoxYaml;
  cut.replace(0, 14, "image: cut.pgm");
  EXPECT_NE(messageOf([&] { loadOccupancyMap(s.write("d.yaml", cut)); }).find("is truncated"),
            std::string::npos);
  // Found by fuzzing: a header claiming 8181 x 16251 pixels over a few bytes was allocated
  // (a gigabyte) before the data was checked; and "16255ey" was read as a number.
  s.write("cut.pgm", std::string("P5\n8181 16251\n2\n") + std::string(2, '\0'));
  EXPECT_NE(messageOf([&] {
              loadOccupancyMap(s.write("d.yaml", cut));
            }).find("is truncated: its header says 8181 x 16251 pixels, but only 3 bytes follow it"),
            std::string::npos);
  s.write("cut.pgm", "P5\n\n8181\n16255ey\n2\0\0");
  EXPECT_NE(messageOf([&] { loadOccupancyMap(s.write("d.yaml", cut)); }).find("malformed PGM header"),
            std::string::npos);
  // A door outside any wall, a region off the image, an approach point inside an obstacle.
  s.write("box.yaml", kBoxYaml);
  s.write("loc.yaml", "locations: [inside]\npolygons:\n  - [1, 1, 19, 1, 19, 9, 1, 9, 1, 1]\n");
  s.write("far.yaml", "locations: [inside]\npolygons:\n  - [1, 1, 25, 1, 19, 9, 1, 9]\n");
  s.write("doors.yaml",
          "- name: d\n  approach:\n    - {from: inside, point: [1.5, 2.5, 0]}\n"
          "    - {from: inside2, point: [2.5, 2.5, 0]}\n"
          "  door_corner_pt_1: [1.8, 2.5]\n  door_corner_pt_2: [1.9, 2.5]\n");
  const std::string world =
      "robot: " + (fs::path(TMPRL_SOURCE_DATA_DIR) / "models" / "segbot.yaml").string() +
      "\nmap: {file: box.yaml, locations: LOC, doors: doors.yaml}\nstart: {pose: [2, 2.5]}\n";
  auto load = [&](const std::string& loc) {
    std::string text = world;
    text.replace(text.find("LOC"), 3, loc);
    return messageOf([&] { loadWorld(s.write("w.yaml", text)); });
  };
  EXPECT_NE(
      load("far.yaml")
          .find("far.yaml:3:5: error: region 'inside' has the point (25, 1) outside the 20 x 10 map image"),
      std::string::npos);
  const std::string door_error = load("loc.yaml");
  EXPECT_NE(
      door_error.find(
          "doors.yaml:1:3: error: door 'd' does not sit in a wall: its end at (1.8, 2.5) touches no wall"),
      std::string::npos)
      << door_error;
  EXPECT_NE(door_error.find("doors.yaml:4:30: error: door 'd' names an unknown region 'inside2'"),
            std::string::npos)
      << door_error;
  // A door across the box's middle (its ends snap to the walls), approached from too close
  // to the west wall.
  s.write("doors.yaml",
          "- name: d\n  approach:\n    - {from: inside, point: [1.2, 2.5, 0]}\n"
          "    - {from: other, point: [2.5, 2.5, 0]}\n"
          "  door_corner_pt_1: [2.0, 2.2]\n  door_corner_pt_2: [2.0, 2.8]\n");
  s.write("loc2.yaml",
          "locations: [inside, other]\npolygons:\n  - [1, 1, 10, 1, 10, 9, 1, 9]\n"
          "  - [10, 1, 19, 1, 19, 9, 10, 9]\n");
  const std::string e2 = load("loc2.yaml");
  EXPECT_NE(
      e2.find("doors.yaml:3:29: error: approach pose of door 'd' for 'inside' is 0.1 m from an obstacle, "
              "closer than the robot's radius 0.25 m"),
      std::string::npos)
      << e2;
  EXPECT_EQ(e2.find("does not sit in a wall"), std::string::npos) << e2;
}
