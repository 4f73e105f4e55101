#pragma once
// A `map:` key's segmentation (private to tmprl::world): the free space that the annotated
// regions leave uncovered becomes regions, doors and landmarks (docs/real-maps.md,
// "Segmentation"). map_section.cpp calls it once the annotations are placed and repaired.

#include <string>

#include "tmprl/world/ros_map.hpp"
#include "tmprl/world/segmentation.hpp"
#include "world_parse.hpp"

namespace tmprl::world {

/// `map.segment` and `map.segmentation` (the parameters, each key a SegmentationParams field
/// in its units). Reports bad values into ctx.
void readSegmentationKey(yaml::Context& ctx, yaml::MapReader& r, bool& on, SegmentationParams& params);

/// Segments `map` around the annotated regions [0, p.map_regions) and doors already in p, and
/// adds what it finds: a region per segment (named by kind and reading order), a door per
/// doorway (open times from `open`), and a landmark `in_<region>` at each region's most open
/// point where the robot fits. A side of a door with no clear pose is unreachable. Every
/// item's diagnostics point at the map file. Items named in `exclude` are left out (a region with
/// its doors and landmark), and their `used` flags set.
void addSegmentation(const OccupancyMap& map, const SegmentationParams& params, const DoorOpenTimes& open,
                     const std::vector<std::string>& exclude, std::vector<bool>& used, Parsed& p);

}  // namespace tmprl::world
