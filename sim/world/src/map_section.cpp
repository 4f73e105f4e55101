// A world file's `map:` key: a ROS map_server map with BWI's annotations (docs/real-maps.md).
// Its walls, regions, doors and landmarks come first; the world file's own are added after.
#include <cmath>

#include "tmprl/world/ros_map.hpp"
#include "world_parse.hpp"

namespace tmprl::world {
namespace {

using yaml::Context;
using yaml::indexPath;
using yaml::MapReader;

// BWI's corner points mark a doorway's edges only roughly: on 3NE they fall up to a few cells
// short of the raster wall. Each end moves outwards along the door's line to the first blocked
// cell, at most kDoorSnap, and then one cell into it, so that the door closes its doorway. An
// end with no wall within reach stays where it was, and validation reports the door.
constexpr double kDoorSnap = 0.5;          // metres
constexpr double kSnapStepInCells = 0.25;  // the search's step, in cells

std::pair<Vec2, Vec2> spanDoorway(const OccupancyMap& map, const Vec2& a, const Vec2& b) {
  const Vec2 u = (b - a).normalized();
  auto reach = [&](const Vec2& end, const Vec2& out) {
    const double step = kSnapStepInCells * map.resolution;
    for (double t = 0.0; t <= kDoorSnap; t += step) {
      int col, row;
      const Vec2 q = end + t * out;
      if (!map.cellOf(q, col, row)) break;
      if (map.blocked(col, row)) return Vec2(q + map.resolution * out);
    }
    return end;
  };
  return {reach(a, -u), reach(b, u)};
}

// What the `map:` key says: the files, the open times and which regions are corridors.
struct MapKey {
  std::string file, doors, locations, objects, connectivity;
  DoorOpenTimes default_open;
  std::map<std::string, std::pair<DoorOpenTimes, Where>> open_times;  // by door name
  std::vector<std::pair<std::string, Where>> corridors;
};

MapKey readMapKey(Context& ctx, MapReader& r) {
  MapKey k;
  r.read("file", k.file, yaml::Key::Required);
  r.read("doors", k.doors);
  r.read("locations", k.locations);
  r.read("objects", k.objects);
  r.read("connectivity", k.connectivity);
  if (const YAML::Node o = r.get("open_time"); o.IsDefined())
    readOpenTime(ctx, o, "map.open_time", k.default_open);
  if (const YAML::Node o = r.get("open_times"); o.IsDefined()) {
    MapReader orr(ctx, o, "map.open_times");
    if (orr.valid())
      for (const auto& kv : o) {
        const std::string key = kv.first.Scalar();
        DoorOpenTimes spec = k.default_open;
        spec.windows.clear();  // a door's own windows replace the default's
        readOpenTime(ctx, orr.get(key), orr.pathOf(key), spec);
        k.open_times[key] = {spec, {ctx.at(kv.first), orr.pathOf(key)}};
      }
  }
  if (const YAML::Node c = r.get("corridors"); c.IsDefined()) {
    if (!c.IsSequence())
      ctx.error(c, "map.corridors", "expected a list of region names");
    else
      for (std::size_t i = 0; i < c.size(); ++i)
        if (auto s = yaml::toString(ctx, c[i], indexPath("map.corridors", i)))
          k.corridors.push_back({*s, {ctx.at(c[i]), indexPath("map.corridors", i)}});
  }
  return k;
}

void addRegions(const std::vector<MapRegion>& regions, const std::string& file, Parsed& p) {
  for (const auto& mr : regions) {
    RegionSpec reg;
    reg.name = mr.name;
    reg.polygon = mr.polygon;
    reg.where = mr.where;
    if (mr.repaired)
      p.spec.notes.push_back("region '" + mr.name + "': its polygon in " + file +
                             " crosses itself; its convex hull is used");
    p.spec.regions.push_back(reg);
    p.region_where.push_back({mr.where, "region '" + mr.name + "'"});
  }
}

void addDoors(const std::vector<MapDoor>& doors, const OccupancyMap& map, const MapKey& k, Parsed& p) {
  for (const auto& md : doors) {
    DoorSpec d;
    d.name = md.name;
    d.where = md.where;
    const auto [end1, end2] = spanDoorway(map, md.corner1, md.corner2);
    const Vec2 span = end2 - end1;
    d.center = 0.5 * (end1 + end2);
    d.yaw = std::atan2(span.y(), span.x());
    d.width = span.norm();
    if (auto it = k.open_times.find(d.name); it != k.open_times.end())
      it->second.first.applyTo(d);
    else
      k.default_open.applyTo(d);
    std::array<std::pair<std::string, Where>, 2> between;
    std::map<std::string, std::pair<Pose2, Where>> approach;
    for (int i = 0; i < 2; ++i) {
      const auto& [from, pose] = md.approach[i];
      const Where w{md.approach_where[i], "door '" + md.name + "' approach from " + from};
      between[i] = {from, w};
      // Our approach pose faces the door; BWI's yaw is the heading after passing through.
      const Vec2 face = d.center - pose.position;
      approach[from] = {Pose2{pose.position, std::atan2(face.y(), face.x())}, w};
    }
    p.spec.doors.push_back(d);
    p.door_between.push_back(between);
    p.door_approach.push_back(approach);
    p.door_where.push_back({d.where, "door '" + d.name + "'"});
  }
}

void addLandmarks(const std::vector<MapLandmark>& landmarks, Parsed& p) {
  for (const auto& ml : landmarks) {
    LandmarkSpec l;
    l.name = ml.name;
    l.pose = ml.pose;
    l.where = ml.where;
    p.spec.landmarks.push_back(l);
    p.landmark_where.push_back({ml.where, "object '" + ml.name + "'"});
  }
}

}  // namespace

void readMap(Context& ctx, const YAML::Node& n, const std::filesystem::path& base_dir, Parsed& p) {
  MapReader r(ctx, n, "map");
  if (!r.valid()) return;
  const MapKey k = readMapKey(ctx, r);
  r.finish();
  if (ctx.failed() || k.file.empty()) return;

  // Each file reports its own file:line:col; gather them all before giving up.
  auto collect = [&](const LoadError& e) {
    for (const auto& d : e.diagnostics()) ctx.diagnostics().push_back(d);
  };
  OccupancyMap map;
  try {
    map = loadOccupancyMap(base_dir / k.file);
  } catch (const LoadError& e) {
    collect(e);
    return;
  }
  WorldSpec& s = p.spec;
  s.map_file = map.source_file;
  for (auto& w : rectangleWalls(map, mergeBlockedCells(map))) {
    p.wall_where.push_back({w.where, "map.file"});
    s.walls.push_back(std::move(w));
  }
  try {
    if (!k.locations.empty()) addRegions(loadMapRegions(base_dir / k.locations, map), k.locations, p);
  } catch (const LoadError& e) {
    collect(e);
  }
  p.map_regions = s.regions.size();
  for (const auto& [name, where] : k.corridors) {
    const int i = s.regionIndex(name);
    if (i < 0)
      ctx.error(where.loc, where.path, "corridor names unknown region '" + name + "'");
    else
      s.regions[i].kind = "corridor";
  }
  try {
    if (!k.doors.empty()) addDoors(loadMapDoors(base_dir / k.doors), map, k, p);
  } catch (const LoadError& e) {
    collect(e);
  }
  for (const auto& [name, ow] : k.open_times)
    if (s.doorIndex(name) < 0)
      ctx.error(ow.second.loc, ow.second.path, "open time for unknown door '" + name + "'");
  try {
    if (!k.objects.empty()) addLandmarks(loadMapLandmarks(base_dir / k.objects), p);
  } catch (const LoadError& e) {
    collect(e);
  }
  try {
    if (!k.connectivity.empty()) {
      p.map_connectivity = loadMapConnectivity(base_dir / k.connectivity);
      p.has_map_connectivity = true;
    }
  } catch (const LoadError& e) {
    collect(e);
  }
}

}  // namespace tmprl::world
