#include "shapes.hpp"

#include <cmath>

namespace tmprl::render {

using world::kPi;

std::array<Vec2, 4> rectCorners(const Vec2& c, const Vec2& u, double hl, double hw) {
  const Vec2 n(-u.y(), u.x());
  return {c - hl * u - hw * n, c + hl * u - hw * n, c + hl * u + hw * n, c - hl * u + hw * n};
}

std::vector<std::array<Vec2, 4>> wallBoxes(const world::WorldSpec& w) {
  std::vector<std::array<Vec2, 4>> out;
  for (const auto& wall : w.walls)
    out.push_back(rectCorners(wall.center(), wall.axis(), wall.halfLength(), wall.halfWidth()));
  return out;
}

Polygon circle(const Vec2& c, double r, int n) {
  Polygon p;
  for (int i = 0; i < n; ++i) p.push_back(c + r * Vec2(std::cos(2 * kPi * i / n), std::sin(2 * kPi * i / n)));
  return p;
}

}  // namespace tmprl::render
