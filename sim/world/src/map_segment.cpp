#include "map_segment.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace tmprl::world {
namespace {

// Which map cells the annotated regions cover (cell centres inside their polygons).
std::vector<int> annotatedCells(const OccupancyMap& map, const WorldSpec& s, std::size_t regions) {
  std::vector<int> of(static_cast<std::size_t>(map.width) * map.height, -1);
  for (std::size_t r = 0; r < regions; ++r) {
    const auto [lo, hi] = bounds(s.regions[r].polygon);
    int c0, r0, c1, r1;
    if (!map.cellOf(lo.cwiseMax(map.origin), c0, r1)) continue;
    const Vec2 top(map.origin.x() + map.width * map.resolution - 1e-9,
                   map.origin.y() + map.height * map.resolution - 1e-9);
    map.cellOf(hi.cwiseMin(top), c1, r0);
    for (int row = r0; row <= r1; ++row)
      for (int col = c0; col <= c1; ++col)
        if (pointInPolygon(map.cellCenter(col, row), s.regions[r].polygon))
          of[static_cast<std::size_t>(row) * map.width + col] = static_cast<int>(r);
  }
  return of;
}

std::string at(const Vec2& p) {
  return "(" + shortNumber(p.x(), 4) + ", " + shortNumber(p.y(), 4) + ")";
}

}  // namespace

void readSegmentationKey(yaml::Context& ctx, yaml::MapReader& r, bool& on, SegmentationParams& params) {
  r.read("segment", on);
  const YAML::Node n = r.get("segmentation");
  if (!n.IsDefined()) return;
  yaml::MapReader s(ctx, n, r.pathOf("segmentation"));
  if (!s.valid()) return;
  s.readPositive("door_width_min", params.door_width_min);
  s.readPositive("door_width_max", params.door_width_max);
  s.readPositive("widening_ratio", params.widening_ratio);
  s.readNonNegative("widening_margin", params.widening_margin);
  s.readPositive("widening_reach", params.widening_reach);
  s.readNonNegative("core_area", params.core_area);
  s.readNonNegative("sideways_margin", params.sideways_margin);
  s.readPositive("wall_thickness_max", params.wall_thickness_max);
  s.readNonNegative("structure_area", params.structure_area);
  s.readNonNegative("speck_area", params.speck_area);
  s.readNonNegative("min_region_area", params.min_region_area);
  s.readNonNegative("min_piece_area", params.min_piece_area);
  s.readPositive("corridor_elongation", params.corridor_elongation);
  s.readNonNegative("corridor_min_length", params.corridor_min_length);
  s.finish();
  if (params.door_width_min > params.door_width_max)
    ctx.error(n, r.pathOf("segmentation"), "door_width_min is above door_width_max");
}

