#pragma once
// A raster of a world's static geometry, used to check a world (overlapping, unreachable or
// split regions) and to derive which regions are connected without crossing a door.

#include <cstdint>
#include <vector>

#include "tmprl/world/world_spec.hpp"

namespace tmprl::world {

struct GridMap {
  Vec2 origin = Vec2::Zero();  ///< world position of cell (0, 0)'s lower-left corner
  double resolution = 0.05;    ///< metres per cell
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> blocked;  ///< row-major, 1 = obstacle

  int index(int ix, int iy) const { return iy * width + ix; }
  bool contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width && iy < height; }
  Vec2 cellCenter(int ix, int iy) const {
    return origin + Vec2((ix + 0.5) * resolution, (iy + 0.5) * resolution);
  }
};

/// Whether doors block the raster's cells.
enum class Doorways { Open, Closed };

/// Rasterizes walls and obstacles (and the doors, when Doorways::Closed), each grown by
/// `inflation` metres, over the world's bounds. A cell is blocked when its centre is within the
/// grown shape.
GridMap rasterize(const WorldSpec& spec, Doorways doors, double resolution, double inflation);

/// The cells whose centres lie inside the polygon, row by row from the bottom.
std::vector<int> cellsInPolygon(const GridMap& grid, const Polygon& polygon);

/// Labels 4-connected components of free cells; blocked cells get -1. Returns the count.
int labelComponents(const GridMap& grid, std::vector<int>& labels);

}  // namespace tmprl::world
