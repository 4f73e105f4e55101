#pragma once
// WorldSpec: a validated world, as loaded from a world file (see docs/world-format.md).
// Everything in it has passed validation; the simulator, the planners and the symbolic
// domain all read it and none of them re-checks it.

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "tmprl/world/diagnostics.hpp"
#include "tmprl/world/geometry.hpp"
#include "tmprl/world/robot_model.hpp"

namespace tmprl::world {

/// A straight wall: a box over the segment [from, to], extended by thickness/2 at both ends
/// so that walls meeting at a corner close it. A wall with from == to is a square pillar of
/// side `thickness` (map imports write square cells of occupancy this way).
struct WallSpec {
  Vec2 from = Vec2::Zero();
  Vec2 to = Vec2::Zero();
  double thickness = 0.1;
  SourceLocation where;

  Vec2 center() const { return 0.5 * (from + to); }
  /// Unit direction from `from` to `to`; +x for a square pillar.
  Vec2 axis() const {
    const Vec2 d = to - from;
    const double len = d.norm();
    return len > 0.0 ? Vec2(d / len) : Vec2(1.0, 0.0);
  }
  double halfLength() const { return 0.5 * ((to - from).norm() + thickness); }
  double halfWidth() const { return 0.5 * thickness; }
};

/// A rigid obstacle that is neither wall nor door (a pillar, a cabinet).
struct ObstacleSpec {
  enum class Shape { Box, Cylinder };
  std::string name;
  Shape shape = Shape::Box;
  Pose2 pose;                  ///< centre and yaw
  Vec2 size = Vec2(0.5, 0.5);  ///< box: full length along yaw, full width
  double radius = 0.25;        ///< cylinder
  SourceLocation where;
};

struct RegionSpec {
  std::string name;
  std::string kind = "room";  ///< "room" or "corridor"; informative only
  Polygon polygon;            ///< counter-clockwise
  SourceLocation where;
};

/// How long a door takes to open once asked: a normal truncated at zero, or never.
struct OpenTimeSpec {
  bool never = false;
  double mean = 20.0;    ///< seconds
  double stddev = 10.0;  ///< seconds
};

struct DoorSpec {
  std::string name;
  Vec2 center = Vec2::Zero();
  double yaw = 0.0;                    ///< direction of the door's width, along its wall
  double width = 1.0;                  ///< metres
  double thickness = 0.05;             ///< metres
  std::array<int, 2> regions{-1, -1};  ///< indices into WorldSpec::regions
  std::array<Pose2, 2> approach;       ///< approach pose in regions[i], facing the door
  OpenTimeSpec open_time;
  SourceLocation where;

  Vec2 axis() const { return {std::cos(yaw), std::sin(yaw)}; }
  Vec2 normal() const { return {-std::sin(yaw), std::cos(yaw)}; }
  /// Which side (0 or 1) region `r` is on, or -1 if the door does not join it.
  int sideOf(int region) const { return regions[0] == region ? 0 : regions[1] == region ? 1 : -1; }
};

struct LandmarkSpec {
  std::string name;
  Pose2 pose;
  int region = -1;  ///< the region that contains it
  SourceLocation where;
};

struct WorldSpec {
  std::string name;
  std::string source_file;
  RobotModel robot;
  double wall_height = 2.0;
  std::vector<WallSpec> walls;
  std::vector<ObstacleSpec> obstacles;
  std::vector<RegionSpec> regions;
  std::vector<DoorSpec> doors;
  std::vector<LandmarkSpec> landmarks;
  Pose2 start;
  int start_landmark = -1;  ///< the landmark the robot starts at, or -1 for a bare pose

  /// Derived by validation: regions with the same component id are connected without
  /// crossing a door (the paper's connected(R1, R2)); computed by flood fill with every
  /// door closed.
  std::vector<int> region_component;

  /// The map_server map the static geometry came from, if any (see docs/real-maps.md).
  std::string map_file;
  /// What validation noticed and accepted: map regions that no door reaches, and where a map's
  /// connectivity file disagrees with the geometry. `tmprl check` prints them.
  std::vector<std::string> notes;

  int regionIndex(const std::string& name) const;
  int doorIndex(const std::string& name) const;
  int landmarkIndex(const std::string& name) const;
  /// The region containing p, or -1.
  int regionAt(const Vec2& p) const;
  bool connected(int region_a, int region_b) const {
    return region_component[region_a] == region_component[region_b];
  }
  /// Axis-aligned bounds of walls, regions and obstacles, as (min, max).
  std::pair<Vec2, Vec2> bounds() const;
};

}  // namespace tmprl::world