void addSegmentation(const OccupancyMap& map, const SegmentationParams& given, const DoorOpenTimes& open,
                     const std::vector<std::string>& exclude, std::vector<bool>& used, Parsed& p) {
  WorldSpec& s = p.spec;
  SegmentationParams params = given;
  params.robot_radius = s.robot.footprint_radius;
  SegmentationHints hints;
  hints.region_of_cell = annotatedCells(map, s, p.map_regions);
  for (std::size_t r = 0; r < p.map_regions; ++r) hints.regions.push_back(s.regions[r].name);
  for (std::size_t r = p.map_regions; r < s.regions.size(); ++r)
    hints.taken_names.push_back(s.regions[r].name);
  for (const auto& d : s.doors) {
    const Vec2 half = 0.5 * d.width * d.axis();
    hints.doors.push_back({d.center - half, d.center + half});
    hints.taken_names.push_back(d.name);
  }
  for (const auto& l : s.landmarks) hints.taken_names.push_back(l.name);
  const Segmentation seg = segmentMap(map, params, hints);

  auto excluded = [&](const std::string& name) {
    const auto it = std::find(exclude.begin(), exclude.end(), name);
    if (it == exclude.end()) return false;
    used[it - exclude.begin()] = true;
    return true;
  };
  const SourceLocation file{map.source_file, 0, 0};
  const int annotated = static_cast<int>(p.map_regions);
  auto regionName = [&](int i) {
    return i < annotated ? s.regions[i].name : seg.regions[i - annotated].name;
  };
  // A region is where the robot fits: room in the validation raster and a pose clear by its
  // radius (not a strip along a wall, not a fragment of free space in a blot of unknown cells).
  // The others are not regions, and their doors are no doors.
  std::set<std::string> thin;
  double thin_area = 0.0;
  for (const auto& sr : seg.regions)
    if (!sr.standable ||
        sr.open_cells * map.resolution * map.resolution < kPi * std::pow(s.robot.footprint_radius, 2)) {
      thin.insert(sr.name);
      thin_area += sr.area;
    }
  if (!thin.empty())
    s.notes.push_back(
        fmt::format("{} piece{} of free space too small or thin for the robot ({} m^2 in all) "
                    "{} no region{}",
                    thin.size(), thin.size() == 1 ? "" : "s", shortNumber(thin_area),
                    thin.size() == 1 ? "is" : "are", thin.size() == 1 ? "" : "s"));
  for (const auto& sr : seg.regions) {
    if (excluded(sr.name) || thin.count(sr.name)) continue;
    RegionSpec reg;
    reg.name = sr.name;
    reg.kind = sr.kind;
    reg.polygon = sr.polygon;
    reg.where = file;
    s.regions.push_back(reg);
    p.region_where.push_back({file, "region '" + sr.name + "' (segmented from the map)"});
  }
  for (const auto& sd : seg.doors) {
    if (excluded(sd.name) || excluded(regionName(sd.regions[0])) || excluded(regionName(sd.regions[1])) ||
        thin.count(regionName(sd.regions[0])) || thin.count(regionName(sd.regions[1])))
      continue;
    DoorSpec d;
    d.name = sd.name;
    d.where = file;
    const Vec2 span = sd.end[1] - sd.end[0];
    d.center = sd.center();
    d.yaw = std::atan2(span.y(), span.x());
    d.width = span.norm();
    open.applyTo(d);
    const Where w{file, "door '" + sd.name + "' (segmented from the map)"};
    std::array<std::pair<std::string, Where>, 2> between;
    std::map<std::string, std::pair<Pose2, Where>> approach;
    std::vector<std::pair<std::string, Where>> unreachable;
    bool placed = true;
    for (int k = 0; k < 2; ++k) {
      const std::string name = regionName(sd.regions[k]);
      between[k] = {name, w};
      if (sd.approach[k]) {
        approach[name] = {*sd.approach[k], w};
        continue;
      }
      // No clear pose on this side: the door is kept but never planned through from here; its
      // pose stands on the normal, inside the region, where the robot would have to stand.
      const Vec2 n(-std::sin(d.yaw), std::cos(d.yaw));
      const Polygon& poly = sd.regions[k] < annotated ? s.regions[sd.regions[k]].polygon
                                                      : seg.regions[sd.regions[k] - annotated].polygon;
      std::optional<Pose2> pose;
      for (double t = s.robot.footprint_radius; t <= 2.0 && !pose; t += map.resolution)
        for (double sign : {1.0, -1.0}) {
          const Vec2 q = d.center + sign * t * n;
          if (!pointInPolygon(q, poly)) continue;
          const Vec2 face = d.center - q;
          pose = Pose2{q, std::atan2(face.y(), face.x())};
          break;
        }
      if (!pose) {
        placed = false;
        break;
      }
      approach[name] = {*pose, w};
      unreachable.push_back({name, w});
    }
    if (!placed) {
      s.notes.push_back("door '" + sd.name + "' found at " + at(d.center) +
                        " is left out: one of its sides has no room to stand in");
      continue;
    }
    s.doors.push_back(d);
    p.door_where.push_back(w);
    p.door_between.push_back(between);
    p.door_approach.push_back(approach);
    p.door_unreachable.push_back(unreachable);
    p.door_swing.push_back({});  // the validation hangs the leaf where it has room
  }
  for (const auto& sr : seg.regions) {
    if (thin.count(sr.name) || s.landmarkIndex("in_" + sr.name) >= 0 || excluded(sr.name) ||
        excluded("in_" + sr.name))
      continue;
    LandmarkSpec l;
    l.name = "in_" + sr.name;
    l.pose = Pose2{sr.open_point, 0.0};
    l.where = file;
    s.landmarks.push_back(l);
    p.landmark_where.push_back({file, "landmark '" + l.name + "' (segmented from the map)"});
  }
  if (seg.start_region >= 0 && annotated == 0) p.suggested_start = "in_" + seg.regions[seg.start_region].name;
  p.map_regions = s.regions.size();
}

}  // namespace tmprl::world
