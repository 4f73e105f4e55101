#pragma once
// Room segmentation of an occupancy map: its free space cut into rooms and corridors at the
// doorways, each doorway a door. See docs/real-maps.md, "Segmentation".
//
// The method is Thrun's critical lines (S. Thrun, "Learning metric-topological maps for indoor
// mobile robot navigation", Artificial Intelligence 99(1), 1998), the Voronoi method that
// Bormann et al. found best of four ("Room segmentation: survey, implementation, and
// analysis", ICRA 2016):
//   1. The clearance of every free cell, its Euclidean distance to the nearest blocked cell
//      (Felzenszwalb and Huttenlocher, Theory of Computing 8, 2012), and that cell.
//   2. The Voronoi graph: free cells whose 4-neighbour's nearest blocked cell lies apart from
//      their own (the two sides of a passage). Its cells of doorway-wide clearance are the
//      critical points tried, narrowest first.
//   3. A critical point's critical line joins its two basis points: its nearest blocked cell
//      and the nearest one more than 120 degrees around from it. The line is a doorway when
//      - its gap is doorway-wide: door_width_min <= w <= door_width_max;
//      - both of its jambs are walls: a blocked component of at least structure_area (not a
//        chair or a bin), ending in a band no thicker than wall_thickness_max across the line,
//        or a partition's end that the line passes (not a desk or a table, and not a wall met
//        head-on);
//      - on both sides the free space opens up within widening_reach: its clearance reaches
//        max(widening_ratio * c, c + widening_margin) over core_area, c the critical point's
//        clearance (a room), or it runs on past both jambs by sideways_margin (a corridor);
//      - it is not within half its width of a doorway taken already.
//   4. The lines cut the free space into pieces. A line whose two sides stay connected around
//      it (a gap beside a table) is no door; a piece smaller than min_region_area joins its
//      neighbour across its widest door, and one with no door is a region when it is at least
//      min_piece_area.
//   5. Each region takes the free cells nearest to it and the blocked cells beside them, and
//      its outline is its polygon.
//
// The cells cut into pieces are those that the world's validation raster leaves free (map
// cells farther than 3/4 of a 5 cm cell from every blocked cell), so that every region is one
// piece there too.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tmprl/world/geometry.hpp"
#include "tmprl/world/ros_map.hpp"

namespace tmprl::world {

/// What the segmentation takes as a doorway, a room and noise; lengths in metres, areas in m^2.
struct SegmentationParams {
  double door_width_min = 0.5;       ///< narrowest gap between jambs that is a doorway
  double door_width_max = 1.6;       ///< widest (double doors)
  double widening_ratio = 1.25;      ///< the clearance beyond a doorway reaches this times its own...
  double widening_margin = 0.15;     ///< ...and at least this much more
  double widening_reach = 1.5;       ///< within this distance of the doorway, on each side
  double core_area = 0.25;           ///< over at least this area on each side
  double sideways_margin = 0.5;      ///< or it runs this far past both jambs (a corridor beyond)
  double wall_thickness_max = 0.5;   ///< jambs are ends of walls no thicker than this
  double structure_area = 0.25;      ///< a blocked component this large is wall; smaller, furniture
  double speck_area = 0.01;          ///< blocked components this small are sensor noise, ignored
  double min_region_area = 1.0;      ///< a smaller piece joins a neighbour across a door...
  double min_piece_area = 0.25;      ///< ...and one with none is a region if it is this large
  double corridor_elongation = 4.0;  ///< length over width at which a region is a corridor
  double corridor_min_length = 6.0;  ///< and at least this long (a narrow closet is a room)
  double robot_radius = 0.25;        ///< for the approach poses and the landmarks
  double approach_margin = 0.1;      ///< clearance beyond the radius that an approach pose keeps
};

struct SegmentedRegion {
  std::string name;    ///< kind and number in reading order: "corridor_1", "room_3"
  std::string kind;    ///< "room" or "corridor", from its shape
  Polygon polygon;     ///< world coordinates, counter-clockwise, on cell corners
  int cells = 0;       ///< free cells
  int open_cells = 0;  ///< of them, those the world's validation raster leaves free
  double area = 0.0;   ///< m^2 of free cells
  double width =
      0.0;  ///< m, 4 x the mean distance inside its outline to the outside (a long rectangle's width)
  double length = 0.0;             ///< m, the outline's area over its width
  Vec2 open_point = Vec2::Zero();  ///< centre of its most open cell, where its landmark stands
  double clearance = 0.0;          ///< m, the clearance there
  bool standable = false;          ///< the robot fits at open_point (clearance > radius + margin)
};

struct SegmentedDoor {
  std::string name;  ///< "door_room_3_corridor_1" ("_2", ... for a second door of the pair)
  /// Regions joined: indices into the annotated regions first (SegmentationHints::regions),
  /// then into Segmentation::regions (offset by the annotated count).
  std::array<int, 2> regions{-1, -1};
  std::array<Vec2, 2> end{Vec2::Zero(), Vec2::Zero()};  ///< centres of the blocked jamb cells
  double width = 0.0;                                   ///< m, the gap between the jambs' faces
  /// Per side, a pose facing the door where the robot stands clear; none where none is.
  std::array<std::optional<Pose2>, 2> approach;
  Vec2 center() const { return 0.5 * (end[0] + end[1]); }
};

/// What a map's annotations already say: the cells of annotated regions (which are not
/// segmented again) and annotated doors (their lines cut the free space, and a doorway found
/// within 0.5 m of one is that door).
struct SegmentationHints {
  std::vector<int> region_of_cell;   ///< per map cell, an annotated region's index or -1
  std::vector<std::string> regions;  ///< the annotated regions' names, by index
  std::vector<std::pair<Vec2, Vec2>> doors;
  std::vector<std::string> taken_names;  ///< other names the segmentation must not give
};

struct Segmentation {
  std::vector<SegmentedRegion> regions;
  std::vector<SegmentedDoor> doors;
  /// The partition of the free space (row-major, row 0 at the top): each free cell's region,
  /// the nearest through free space; -1 for blocked cells and free space no region reaches.
  /// What the benchmark scores; a region's polygon holds the part of it the world can (its own
  /// pieces and their rim, not free space beyond a gap too narrow for the validation raster).
  std::vector<int> label;
  int start_region = -1;    ///< the largest standable corridor, else the largest standable region
  int critical_points = 0;  ///< saddles examined (for the docs and the bench)
};

/// Segments the map's free space (the part that no annotated region covers, with hints).
/// Deterministic: the same map, parameters and hints give the same regions, doors and names.
Segmentation segmentMap(const OccupancyMap& map, const SegmentationParams& params = {},
                        const SegmentationHints& hints = {});

/// Squared Euclidean distance, in cells^2, from each cell's centre to the nearest cell centre
/// where `blocked` is set, and that cell's index (-1 when there is none); row-major, `width`
/// wide. Exact (Felzenszwalb and Huttenlocher's lower envelope of parabolas), O(cells).
void distanceTransform(const std::vector<std::uint8_t>& blocked, int width, int height,
                       std::vector<std::int32_t>& squared, std::vector<std::int32_t>& nearest);

}  // namespace tmprl::world
