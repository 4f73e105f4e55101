#include "tmprl/world/world_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "robot_model_reader.hpp"
#include "tmprl/world/occupancy.hpp"
#include "tmprl/world/ros_map.hpp"
#include "tmprl/world/yaml_reader.hpp"

#ifndef TMPRL_SOURCE_DATA_DIR
#define TMPRL_SOURCE_DATA_DIR "."
#endif

namespace tmprl::world {

// ---------------------------------------------------------------------------------------------
// WorldSpec lookups

namespace {
template <class T>
int indexByName(const std::vector<T>& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}
}  // namespace

int WorldSpec::regionIndex(const std::string& n) const { return indexByName(regions, n); }
int WorldSpec::doorIndex(const std::string& n) const { return indexByName(doors, n); }
int WorldSpec::landmarkIndex(const std::string& n) const { return indexByName(landmarks, n); }

int WorldSpec::regionAt(const Vec2& p) const {
  for (std::size_t i = 0; i < regions.size(); ++i)
    if (pointInPolygon(p, regions[i].polygon)) return static_cast<int>(i);
  return -1;
}

std::pair<Vec2, Vec2> WorldSpec::bounds() const {
  Vec2 lo = Vec2::Constant(1e300), hi = Vec2::Constant(-1e300);
  auto grow = [&](const Vec2& p, double r) {
    lo = lo.cwiseMin(p - Vec2::Constant(r));
    hi = hi.cwiseMax(p + Vec2::Constant(r));
  };
  for (const auto& w : walls) {
    grow(w.from, w.thickness);
    grow(w.to, w.thickness);
  }
  for (const auto& r : regions)
    for (const auto& p : r.polygon) grow(p, 0.0);
  for (const auto& o : obstacles) grow(o.pose.position, std::max(o.radius, o.size.norm()));
  for (const auto& d : doors) grow(d.center, d.width);
  grow(start.position, robot.footprint_radius);
  if (lo.x() > hi.x()) return {Vec2::Zero(), Vec2::Zero()};
  return {lo, hi};
}

// ---------------------------------------------------------------------------------------------
// Parsing

namespace {

using yaml::Context;
using yaml::MapReader;
using yaml::indexPath;

// Paths in diagnostics for derived checks, which have no YAML node at hand any more.
struct Where {
  SourceLocation loc;
  std::string path;
};

struct Parsed {
  WorldSpec spec;
  // Region names per door as written, resolved after all regions are read.
  std::vector<std::array<std::pair<std::string, Where>, 2>> door_between;
  std::vector<std::map<std::string, std::pair<Pose2, Where>>> door_approach;
  std::vector<Where> door_where, region_where, landmark_where, wall_where;
  Where start_where;
  std::string start_landmark_name;
  std::optional<double> start_yaw;  ///< an explicit start yaw, overriding the landmark's
  /// Regions [0, map_regions) came from a map's annotations: one that no door reaches is a
  /// note, not an error (real floors have rooms whose doors nobody annotated).
  std::size_t map_regions = 0;
  std::map<std::string, std::vector<std::string>> map_connectivity;
  bool has_map_connectivity = false;
};

void readWalls(Context& ctx, const YAML::Node& list, double default_thickness, Parsed& p) {
  if (!list.IsSequence()) {
    ctx.error(list, "walls", "expected a list of walls");
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = indexPath("walls", i);
    const YAML::Node n = list[i];
    WallSpec w;
    w.thickness = default_thickness;
    w.where = ctx.at(n);
    bool explicit_thickness = false;
    if (n.IsSequence()) {
      auto v = yaml::toNumbers(ctx, n, path, 4);
      if (!v) continue;
      w.from = Vec2((*v)[0], (*v)[1]);
      w.to = Vec2((*v)[2], (*v)[3]);
    } else {
      MapReader r(ctx, n, path);
      if (!r.valid()) continue;
      const YAML::Node from = r.require("from"), to = r.require("to");
      auto a = from.IsDefined() ? yaml::toVec2(ctx, from, r.pathOf("from")) : std::nullopt;
      auto b = to.IsDefined() ? yaml::toVec2(ctx, to, r.pathOf("to")) : std::nullopt;
      explicit_thickness = r.has("thickness");
      r.readPositive("thickness", w.thickness);
      r.finish();
      if (!a || !b) continue;
      w.from = *a;
      w.to = *b;
    }
    // from == to is a square pillar, but only when its size is written out: in the short
    // form it is far more likely a typo.
    if ((w.to - w.from).norm() < 1e-6 && !explicit_thickness) {
      ctx.error(n, path, "wall has zero length (write {from, to, thickness} for a square pillar)");
      continue;
    }
    p.spec.walls.push_back(w);
    p.wall_where.push_back({w.where, path});
  }
}

void readObstacles(Context& ctx, const YAML::Node& list, Parsed& p) {
  if (!list.IsSequence()) {
    ctx.error(list, "obstacles", "expected a list of obstacles");
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = indexPath("obstacles", i);
    MapReader r(ctx, list[i], path);
    if (!r.valid()) continue;
    ObstacleSpec o;
    o.where = r.where();
    o.name = "obstacle" + std::to_string(i);
    r.read("name", o.name);
    const bool is_box = r.has("box"), is_cyl = r.has("cylinder");
    if (is_box == is_cyl) {
      r.get("box");
      r.get("cylinder");
      ctx.error(r.node(), path, "an obstacle needs exactly one of 'box' or 'cylinder'");
      r.finish();
      continue;
    }
    MapReader s(ctx, r.get(is_box ? "box" : "cylinder"), r.pathOf(is_box ? "box" : "cylinder"));
    if (s.valid()) {
      const YAML::Node c = s.require("center");
      if (c.IsDefined())
        if (auto v = yaml::toVec2(ctx, c, s.pathOf("center"))) o.pose.position = *v;
      if (is_box) {
        o.shape = ObstacleSpec::Shape::Box;
        const YAML::Node sz = s.require("size");
        if (sz.IsDefined())
          if (auto v = yaml::toVec2(ctx, sz, s.pathOf("size"))) {
            if (v->minCoeff() <= 0.0) ctx.error(sz, s.pathOf("size"), "sizes must be > 0");
            else o.size = *v;
          }
        double yaw_deg = 0.0;
        s.read("yaw", yaw_deg);
        o.pose.yaw = wrapAngle(degToRad(yaw_deg));
      } else {
        o.shape = ObstacleSpec::Shape::Cylinder;
        s.readPositive("radius", o.radius, yaml::Key::Required);
      }
      s.finish();
    }
    r.finish();
    p.spec.obstacles.push_back(o);
  }
}

void readRegions(Context& ctx, const YAML::Node& list, Parsed& p) {
  if (!list.IsSequence()) {
    ctx.error(list, "regions", "expected a list of regions");
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = indexPath("regions", i);
    MapReader r(ctx, list[i], path);
    if (!r.valid()) continue;
    RegionSpec reg;
    reg.where = r.where();
    r.read("name", reg.name, yaml::Key::Required);
    r.read("kind", reg.kind);
    if (reg.kind != "room" && reg.kind != "corridor")
      ctx.error(r.get("kind"), r.pathOf("kind"), "kind must be 'room' or 'corridor'");
    const bool has_rect = r.has("rect"), has_poly = r.has("polygon");
    if (has_rect == has_poly) {
      r.get("rect");
      r.get("polygon");
      ctx.error(r.node(), path, "a region needs exactly one of 'rect' or 'polygon'");
    } else if (has_rect) {
      const YAML::Node rn = r.get("rect");
      if (auto v = yaml::toNumbers(ctx, rn, r.pathOf("rect"), 4)) {
        const double x0 = (*v)[0], y0 = (*v)[1], x1 = (*v)[2], y1 = (*v)[3];
        if (x1 <= x0 || y1 <= y0)
          ctx.error(rn, r.pathOf("rect"), "rect is [xmin, ymin, xmax, ymax] with xmax > xmin and ymax > ymin");
        else
          reg.polygon = {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
      }
    } else {
      const YAML::Node pn = r.get("polygon");
      if (auto poly = yaml::toPolygon(ctx, pn, r.pathOf("polygon"))) {
        if (poly->size() < 3) ctx.error(pn, r.pathOf("polygon"), "a polygon needs at least 3 points");
        else if (std::abs(signedArea(*poly)) < 1e-6) ctx.error(pn, r.pathOf("polygon"), "polygon has zero area");
        else if (selfIntersects(*poly)) ctx.error(pn, r.pathOf("polygon"), "polygon crosses itself");
        else {
          reg.polygon = *poly;
          if (signedArea(reg.polygon) < 0) std::reverse(reg.polygon.begin(), reg.polygon.end());
        }
      }
    }
    r.finish();
    if (reg.name.empty() || reg.polygon.empty()) continue;
    if (p.spec.regionIndex(reg.name) >= 0) {
      ctx.error(r.get("name"), r.pathOf("name"), "duplicate region name '" + reg.name + "'");
      continue;
    }
    p.spec.regions.push_back(reg);
    p.region_where.push_back({reg.where, path});
  }
}

void readOpenTime(Context& ctx, const YAML::Node& n, const std::string& path, OpenTimeSpec& out) {
  if (n.IsScalar()) {
    if (n.Scalar() == "never") {
      out.never = true;
      return;
    }
    ctx.error(n, path, "expected 'never' or {mean: seconds, stddev: seconds}");
    return;
  }
  MapReader r(ctx, n, path);
  if (!r.valid()) return;
  r.readNonNegative("mean", out.mean, yaml::Key::Required);
  r.readNonNegative("stddev", out.stddev, yaml::Key::Required);
  r.finish();
}

void readDoors(Context& ctx, const YAML::Node& list, Parsed& p) {
  if (!list.IsSequence()) {
    ctx.error(list, "doors", "expected a list of doors");
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = indexPath("doors", i);
    MapReader r(ctx, list[i], path);
    if (!r.valid()) continue;
    DoorSpec d;
    d.where = r.where();
    r.read("name", d.name, yaml::Key::Required);
    if (const YAML::Node c = r.require("center"); c.IsDefined())
      if (auto v = yaml::toVec2(ctx, c, r.pathOf("center"))) d.center = *v;
    double yaw_deg = 0.0;
    r.read("yaw", yaw_deg, yaml::Key::Required);
    d.yaw = wrapAngle(degToRad(yaw_deg));
    r.readPositive("width", d.width);
    r.readPositive("thickness", d.thickness);
    if (d.thickness >= d.width) ctx.error(r.node(), path, "door thickness must be below its width");

    std::array<std::pair<std::string, Where>, 2> between;
    if (const YAML::Node b = r.require("between"); b.IsDefined()) {
      if (!b.IsSequence() || b.size() != 2) {
        ctx.error(b, r.pathOf("between"), "expected [region, region]");
      } else {
        for (std::size_t k = 0; k < 2; ++k)
          if (auto s = yaml::toString(ctx, b[k], indexPath(r.pathOf("between"), k)))
            between[k] = {*s, {ctx.at(b[k]), indexPath(r.pathOf("between"), k)}};
      }
    }
    std::map<std::string, std::pair<Pose2, Where>> approach;
    if (const YAML::Node a = r.get("approach"); a.IsDefined()) {
      MapReader ar(ctx, a, r.pathOf("approach"));
      if (ar.valid())
        for (const auto& kv : a) {
          const std::string key = kv.first.Scalar();
          if (auto pose = yaml::toPose(ctx, ar.get(key), ar.pathOf(key), yaml::Yaw::Required))
            approach[key] = {*pose, {ctx.at(kv.second), ar.pathOf(key)}};
        }
    }
    if (const YAML::Node o = r.require("open_time"); o.IsDefined())
      readOpenTime(ctx, o, r.pathOf("open_time"), d.open_time);
    r.finish();
    if (d.name.empty()) continue;
    if (p.spec.doorIndex(d.name) >= 0) {
      ctx.error(r.get("name"), r.pathOf("name"), "duplicate door name '" + d.name + "'");
      continue;
    }
    p.spec.doors.push_back(d);
    p.door_between.push_back(between);
    p.door_approach.push_back(approach);
    p.door_where.push_back({d.where, path});
  }
}

void readLandmarks(Context& ctx, const YAML::Node& list, Parsed& p) {
  if (!list.IsSequence()) {
    ctx.error(list, "landmarks", "expected a list of landmarks");
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = indexPath("landmarks", i);
    MapReader r(ctx, list[i], path);
    if (!r.valid()) continue;
    LandmarkSpec l;
    l.where = r.where();
    r.read("name", l.name, yaml::Key::Required);
    bool ok = false;
    if (const YAML::Node pn = r.require("pose"); pn.IsDefined())
      if (auto pose = yaml::toPose(ctx, pn, r.pathOf("pose"), yaml::Yaw::Optional)) {
        l.pose = *pose;
        ok = true;
      }
    r.finish();
    if (l.name.empty() || !ok) continue;
    if (p.spec.landmarkIndex(l.name) >= 0 || p.spec.doorIndex(l.name) >= 0) {
      ctx.error(r.get("name"), r.pathOf("name"),
                "duplicate name '" + l.name + "' (landmarks and doors share one namespace)");
      continue;
    }
    p.spec.landmarks.push_back(l);
    p.landmark_where.push_back({l.where, path});
  }
}

// BWI's corner points mark a doorway's edges only roughly: on 3NE they fall up to a few cells
// short of the raster wall. Each end moves outwards along the door's line to the first blocked
// cell, at most kDoorSnap, and then one cell into it, so that the door closes its doorway. An
// end with no wall within reach stays where it was, and validation reports the door.
const double kDoorSnap = 0.5;  // metres

std::pair<Vec2, Vec2> spanDoorway(const OccupancyMap& map, const Vec2& a, const Vec2& b) {
  const Vec2 u = (b - a).normalized();
  auto reach = [&](const Vec2& end, const Vec2& out) {
    const double step = 0.25 * map.resolution;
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

// `map:` — static geometry from a ROS map_server map, with BWI annotations (docs/real-maps.md).
// Its walls, regions, doors and landmarks come first; the world file's own are added after.
void readMap(Context& ctx, const YAML::Node& n, const std::filesystem::path& base_dir, Parsed& p) {
  MapReader r(ctx, n, "map");
  if (!r.valid()) return;
  std::string file, doors, locations, objects, connectivity;
  r.read("file", file, yaml::Key::Required);
  r.read("doors", doors);
  r.read("locations", locations);
  r.read("objects", objects);
  r.read("connectivity", connectivity);
  OpenTimeSpec default_open;
  if (const YAML::Node o = r.get("open_time"); o.IsDefined()) readOpenTime(ctx, o, "map.open_time", default_open);
  std::map<std::string, std::pair<OpenTimeSpec, Where>> open_times;
  if (const YAML::Node o = r.get("open_times"); o.IsDefined()) {
    MapReader orr(ctx, o, "map.open_times");
    if (orr.valid())
      for (const auto& kv : o) {
        const std::string key = kv.first.Scalar();
        OpenTimeSpec spec = default_open;
        readOpenTime(ctx, orr.get(key), orr.pathOf(key), spec);
        open_times[key] = {spec, {ctx.at(kv.first), orr.pathOf(key)}};
      }
  }
  std::vector<std::pair<std::string, Where>> corridors;
  if (const YAML::Node c = r.get("corridors"); c.IsDefined()) {
    if (!c.IsSequence()) ctx.error(c, "map.corridors", "expected a list of region names");
    else
      for (std::size_t i = 0; i < c.size(); ++i)
        if (auto s = yaml::toString(ctx, c[i], indexPath("map.corridors", i)))
          corridors.push_back({*s, {ctx.at(c[i]), indexPath("map.corridors", i)}});
  }
  r.finish();
  if (ctx.failed() || file.empty()) return;

  // Each file reports its own file:line:col; gather them all before giving up.
  auto collect = [&](const LoadError& e) {
    for (const auto& d : e.diagnostics()) ctx.diagnostics().push_back(d);
  };
  OccupancyMap map;
  try {
    map = loadOccupancyMap(base_dir / file);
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
    if (!locations.empty())
      for (auto& mr : loadMapRegions(base_dir / locations, map)) {
        RegionSpec reg;
        reg.name = mr.name;
        reg.polygon = mr.polygon;
        reg.where = mr.where;
        if (mr.repaired)
          s.notes.push_back("region '" + mr.name + "': its polygon in " + locations +
                            " crosses itself; its convex hull is used");
        s.regions.push_back(reg);
        p.region_where.push_back({mr.where, "region '" + mr.name + "'"});
      }
  } catch (const LoadError& e) {
    collect(e);
  }
  p.map_regions = s.regions.size();
  for (const auto& [name, where] : corridors) {
    const int i = s.regionIndex(name);
    if (i < 0) ctx.error(where.loc, where.path, "corridor names unknown region '" + name + "'");
    else s.regions[i].kind = "corridor";
  }
  try {
    if (!doors.empty())
      for (const auto& md : loadMapDoors(base_dir / doors)) {
        DoorSpec d;
        d.name = md.name;
        d.where = md.where;
        const auto [end1, end2] = spanDoorway(map, md.corner1, md.corner2);
        const Vec2 span = end2 - end1;
        d.center = 0.5 * (end1 + end2);
        d.yaw = std::atan2(span.y(), span.x());
        d.width = span.norm();
        if (auto it = open_times.find(d.name); it != open_times.end()) d.open_time = it->second.first;
        else d.open_time = default_open;
        std::array<std::pair<std::string, Where>, 2> between;
        std::map<std::string, std::pair<Pose2, Where>> approach;
        for (int k = 0; k < 2; ++k) {
          const auto& [from, pose] = md.approach[k];
          const Where w{md.approach_where[k], "door '" + md.name + "' approach from " + from};
          between[k] = {from, w};
          // Our approach pose faces the door; BWI's yaw is the heading after passing through.
          const Vec2 face = d.center - pose.position;
          approach[from] = {Pose2{pose.position, std::atan2(face.y(), face.x())}, w};
        }
        s.doors.push_back(d);
        p.door_between.push_back(between);
        p.door_approach.push_back(approach);
        p.door_where.push_back({d.where, "door '" + d.name + "'"});
      }
  } catch (const LoadError& e) {
    collect(e);
  }
  for (const auto& [name, ow] : open_times)
    if (s.doorIndex(name) < 0) ctx.error(ow.second.loc, ow.second.path, "open time for unknown door '" + name + "'");
  try {
    if (!objects.empty())
      for (const auto& ml : loadMapLandmarks(base_dir / objects)) {
        LandmarkSpec l;
        l.name = ml.name;
        l.pose = ml.pose;
        l.where = ml.where;
        s.landmarks.push_back(l);
        p.landmark_where.push_back({ml.where, "object '" + ml.name + "'"});
      }
  } catch (const LoadError& e) {
    collect(e);
  }
  try {
    if (!connectivity.empty()) {
      p.map_connectivity = loadMapConnectivity(base_dir / connectivity);
      p.has_map_connectivity = true;
    }
  } catch (const LoadError& e) {
    collect(e);
  }
}

void readStart(Context& ctx, const YAML::Node& n, Parsed& p) {
  MapReader r(ctx, n, "start");
  if (!r.valid()) return;
  p.start_where = {r.where(), "start"};
  const bool by_landmark = r.has("landmark"), by_pose = r.has("pose");
  if (by_landmark == by_pose) {
    r.get("landmark");
    r.get("pose");
    ctx.error(n, "start", "start needs exactly one of 'landmark' or 'pose'");
  } else if (by_landmark) {
    r.read("landmark", p.start_landmark_name, yaml::Key::Required);
    p.start_where = {ctx.at(r.get("landmark")), "start.landmark"};
  } else if (auto pose = yaml::toPose(ctx, r.get("pose"), "start.pose", yaml::Yaw::Optional)) {
    p.spec.start = *pose;
  }
  if (const YAML::Node y = r.get("yaw"); y.IsDefined())
    if (auto deg = yaml::toDouble(ctx, y, "start.yaw")) p.start_yaw = wrapAngle(degToRad(*deg));
  r.finish();
}

// ---------------------------------------------------------------------------------------------
// Geometric validation

// Distance from p to the nearest wall box (0 inside).
double distanceToWalls(const WorldSpec& spec, const Vec2& p, int* which = nullptr) {
  double best = 1e300;
  for (std::size_t i = 0; i < spec.walls.size(); ++i) {
    const auto& w = spec.walls[i];
    const double dist = distanceToRect(p, w.center(), w.axis(), w.halfLength(), w.halfWidth());
    if (dist < best) {
      best = dist;
      if (which) *which = static_cast<int>(i);
    }
  }
  return best;
}

double distanceToObstacles(const WorldSpec& spec, const Vec2& p) {
  double best = 1e300;
  for (const auto& o : spec.obstacles) {
    const double d = o.shape == ObstacleSpec::Shape::Box
                         ? distanceToRect(p, o.pose.position, o.pose.heading(), 0.5 * o.size.x(), 0.5 * o.size.y())
                         : std::max(0.0, (p - o.pose.position).norm() - o.radius);
    best = std::min(best, d);
  }
  return best;
}

std::string fmtNum(double v) { return shortNumber(v, 3); }

// A pose the robot must be able to stand at: inside a region and clear of walls and obstacles.
void checkStandable(std::vector<Diagnostic>& out, const WorldSpec& spec, const Vec2& p, const Where& w,
                    const std::string& what) {
  const double r = spec.robot.footprint_radius;
  const double dw = distanceToWalls(spec, p), dob = distanceToObstacles(spec, p);
  if (std::min(dw, dob) < r)
    out.push_back({w.loc, what + " is " + fmtNum(std::min(dw, dob)) + " m from an obstacle, closer than the robot's radius " + fmtNum(r) + " m", w.path});
}

const double kDoorInWallTolerance = 0.05;  // metres between a door's end and its wall

void resolveDoors(std::vector<Diagnostic>& out, Parsed& p) {
  WorldSpec& s = p.spec;
  const double approach_distance = std::max(0.75, s.robot.footprint_radius + 0.4);
  for (std::size_t i = 0; i < s.doors.size(); ++i) {
    DoorSpec& d = s.doors[i];
    const Where& dw = p.door_where[i];
    bool ok = true;
    for (int k = 0; k < 2; ++k) {
      const auto& [name, where] = p.door_between[i][k];
      if (name.empty()) { ok = false; continue; }
      d.regions[k] = s.regionIndex(name);
      if (d.regions[k] < 0) {
        out.push_back({where.loc, "door '" + d.name + "' names unknown region '" + name + "'", where.path});
        ok = false;
      }
    }
    if (ok && d.regions[0] == d.regions[1]) {
      out.push_back({p.door_between[i][1].second.loc, "door '" + d.name + "' joins region '" +
                     s.regions[d.regions[0]].name + "' to itself", p.door_between[i][1].second.path});
      ok = false;
    }
    // A door sits in a wall: both of its ends touch a wall, and its middle is a gap.
    const Vec2 half = 0.5 * d.width * d.axis();
    for (const Vec2& end : {Vec2(d.center - half), Vec2(d.center + half)}) {
      if (distanceToWalls(s, end) > kDoorInWallTolerance) {
        out.push_back({dw.loc, "door '" + d.name + "' does not sit in a wall: its end at (" + fmtNum(end.x()) +
                       ", " + fmtNum(end.y()) + ") touches no wall", dw.path});
        ok = false;
        break;
      }
    }
    if (distanceToWalls(s, d.center) < 1e-9) {
      out.push_back({dw.loc, "door '" + d.name + "' is inside a wall; leave a gap in the wall for the doorway", dw.path});
      ok = false;
    }
    if (!ok) continue;
    for (const auto& [name, pw] : p.door_approach[i]) {
      if (s.regionIndex(name) < 0 || d.sideOf(s.regionIndex(name)) < 0)
        out.push_back({pw.second.loc, "approach pose for '" + name + "', which door '" + d.name + "' does not join",
                       pw.second.path});
    }
    for (int k = 0; k < 2; ++k) {
      const std::string& rname = s.regions[d.regions[k]].name;
      const auto it = p.door_approach[i].find(rname);
      Where where = dw;
      if (it != p.door_approach[i].end()) {
        d.approach[k] = it->second.first;
        where = it->second.second;
      } else {
        // Derive: in front of the doorway on this region's side, facing the door.
        bool placed = false;
        for (double sgn : {1.0, -1.0}) {
          const Vec2 c = d.center + sgn * approach_distance * d.normal();
          if (pointInPolygon(c, s.regions[d.regions[k]].polygon)) {
            const Vec2 face = d.center - c;
            d.approach[k] = Pose2{c, std::atan2(face.y(), face.x())};
            placed = true;
            break;
          }
        }
        if (!placed) {
          out.push_back({dw.loc, "cannot place an approach pose for door '" + d.name + "' in region '" + rname +
                         "': neither side of the doorway is in it; give approach: {" + rname + ": [x, y, yaw]}", dw.path});
          continue;
        }
      }
      if (!pointInPolygon(d.approach[k].position, s.regions[d.regions[k]].polygon))
        out.push_back({where.loc, "approach pose of door '" + d.name + "' for region '" + rname + "' is not inside that region", where.path});
      else
        checkStandable(out, s, d.approach[k].position, where, "approach pose of door '" + d.name + "' for '" + rname + "'");
    }
  }
}

void checkRegions(std::vector<Diagnostic>& out, Parsed& p) {
  WorldSpec& s = p.spec;
  if (s.regions.empty()) return;
  const double res = 0.05;
  // Region ownership of each cell, to find overlaps.
  GridMap grid = rasterize(s, Doorways::Closed, res, 0.75 * res);
  std::vector<int> owner(grid.blocked.size(), -1);
  std::map<std::pair<int, int>, int> overlap_cells;
  std::vector<std::vector<int>> cells_of(s.regions.size());
  for (std::size_t r = 0; r < s.regions.size(); ++r) {
    auto [lo, hi] = bounds(s.regions[r].polygon);
    const int x0 = std::max(0, static_cast<int>((lo.x() - grid.origin.x()) / res) - 1);
    const int y0 = std::max(0, static_cast<int>((lo.y() - grid.origin.y()) / res) - 1);
    const int x1 = std::min(grid.width - 1, static_cast<int>((hi.x() - grid.origin.x()) / res) + 1);
    const int y1 = std::min(grid.height - 1, static_cast<int>((hi.y() - grid.origin.y()) / res) + 1);
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix) {
        if (!pointInPolygon(grid.cellCenter(ix, iy), s.regions[r].polygon)) continue;
        const int c = grid.index(ix, iy);
        if (owner[c] >= 0) ++overlap_cells[{owner[c], static_cast<int>(r)}];
        else owner[c] = static_cast<int>(r);
        cells_of[r].push_back(c);
      }
  }
  const int kMinOverlapCells = 4;  // 0.01 m^2; below that, shared edges on cell centres
  for (const auto& [pair, count] : overlap_cells)
    if (count >= kMinOverlapCells)
      out.push_back({p.region_where[pair.second].loc, "region '" + s.regions[pair.second].name + "' overlaps region '" +
                     s.regions[pair.first].name + "' (" + fmtNum(count * res * res) + " m^2)", p.region_where[pair.second].path});

  // Doors closed: which regions connect without a door. A region must be one piece.
  std::vector<int> closed;
  labelComponents(grid, closed);
  s.region_component.assign(s.regions.size(), -1);
  for (std::size_t r = 0; r < s.regions.size(); ++r) {
    std::map<int, int> votes;
    int free_cells = 0;
    for (int c : cells_of[r])
      if (closed[c] >= 0) {
        ++votes[closed[c]];
        ++free_cells;
      }
    if (free_cells == 0) {
      out.push_back({p.region_where[r].loc, "region '" + s.regions[r].name + "' has no free space", p.region_where[r].path});
      continue;
    }
    auto best = std::max_element(votes.begin(), votes.end(),
                                 [](const auto& a, const auto& b) { return a.second < b.second; });
    s.region_component[r] = best->first;
    // Pieces smaller than the robot's footprint are slivers by a wall, not separate rooms.
    const double min_piece = kPi * s.robot.footprint_radius * s.robot.footprint_radius / (res * res);
    for (const auto& [comp, n] : votes)
      if (comp != best->first && n >= min_piece) {
        out.push_back({p.region_where[r].loc, "region '" + s.regions[r].name +
                       "' is split by walls into parts that only a door could join; split it into two regions",
                       p.region_where[r].path});
        break;
      }
  }
  // Doors open: every region must be reachable from the start.
  GridMap open_grid = rasterize(s, Doorways::Open, res, 0.75 * res);
  std::vector<int> open;
  labelComponents(open_grid, open);
  const int sx = static_cast<int>((s.start.position.x() - grid.origin.x()) / res);
  const int sy = static_cast<int>((s.start.position.y() - grid.origin.y()) / res);
  if (!open_grid.contains(sx, sy) || open[open_grid.index(sx, sy)] < 0) return;  // start already reported
  const int start_comp = open[open_grid.index(sx, sy)];
  for (std::size_t r = 0; r < s.regions.size(); ++r) {
    if (s.region_component[r] < 0) continue;
    const bool reached = std::any_of(cells_of[r].begin(), cells_of[r].end(),
                                     [&](int c) { return open[c] == start_comp; });
    if (reached) continue;
    if (r < p.map_regions)
      s.notes.push_back("map region '" + s.regions[r].name + "' is unreachable from the start, even with every door open");
    else
      out.push_back({p.region_where[r].loc, "region '" + s.regions[r].name + "' is unreachable from the start, even with every door open",
                     p.region_where[r].path});
  }
}

void validate(Parsed& p, std::vector<Diagnostic>& out) {
  WorldSpec& s = p.spec;
  // Landmarks and the start.
  for (std::size_t i = 0; i < s.landmarks.size(); ++i) {
    auto& l = s.landmarks[i];
    l.region = s.regionAt(l.pose.position);
    if (l.region < 0)
      out.push_back({p.landmark_where[i].loc, "landmark '" + l.name + "' is not inside any region", p.landmark_where[i].path});
    else
      checkStandable(out, s, l.pose.position, p.landmark_where[i], "landmark '" + l.name + "'");
  }
  if (!p.start_landmark_name.empty()) {
    // A landmark start stands where the landmark does, which was checked above.
    s.start_landmark = s.landmarkIndex(p.start_landmark_name);
    if (s.start_landmark < 0) {
      out.push_back({p.start_where.loc, "start names unknown landmark '" + p.start_landmark_name + "'",
                     p.start_where.path});
    } else {
      const Pose2& at = s.landmarks[s.start_landmark].pose;
      s.start = Pose2{at.position, p.start_yaw.value_or(at.yaw)};
    }
  } else {
    if (p.start_yaw) s.start.yaw = *p.start_yaw;
    if (s.regionAt(s.start.position) < 0)
      out.push_back({p.start_where.loc, "start pose is not inside any region", p.start_where.path});
    else
      checkStandable(out, s, s.start.position, p.start_where, "start pose");
  }
  resolveDoors(out, p);
  checkRegions(out, p);
  if (p.has_map_connectivity && out.empty())
    for (auto& line : compareConnectivity(s, p.map_connectivity)) s.notes.push_back(std::move(line));
}

Parsed parse(Context& ctx, const YAML::Node& root, const std::filesystem::path& base_dir,
             const std::string& file_name) {
  Parsed p;
  p.spec.source_file = file_name;
  p.spec.name = std::filesystem::path(file_name).stem().string();
  MapReader r(ctx, root, "");
  if (!r.valid()) return p;
  r.read("name", p.spec.name);
  if (const YAML::Node robot = r.get("robot"); robot.IsDefined()) {
    if (robot.IsScalar()) {
      const std::filesystem::path model = base_dir / robot.Scalar();
      try {
        p.spec.robot = loadRobotModel(model);
      } catch (const LoadError& e) {
        for (const auto& d : e.diagnostics()) ctx.diagnostics().push_back(d);
        ctx.error(robot, "robot", "cannot load robot model '" + model.string() + "'");
      }
    } else {
      readRobotModel(ctx, robot, p.spec.robot, "robot");
    }
  }
  r.readPositive("wall_height", p.spec.wall_height);
  double wall_thickness = 0.1;
  r.readPositive("wall_thickness", wall_thickness);
  if (const YAML::Node m = r.get("map"); m.IsDefined()) readMap(ctx, m, base_dir, p);
  const bool has_map = r.has("map");
  if (const YAML::Node w = has_map ? r.get("walls") : r.require("walls"); w.IsDefined())
    readWalls(ctx, w, wall_thickness, p);
  if (const YAML::Node o = r.get("obstacles"); o.IsDefined()) readObstacles(ctx, o, p);
  if (const YAML::Node g = has_map ? r.get("regions") : r.require("regions"); g.IsDefined())
    readRegions(ctx, g, p);
  if (const YAML::Node d = r.get("doors"); d.IsDefined()) readDoors(ctx, d, p);
  if (const YAML::Node l = r.get("landmarks"); l.IsDefined()) readLandmarks(ctx, l, p);
  if (const YAML::Node st = r.require("start"); st.IsDefined()) readStart(ctx, st, p);
  r.finish();
  return p;
}

}  // namespace

WorldSpec parseWorld(const std::string& text, const std::string& file_name,
                     const std::filesystem::path& base_dir) {
  Context ctx(file_name);
  YAML::Node root = ctx.parse(text);
  ctx.throwIfFailed();
  Parsed p = parse(ctx, root, base_dir, file_name);
  // Geometry is only checked on a structurally sound file, so that one typo gives one error.
  ctx.throwIfFailed();
  validate(p, ctx.diagnostics());
  ctx.throwIfFailed();
  return p.spec;
}

WorldSpec loadWorld(const std::filesystem::path& file) {
  std::string text;
  if (std::string why = readInputFile(file, "world file", text); !why.empty())
    throw LoadError({Diagnostic{{file.string(), 0, 0}, why, ""}});
  return parseWorld(text, file.string(), file.parent_path());
}

void validateWorld(WorldSpec& spec) {
  Parsed p;
  p.spec = std::move(spec);
  const Where none{{p.spec.source_file, 0, 0}, ""};
  p.region_where.assign(p.spec.regions.size(), none);
  p.landmark_where.assign(p.spec.landmarks.size(), none);
  p.door_where.assign(p.spec.doors.size(), none);
  p.start_where = {none.loc, "start"};
  for (const auto& d : p.spec.doors) {
    std::array<std::pair<std::string, Where>, 2> between;
    for (int k = 0; k < 2; ++k) between[k] = {p.spec.regions.at(d.regions[k]).name, none};
    p.door_between.push_back(between);
    std::map<std::string, std::pair<Pose2, Where>> approach;
    for (int k = 0; k < 2; ++k) approach[p.spec.regions[d.regions[k]].name] = {d.approach[k], none};
    p.door_approach.push_back(approach);
  }
  if (p.spec.start_landmark >= 0) p.start_landmark_name = p.spec.landmarks[p.spec.start_landmark].name;
  std::vector<Diagnostic> out;
  validate(p, out);
  if (!out.empty()) throw LoadError(out);
  spec = std::move(p.spec);
}

namespace {
std::vector<std::filesystem::path> dataRoots() {
  std::vector<std::filesystem::path> roots;
  if (const char* env = std::getenv("TMPRL_DATA_DIR")) roots.emplace_back(env);
  roots.emplace_back(TMPRL_SOURCE_DATA_DIR);
  return roots;
}
}  // namespace

std::vector<std::filesystem::path> worldFiles() {
  namespace fs = std::filesystem;
  std::vector<fs::path> out;
  for (const auto& root : dataRoots()) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(root / "worlds", ec))
      if (entry.path().extension() == ".yaml") out.push_back(entry.path());
    if (!out.empty()) break;
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::filesystem::path resolveWorldPath(const std::string& name_or_path) {
  namespace fs = std::filesystem;
  if (fs::exists(name_or_path)) return name_or_path;
  for (const auto& root : dataRoots()) {
    for (const fs::path& c : {root / "worlds" / name_or_path, root / "worlds" / (name_or_path + ".yaml")})
      if (fs::exists(c)) return c;
  }
  return name_or_path;  // loadWorld reports that it cannot be opened
}

}  // namespace tmprl::world
