#include "reference/grid_ray.hpp"

#include <cmath>
#include <limits>

namespace tmprl::reference {

using world::OccupancyMap;
using world::Vec2;

double marchRay(const OccupancyMap& map, const Vec2& from, double angle, double range_max) {
  // Amanatides and Woo's traversal: every cell the ray passes, in order, with the distance at
  // which it enters each; a corner clipped by a hair counts.
  const Vec2 d(std::cos(angle), std::sin(angle));
  int col, row;
  if (!map.cellOf(from, col, row) || map.blocked(col, row)) return 0.0;
  // Grid coordinates with y up: gy = height - 1 - row.
  const double fx = (from.x() - map.origin.x()) / map.resolution;
  const double fy = (from.y() - map.origin.y()) / map.resolution;
  int gx = col, gy = map.height - 1 - row;
  const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double dx = std::abs(d.x()) > 1e-15 ? map.resolution / std::abs(d.x()) : inf;
  const double dy = std::abs(d.y()) > 1e-15 ? map.resolution / std::abs(d.y()) : inf;
  double tx = std::abs(d.x()) > 1e-15 ? ((sx > 0 ? gx + 1 - fx : fx - gx) * dx) : inf;
  double ty = std::abs(d.y()) > 1e-15 ? ((sy > 0 ? gy + 1 - fy : fy - gy) * dy) : inf;
  for (;;) {
    double t;
    if (tx < ty) {
      t = tx;
      gx += sx;
      tx += dx;
    } else {
      t = ty;
      gy += sy;
      ty += dy;
    }
    if (t >= range_max) return range_max;
    if (gx < 0 || gy < 0 || gx >= map.width || gy >= map.height) return t;
    if (map.blocked(gx, map.height - 1 - gy)) return t;
  }
}

}  // namespace tmprl::reference
