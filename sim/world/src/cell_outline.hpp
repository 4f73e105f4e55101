#pragma once
// Sets of grid cells and their outlines, private to tmprl::world: a region made of cells (a
// repaired region, a segmented room) becomes one simple counter-clockwise polygon. Cells are
// indexed y * width + x with y growing upwards, as on the validation raster.

#include <cstdint>
#include <utility>
#include <vector>

#include "tmprl/world/geometry.hpp"

namespace tmprl::world::cells {

// A set of grid cells in a window of the grid, as a mask.
struct CellSet {
  int x0 = 0, y0 = 0, w = 0, h = 0;
  std::vector<std::uint8_t> in;

  bool has(int x, int y) const {
    return x >= x0 && y >= y0 && x < x0 + w && y < y0 + h && in[(y - y0) * w + (x - x0)];
  }
  void set(int x, int y, bool v) { in[(y - y0) * w + (x - x0)] = v; }
  std::size_t count() const { return static_cast<std::size_t>(std::count(in.begin(), in.end(), 1)); }
};

/// The set of `cells` (indices on a grid `grid_width` wide), in its bounding window plus one
/// empty cell of margin on every side, so that outside is always reachable.
CellSet makeSet(int grid_width, const std::vector<int>& cells);

/// 4-connected components of the set's cells (of its complement, when of_complement), a label
/// per window index (-1 elsewhere); returns their sizes.
std::vector<int> setComponents(const CellSet& s, std::vector<int>& label, bool of_complement);

/// Makes the set one 4-connected piece without holes and without two cells that touch only at a
/// corner, so that its outline is one simple polygon. It only ever removes cells: a pinch loses
/// one of its two cells, a hole is opened by a one-cell channel straight up to the outside, and
/// pieces cut off are dropped (the largest stays).
void makeSimple(CellSet& s);

/// The outline of a simple cell set, counter-clockwise, in grid-corner coordinates, without
/// collinear vertices.
std::vector<std::pair<int, int>> outline(const CellSet& s);

/// Grid corners to world points (rounded to the nanometre, so that 7.8 is not 7.8000000000000025).
Polygon toPolygon(const Vec2& origin, double resolution, const std::vector<std::pair<int, int>>& corners);

}  // namespace tmprl::world::cells
