// A world from a ROS map and BWI's annotations (tmprl import-ros): the world file that says so
// with a `map:` key, read as any world file is, so that importing and loading cannot disagree.
#include <fmt/format.h>

#include <sstream>

#include "tmprl/world/ros_map.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::world {
namespace {

namespace fs = std::filesystem;

// A YAML double-quoted scalar (paths may hold anything).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\x{:02x}", static_cast<int>(c));
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + '"';
}
std::string absolutePath(const fs::path& p) {
  return fs::absolute(p).lexically_normal().string();
}

}  // namespace

WorldSpec importRos(const RosImport& in) {
  loadOccupancyMap(in.map);  // a broken map is reported first, with its own file:line:col
  std::ostringstream text;
  text << "name: " << quoted(in.name) << '\n';
  text << "robot: " << quoted(absolutePath(in.robot)) << '\n';
  text << "map:\n  file: " << quoted(absolutePath(in.map)) << '\n';
  text << "  open_time: {mean: " << in.open_mean << ", stddev: " << in.open_stddev << "}\n";
  if (!in.strict) text << "  repair: true\n";
  for (const auto& [key, value] : {std::pair{"doors", in.doors},
                                   {"locations", in.locations},
                                   {"objects", in.objects},
                                   {"connectivity", in.connectivity}})
    if (!value.empty()) text << "  " << key << ": " << quoted(absolutePath(value)) << '\n';
  if (!in.start_landmark.empty()) {
    text << "start: {landmark: " << quoted(in.start_landmark) << "}\n";
  } else if (in.start_position) {
    text << "start: {pose: [" << in.start_position->x() << ", " << in.start_position->y() << "]}\n";
  } else {
    // No start given: the first object, else the first door's first approach point.
    std::string start;
    if (!in.objects.empty()) {
      const auto objects = loadMapLandmarks(in.objects);
      if (!objects.empty()) start = "{landmark: " + quoted(objects.front().name) + "}";
    }
    if (start.empty() && !in.doors.empty()) {
      const auto doors = loadMapDoors(in.doors, !in.strict);
      if (!doors.empty()) {
        const Vec2 p = doors.front().approach.front().second.position;
        start = fmt::format("{{pose: [{}, {}]}}", p.x(), p.y());
      }
    }
    if (start.empty())
      throw LoadError({Diagnostic{
          {in.map.string(), 0, 0}, "no start: give one (there are no objects or doors to start at)", ""}});
    text << "start: " << start << '\n';
  }
  return parseWorld(text.str(), in.map.string() + " (import)", fs::current_path());
}

}  // namespace tmprl::world
