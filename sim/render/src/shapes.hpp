#pragma once
// The world's shapes in the plane, as both views draw them (private to tmprl::render): oriented
// boxes, the walls' boxes as the simulator builds them, circles as polygons, and the frame's
// margins.

#include <array>
#include <vector>

#include "tmprl/world/geometry.hpp"
#include "tmprl/world/world_spec.hpp"

namespace tmprl::render {

using world::Polygon;
using world::Vec2;

constexpr int kPad = 16;    // pixels around the map
constexpr int kTitle = 30;  // pixels of the title line

/// The corners of an oriented rectangle, counter-clockwise.
std::array<Vec2, 4> rectCorners(const Vec2& c, const Vec2& u, double hl, double hw);
/// Each wall's box, as the simulator builds it.
std::vector<std::array<Vec2, 4>> wallBoxes(const world::WorldSpec& w);
Polygon circle(const Vec2& c, double r, int n = 32);

}  // namespace tmprl::render
