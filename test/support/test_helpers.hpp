#pragma once
#include <unistd.h>

#include <filesystem>
// Shared helpers of the tests: where the worlds are, and small worlds written inline.
#include <string>

#include "tmprl/world/ros_map.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::test {

/// A path of this test process's own under the system's temporary folder ("tmprl-PID-NAME"),
/// so that two suites running side by side never share a file.
inline std::filesystem::path tempPath(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("tmprl-" + std::to_string(::getpid()) + "-" + name);
}

#if defined(TMPRL_TEST_DATA_DIR) && defined(TMPRL_SOURCE_DATA_DIR)
/// The import of one map of the messy-annotation corpus (test/data/messy_maps/), with the
/// segbot, repaired unless `strict`.
inline world::RosImport messyMapImport(const std::string& map, bool strict = false) {
  const std::filesystem::path d = std::filesystem::path(TMPRL_TEST_DATA_DIR) / "messy_maps" / map;
  world::RosImport in;
  in.map = d / "map.yaml";
  in.doors = d / "doors.yaml";
  in.locations = d / "locations.yaml";
  in.objects = d / "objects.yaml";
  in.robot = std::filesystem::path(TMPRL_SOURCE_DATA_DIR) / "models" / "segbot.yaml";
  in.name = map;
  in.strict = strict;
  return in;
}
#endif

inline std::string worldPath(const std::string& name) {
  return std::string(TMPRL_SOURCE_DATA_DIR) + "/worlds/" + name + ".yaml";
}

/// A closed 10 m x 6 m box, split by a wall at x = 5 with a door in the middle of it.
inline const char* kTwoRooms = R"(
walls:
  - [0, 0, 10, 0]
  - [10, 0, 10, 6]
  - [10, 6, 0, 6]
  - [0, 6, 0, 0]
  - [5, 0, 5, 2.5]
  - [5, 3.5, 5, 6]
regions:
  - {name: west, rect: [0, 0, 5, 6]}
  - {name: east, rect: [5, 0, 10, 6]}
doors:
  - name: door
    between: [west, east]
    center: [5, 3]
    yaw: 90
    width: 1.0
    open_time: {mean: 2, stddev: 0.5}
landmarks:
  - {name: home, pose: [2, 3, 0]}
  - {name: away, pose: [8, 3, 180]}
start: {landmark: home}
)";

inline world::WorldSpec twoRooms(const std::string& extra = "") {
  return world::parseWorld(std::string(kTwoRooms) + extra, "two_rooms.yaml", ".");
}

/// The two rooms with the door's entry changed: `keys` replaces its open time (and may add keys of
/// the door, such as its model or closer).
inline world::WorldSpec twoRoomsWith(const std::string& keys) {
  std::string text = kTwoRooms;
  const std::string old = "    open_time: {mean: 2, stddev: 0.5}\n";
  text.replace(text.find(old), old.size(), keys);
  return world::parseWorld(text, "two_rooms.yaml", ".");
}

/// The two rooms with an open doorway where the door was, and no start: for worlds that add their
/// own `robots:` (and doors).
inline std::string twoRoomsDoorwayText() {
  std::string text = kTwoRooms;
  const auto doors = text.find("doors:\n");
  text.erase(doors, text.find("landmarks:\n") - doors);
  text.erase(text.find("start: {landmark: home}\n"));
  return text;
}

/// The two rooms with a fleet: `robots` is the `robots:` section, in place of the start.
inline std::string twoRoomsFleetText(const std::string& robots) {
  std::string text = kTwoRooms;
  const std::string old = "start: {landmark: home}\n";
  text.replace(text.find(old), old.size(), robots);
  return text;
}
inline world::WorldSpec twoRoomsFleet(const std::string& robots) {
  return world::parseWorld(twoRoomsFleetText(robots), "two_rooms.yaml", ".");
}

}  // namespace tmprl::test
