// A world from a ROS map, with or without BWI's annotations (tmprl import-ros): the world file
// that says so with a `map:` key, read as any world file is, so that importing and loading
// cannot disagree. What the annotations get wrong is repaired (map_repair.cpp) or, failing that,
// left out; the map's uncovered free space is segmented (map_segment.cpp); what nothing reaches
// from the start is dropped. The world it returns passes its own validation.
#include <fmt/format.h>

#include <algorithm>
#include <set>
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

// No start given, no segmentation and no objects: the first door's first approach point.
std::string firstApproach(const RosImport& in) {
  if (!in.doors.empty()) {
    const auto doors = loadMapDoors(in.doors, !in.strict);
    if (!doors.empty()) {
      const Vec2 p = doors.front().approach.front().second.position;
      return fmt::format("{{pose: [{}, {}]}}", p.x(), p.y());
    }
  }
  throw LoadError({Diagnostic{
      {in.map.string(), 0, 0}, "no start: give one (there are no objects or doors to start at)", ""}});
}

std::string worldText(const RosImport& in, const std::vector<std::string>& exclude) {
  std::ostringstream text;
  text << "name: " << quoted(in.name) << '\n';
  text << "robot: " << quoted(absolutePath(in.robot)) << '\n';
  text << "map:\n  file: " << quoted(absolutePath(in.map)) << '\n';
  text << "  open_time: {mean: " << in.open_mean << ", stddev: " << in.open_stddev << "}\n";
  if (!in.strict) text << "  repair: true\n";
  if (in.segment) text << "  segment: true\n";
  for (const auto& [key, value] : {std::pair{"doors", in.doors},
                                   {"locations", in.locations},
                                   {"objects", in.objects},
                                   {"connectivity", in.connectivity}})
    if (!value.empty()) text << "  " << key << ": " << quoted(absolutePath(value)) << '\n';
  if (!exclude.empty()) {
    text << "  exclude: [";
    for (std::size_t i = 0; i < exclude.size(); ++i) text << (i ? ", " : "") << quoted(exclude[i]);
    text << "]\n";
  }
  if (!in.start_landmark.empty())
    text << "start: {landmark: " << quoted(in.start_landmark) << "}\n";
  else if (in.start_position)
    text << "start: {pose: [" << in.start_position->x() << ", " << in.start_position->y() << "]}\n";
  else if (in.segment || !in.objects.empty())
    text << "start: auto\n";
  else
    text << "start: " << firstApproach(in) << '\n';
  return text.str();
}

// Which annotated or segmented item a diagnostic is about, from the path the loader gives map
// items ("door 'd3_414'", "region 'l3_400' ...", "object 'o3_1'", "landmark 'in_room_2' ...").
std::optional<std::pair<RepairNote::Subject, std::string>> itemOf(const Diagnostic& d) {
  for (const auto& [prefix, subject] : {std::pair{"door '", RepairNote::Subject::Door},
                                        {"region '", RepairNote::Subject::Region},
                                        {"object '", RepairNote::Subject::Landmark},
                                        {"landmark '", RepairNote::Subject::Landmark}}) {
    if (d.path.rfind(prefix, 0) != 0) continue;
    const std::size_t from = std::string(prefix).size(), to = d.path.find('\'', from);
    if (to != std::string::npos) return std::pair{subject, d.path.substr(from, to - from)};
  }
  return std::nullopt;
}

// Removes regions (and the doors that join them, and the landmarks in them), keeping every
// index consistent; the caller validates again.
void dropRegions(WorldSpec& w, const std::vector<int>& gone) {
  std::vector<int> index(w.regions.size(), 0);
  for (int r : gone) index[r] = -1;
  int next = 0;
  for (auto& i : index) i = i < 0 ? -1 : next++;
  const std::string start = w.start_landmark >= 0 ? w.landmarks[w.start_landmark].name : "";
  std::vector<DoorSpec> doors;
  for (auto d : w.doors) {
    if (index[d.regions[0]] < 0 || index[d.regions[1]] < 0) continue;
    for (int& r : d.regions) r = index[r];
    doors.push_back(d);
  }
  w.doors = std::move(doors);
  std::vector<LandmarkSpec> landmarks;
  for (auto l : w.landmarks) {
    if (l.region >= 0 && index[l.region] < 0) continue;
    l.region = l.region >= 0 ? index[l.region] : -1;
    landmarks.push_back(l);
  }
  w.landmarks = std::move(landmarks);
  w.start_landmark = start.empty() ? -1 : w.landmarkIndex(start);
  std::vector<RegionSpec> regions;
  for (std::size_t r = 0; r < w.regions.size(); ++r)
    if (index[r] >= 0) regions.push_back(w.regions[r]);
  w.regions = std::move(regions);
}

// Regions that nothing reaches from the start are dropped, with one note for them all.
void dropUnreachable(WorldSpec& w) {
  if (w.unreachable_regions.empty()) return;
  std::vector<std::string> names;
  double area = 0.0;
  for (int r : w.unreachable_regions) {
    names.push_back(w.regions[r].name);
    area += std::abs(signedArea(w.regions[r].polygon));
  }
  std::vector<std::string> kept;
  for (auto& n : w.notes)
    if (n.find("is unreachable from the start") == std::string::npos) kept.push_back(n);
  dropRegions(w, w.unreachable_regions);
  std::string list;
  for (std::size_t i = 0; i < names.size() && i < 12; ++i) list += (i ? ", " : "") + names[i];
  if (names.size() > 12) list += fmt::format(" and {} more", names.size() - 12);
  kept.push_back(fmt::format(
      "{} region{} that nothing reaches from the start, even with every door open, "
      "{} dropped ({} m^2 in all): {}",
      names.size(), names.size() == 1 ? "" : "s", names.size() == 1 ? "is" : "are", shortNumber(area), list));
  const std::vector<RepairNote> repairs = w.repairs;
  validateWorld(w);
  w.notes = std::move(kept);
  w.repairs = repairs;
}

}  // namespace

WorldSpec importRos(const RosImport& in) {
  loadOccupancyMap(in.map);  // a broken map is reported first, with its own file:line:col
  // What the repairs cannot mend is left out, item by item, each with a note; a problem that is
  // no annotation's (a broken file) is refused.
  constexpr int kRounds = 8;
  std::vector<std::string> exclude;
  std::vector<RepairNote> left_out;
  for (int round = 0;; ++round) {
    try {
      WorldSpec w = parseWorld(worldText(in, exclude), in.map.string() + " (import)", fs::current_path());
      w.repairs.insert(w.repairs.end(), left_out.begin(), left_out.end());
      if (!in.strict) dropUnreachable(w);
      return w;
    } catch (const LoadError& e) {
      if (in.strict || round + 1 >= kRounds) throw;
      std::set<std::string> names;
      for (const auto& d : e.diagnostics()) {
        const auto item = itemOf(d);
        if (!item) throw;
        if (!names.insert(item->second).second) continue;
        exclude.push_back(item->second);
        const char* what = item->first == RepairNote::Subject::Door     ? "door"
                           : item->first == RepairNote::Subject::Region ? "region"
                                                                        : "landmark";
        left_out.push_back({item->first, item->second, d.where,
                            fmt::format("{} '{}' is left out: {}", what, item->second, d.message)});
      }
    }
  }
}

}  // namespace tmprl::world
