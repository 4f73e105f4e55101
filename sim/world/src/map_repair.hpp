#pragma once
// Repairs of hand-annotated maps (docs/real-maps.md, "Repairs"), private to tmprl::world. A
// world's `map: {repair: true}` (what `tmprl import-ros` writes unless --strict) runs them in
// map_section.cpp, in this order: painted doors are cut into the raster, door ends snap to their
// walls, regions lose their overlaps and split into their parts, approach poses leave clutter.
// Each rule fires only where the strict reading reports an error, so a map that loads strictly
// loads to the same world with repairs on. Every change is a RepairNote.

#include <optional>
#include <string>
#include <vector>

#include "tmprl/world/ros_map.hpp"
#include "world_parse.hpp"

namespace tmprl::world::repair {

constexpr double kDoorSnap = 0.5;        ///< m an end moves to its wall in the strict reading (3NE needs it)
constexpr double kDoorSnapRepair = 1.5;  ///< m it may move as a repair; beyond, the door is dropped
constexpr double kPaintedWall = 0.6;  ///< m a painted doorway's wall reaches at most, each side of its line
constexpr double kApproachSearch = 1.5;  ///< m an approach pose moves at most along its door's normal
/// m of clearance beyond the robot's radius that a moved approach pose keeps. The motion
/// planner keeps 8 cm beyond the radius along its paths, and the robot stops within its goal
/// tolerance of a pose: at the bare radius a pose is one the robot can stand at but hardly
/// plan away from (seen on the corpus's cabinet with 10 cm: an explored episode found no path).
constexpr double kApproachMargin = 0.2;

/// How far one end of a door moves outwards along its line, in steps of a quarter cell, to the
/// first blocked cell, at most `limit` metres; nullopt when no wall is within reach. The end
/// then goes one cell further, into the wall, so that the door closes its doorway.
std::optional<double> snapDistance(const OccupancyMap& map, const Vec2& end, const Vec2& outwards,
                                   double limit);

/// Cuts the doorway of each door painted into the raster as wall (the cell of its middle is
/// blocked): every blocked cell whose centre lies between its corners, through the wall's
/// thickness on both sides of the door's line. A blob thicker than kPaintedWall is no wall and
/// is left alone (the strict error stands).
void cutPaintedDoors(OccupancyMap& map, const std::vector<MapDoor>& doors, std::vector<RepairNote>& notes);

/// What became of the map's regions: the parts each annotated region was split into.
class RegionParts {
 public:
  /// The part of annotated region `name` that contains `p` (the name itself when the region
  /// was not split, or when no part contains p).
  std::string partAt(const WorldSpec& spec, const std::string& name, const Vec2& p) const;
  void add(const std::string& name, std::vector<std::string> parts) {
    parts_.push_back({name, std::move(parts)});
  }
  /// Whether annotated region `name` was dropped (it held no free space).
  bool dropped(const std::string& name) const {
    for (const auto& [old, parts] : parts_)
      if (old == name && parts.empty()) return true;
    return false;
  }

 private:
  std::vector<std::pair<std::string, std::vector<std::string>>> parts_;
};

/// Over the map's regions [0, p.map_regions), with the map's walls and doors (closed) in
/// p.spec: a reported overlap goes cell by cell to one region (free space to the region that
/// owns most of the room it lies in, wall to the smaller region), and a region that walls split
/// into pieces larger than the robot's footprint becomes one region per piece, and a region
/// with no free space at all is dropped. Reshaped regions follow the outline of their cells on
/// the validation raster.
RegionParts repairRegions(Parsed& p, std::vector<RepairNote>& notes);

/// Map doors [first_door, doors.size()) with an approach pose closer to an obstacle than the
/// robot's radius: the pose moves along the door's normal to the nearest pose within
/// kApproachSearch that is clear by the radius plus kApproachMargin, stays in its region and on
/// its side; without one, the side is
/// unreachable (p.door_unreachable) and the door is kept but not planned through.
void repairApproaches(Parsed& p, std::size_t first_door, std::vector<RepairNote>& notes);

/// A sentence on whether regions a and b are still joined, by open space or doors, once a door
/// between them is dropped; for the note that drops it.
std::string connectionAfterDrop(const Parsed& p, const std::string& a, const std::string& b);

}  // namespace tmprl::world::repair
