#pragma once
// Renderer: off-screen pictures of a world with OSMesa (Mesa's software GL, llvmpipe on
// Debian 12), read back into an Image (OSMesa's rows run bottom-up; Image's top-down) and
// written as PNG. No display is needed.
//
//   Renderer r(1024, 768);
//   TopDownScene scene;
//   scene.world = &spec;
//   scene.trajectories.push_back({points, "tmp-rl, episode 39"});
//   writePng("map.png", r.topDown(scene));
//
// A top-down map draws region fills, outlines and names, walls and obstacles, doors coloured
// by state (closed red, open green), landmarks with their names, any number of trajectories
// in distinct colours with a legend, the robot's footprint and heading, a scan's hits, and
// the people at the moment shown. A perspective snapshot draws the floor, walls and doors
// extruded to their heights, lit, the people as upright cylinders, and the robot by its mesh
// (or a cylinder when the model has none).

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tmprl/render/image.hpp"
#include "tmprl/render/mesh.hpp"
#include "tmprl/world/scan.hpp"
#include "tmprl/world/world_spec.hpp"

namespace tmprl::render {

using world::LidarScan;
using world::Pose2;
using world::Vec2;
using world::WorldSpec;

/// A line drawn on a map (a drive, a plan), with its label in the legend.
struct LabelledPath {
  std::vector<Vec2> points;
  std::string label;
  std::optional<Rgba> colour;  ///< default: the palette, in order
};

/// A person at the moment shown: a disc on the map, an upright cylinder in perspective.
struct PersonFigure {
  Vec2 position = Vec2::Zero();
  double radius = 0.25;  ///< metres
  double height = 1.7;   ///< metres
};

/// The world at the moment a picture shows, as both views draw it: which doors are open, the
/// hinged leaves' angles, the people, and the title. A replay fills it once per frame, whichever
/// view it draws.
struct SceneMoment {
  const WorldSpec* world = nullptr;
  std::vector<bool> door_open;  ///< per door; empty: all closed
  /// Per door, a hinged leaf's angle from shut (rad); empty: shut, or at its open angle where
  /// door_open says so. A vanishing door ignores it.
  std::vector<double> door_angle;
  std::vector<PersonFigure> people;
  std::string title;

  /// The angle door d's leaf is shown at.
  double leafAngle(std::size_t d) const;
};

struct TopDownScene : SceneMoment {
  TopDownScene() = default;
  explicit TopDownScene(SceneMoment moment) : SceneMoment(std::move(moment)) {}
  std::vector<LabelledPath> trajectories;
  std::optional<Pose2> robot;
  /// The robots of a fleet (docs/fleet.md), by number: each drawn in Palette::fleet(r), with its
  /// name from the world. Empty: none (`robot` draws the one robot).
  std::vector<Pose2> fleet;
  const LidarScan* scan = nullptr;
  bool scan_rays = false;  ///< also a faint ray from the sensor to each hit (replays)
  bool region_names = true;
  bool landmark_names = true;
  /// Each region filled in a colour of its own (an imported world's segmentation) instead of
  /// floor and corridor.
  bool region_colours = false;
  /// Each door's approach poses as arrows facing it (hollow on a side it is unreachable from).
  bool approach_poses = false;
  /// The part of the world to show, as (min, max) corners; empty: the whole world. A replay's
  /// follow view keeps a window around the robot.
  std::optional<std::pair<Vec2, Vec2>> view;
};

struct PerspectiveScene : SceneMoment {
  PerspectiveScene() = default;
  explicit PerspectiveScene(SceneMoment moment) : SceneMoment(std::move(moment)) {}
  Pose2 robot;
  const Mesh* robot_mesh = nullptr;   ///< null: a cylinder of the footprint
  std::optional<LabelledPath> trail;  ///< drawn on the floor
  /// Camera: behind and above the robot by default, looking at it.
  double camera_distance = 3.0, camera_height = 5.0;  ///< high enough to see over 2 m walls
};

/// Colours of the map, exposed for tests and legends.
struct Palette {
  static constexpr Rgba background{255, 255, 255, 255};
  static constexpr Rgba floor{246, 246, 242, 255};
  static constexpr Rgba corridor{238, 234, 222, 255};
  static constexpr Rgba wall{60, 60, 66, 255};
  static constexpr Rgba obstacle{120, 120, 128, 255};
  static constexpr Rgba door_closed{214, 39, 40, 255};
  static constexpr Rgba door_open{44, 160, 44, 255};
  static constexpr Rgba door_moving{255, 160, 0, 255};  ///< a leaf on its way, or stopped short
  static constexpr Rgba landmark{20, 20, 20, 255};
  static constexpr Rgba robot{255, 127, 14, 255};
  static constexpr Rgba scan{255, 140, 0, 255};
  static constexpr Rgba person{40, 40, 160, 255};
  /// The i-th trajectory colour.
  static Rgba trajectory(std::size_t i);
  /// Robot r's colour in a fleet: robot 0 in the robot's orange, then colours of their own.
  static Rgba fleet(std::size_t r);
  /// The i-th region's fill when regions are told apart (pale, so walls and doors stand out).
  static Rgba region(std::size_t i);
};

class Renderer {
 public:
  Renderer(int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  int width() const { return width_; }
  int height() const { return height_; }

  Image topDown(const TopDownScene& scene);
  Image perspective(const PerspectiveScene& scene);

  /// Where a world point lands in the last top-down image (pixels, y down).
  Eigen::Vector2d toPixel(const Vec2& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

}  // namespace tmprl::render
