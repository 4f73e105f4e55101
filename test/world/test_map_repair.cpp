// Repairs of hand-annotated maps (docs/real-maps.md, "Repairs") on the messy-annotation corpus
// in test/data/messy_maps/: each map imports with exactly its expected repair notes, the world
// written from it checks clean, and --strict gives the errors the importer gave before repairs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/test_helpers.hpp"
#include "tmprl/world/ros_map.hpp"
#include "tmprl/world/world_loader.hpp"
#include "tmprl/world/world_writer.hpp"

using namespace tmprl::world;
namespace fs = std::filesystem;

namespace {

fs::path corpus() {
  return fs::path(TMPRL_TEST_DATA_DIR) / "messy_maps";
}

RosImport corpusImport(const std::string& map, bool strict) {
  return tmprl::test::messyMapImport(map, strict);
}

// A line as the corpus writes it: file names relative to the corpus folder.
std::string relative(const std::string& line) {
  const std::string prefix = corpus().string() + "/";
  return line.rfind(prefix, 0) == 0 ? line.substr(prefix.size()) : line;
}

std::vector<std::string> expectedLines(const std::string& map, const std::string& file) {
  std::ifstream in(corpus() / map / file);
  EXPECT_TRUE(in) << map << "/" << file;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

const std::vector<std::string> kCorpus = {"clean",        "split_region",       "overlap",
                                          "door_short",   "door_stale",         "empty_region",
                                          "painted_door", "cluttered_approach", "everything"};

}  // namespace

TEST(MapRepair, EveryMessyMapImportsWithExactlyItsExpectedRepairs) {
  for (const auto& map : kCorpus) {
    SCOPED_TRACE(map);
    WorldSpec w;
    ASSERT_NO_THROW(w = importRos(corpusImport(map, false)));
    std::vector<std::string> notes;
    for (const auto& r : w.repairs) notes.push_back(relative(r.format()));
    EXPECT_EQ(notes, expectedLines(map, "repairs.txt"));
  }
}

TEST(MapRepair, TheWrittenWorldChecksCleanAndLoadsToTheSameWorld) {
  const auto robot = fs::path(TMPRL_SOURCE_DATA_DIR) / "models" / "segbot.yaml";
  for (const auto& map : kCorpus) {
    SCOPED_TRACE(map);
    const WorldSpec w = importRos(corpusImport(map, false));
    const fs::path file = tmprl::test::tempPath("repaired-" + map + ".yaml");
    std::ofstream(file) << worldToYaml(w, robot.string(), "repaired " + map);
    WorldSpec back;
    ASSERT_NO_THROW(back = loadWorld(file)) << worldToYaml(w, robot.string(), "");
    EXPECT_TRUE(back.repairs.empty());  // the written file is explicit: nothing left to repair
    ASSERT_EQ(back.regions.size(), w.regions.size());
    for (std::size_t r = 0; r < w.regions.size(); ++r) EXPECT_EQ(back.regions[r].name, w.regions[r].name);
    ASSERT_EQ(back.doors.size(), w.doors.size());
    for (std::size_t d = 0; d < w.doors.size(); ++d) {
      EXPECT_EQ(back.doors[d].regions, w.doors[d].regions);
      EXPECT_EQ(back.doors[d].reachable, w.doors[d].reachable);
    }
    EXPECT_EQ(back.region_component, w.region_component);
    fs::remove(file);
  }
}

TEST(MapRepair, StrictGivesTheErrorsOfTheImporterBeforeRepairs) {
  for (const auto& map : kCorpus) {
    SCOPED_TRACE(map);
    const auto expected = expectedLines(map, "strict.txt");
    std::vector<std::string> errors;
    try {
      importRos(corpusImport(map, true));
    } catch (const LoadError& e) {
      for (const auto& d : e.diagnostics()) errors.push_back(relative(d.format()));
    }
    EXPECT_EQ(errors, expected);
  }
}

TEST(MapRepair, WhatEachRepairChanged) {
  // A region drawn over two rooms: one region per room, the doors bound to the parts their
  // approach points are in.
  WorldSpec w = importRos(corpusImport("split_region", false));
  ASSERT_GE(w.regionIndex("lab.2"), 0);
  const DoorSpec& dab = w.doors[w.doorIndex("dAB")];
  EXPECT_NE(dab.regions[0], dab.regions[1]);
  EXPECT_EQ(w.regions[w.doors[w.doorIndex("dA")].regions[1]].name, "lab.2");  // room A is the smaller
  EXPECT_FALSE(w.connected(w.regionIndex("lab"), w.regionIndex("lab.2")));
  // The overlap: room A no longer reaches past its wall into room B.
  w = importRos(corpusImport("overlap", false));
  for (const auto& p : w.regions[w.regionIndex("roomA")].polygon) EXPECT_LE(p.x(), 3.55);
  // A painted doorway is cut: the door's middle is free of walls.
  w = importRos(corpusImport("painted_door", false));
  const DoorSpec& cut = w.doors[w.doorIndex("dAB")];
  for (const auto& wall : w.walls)
    EXPECT_GT(distanceToRect(cut.center, wall.center(), wall.axis(), wall.halfLength(), wall.halfWidth()),
              0.0);
  // A door short of its wall reaches it; a stale one is gone.
  w = importRos(corpusImport("door_short", false));
  EXPECT_NEAR(w.doors[w.doorIndex("dB")].width, 2.2 + 2 * 0.05, 0.06);
  w = importRos(corpusImport("door_stale", false));
  EXPECT_LT(w.doorIndex("dOld"), 0);
  // Clutter: dA's pose moved clear, dB is kept but unreachable from room B.
  w = importRos(corpusImport("cluttered_approach", false));
  const DoorSpec& da = w.doors[w.doorIndex("dA")];
  EXPECT_TRUE(da.usable());
  EXPECT_NEAR(da.approach[1].position.y(), 3.03, 1e-9);
  const DoorSpec& db = w.doors[w.doorIndex("dB")];
  EXPECT_FALSE(db.reachable[db.sideOf(w.regionIndex("roomB"))]);
  EXPECT_TRUE(db.reachable[db.sideOf(w.regionIndex("corridor"))]);
}

TEST(MapRepair, TheRealFloorNeedsNoneAndImportsAsBeforeRepairs) {
  // 3NE loads strictly, so the repairs must leave it exactly as it was.
  const fs::path m = fs::path(TMPRL_SOURCE_DATA_DIR) / "worlds" / "maps" / "bwi-3ne";
  RosImport in;
  in.map = m / "3ne.yaml";
  in.doors = m / "doors.yaml";
  in.locations = m / "locations.yaml";
  in.objects = m / "objects.yaml";
  in.connectivity = m / "connectivity.yaml";
  in.robot = fs::path(TMPRL_SOURCE_DATA_DIR) / "models" / "segbot.yaml";
  in.name = "3ne";
  const WorldSpec repaired = importRos(in);
  in.strict = true;
  const WorldSpec strict = importRos(in);
  EXPECT_TRUE(repaired.repairs.empty());
  EXPECT_EQ(worldToYaml(repaired, "segbot.yaml", ""), worldToYaml(strict, "segbot.yaml", ""));
}
