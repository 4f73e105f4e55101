#pragma once
// Drawing with OpenGL 1.x into the renderer's OSMesa context (private to tmprl::render):
// colours, shapes of the world in the plane, the top-down map's transform and its painter, and
// the perspective camera's helpers. Everything here draws into the current context.

#include <GL/gl.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "tmprl/render/image.hpp"
#include "tmprl/world/geometry.hpp"
#include "tmprl/world/world_spec.hpp"

namespace tmprl::render {

using world::Polygon;
using world::Vec2;

constexpr int kPad = 16;    // pixels around the map
constexpr int kTitle = 30;  // pixels of the title line

inline void colour(const Rgba& c, float alpha = 1.0f) {
  glColor4f(c.r / 255.f, c.g / 255.f, c.b / 255.f, alpha * c.a / 255.f);
}

/// The corners of an oriented rectangle, counter-clockwise.
std::array<Vec2, 4> rectCorners(const Vec2& c, const Vec2& u, double hl, double hw);
/// Each wall's box, as the simulator builds it.
std::vector<std::array<Vec2, 4>> wallBoxes(const world::WorldSpec& w);
bool convex(const Polygon& p);
Polygon circle(const Vec2& c, double r, int n = 32);

/// The top-down map's transform: pixel = origin + scale * (x - lo.x, hi.y - y), y down.
struct MapTransform {
  double scale = 1.0;  ///< pixels per metre
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  Eigen::Vector2d toPixel(const Vec2& p) const {
    return origin + scale * Eigen::Vector2d(p.x() - lo.x(), hi.y() - p.y());
  }
  /// Metres that `n` pixels span.
  double metres(double n) const { return n / scale; }
};

/// Draws world shapes through a MapTransform into a frame of `height` pixels.
class MapPainter {
 public:
  MapPainter(const MapTransform& t, int height) : t_(t), height_(height) {}
  const MapTransform& transform() const { return t_; }
  void vertex(const Vec2& p) const;
  /// Any simple polygon: convex ones as a fan, others through the stencil buffer (odd coverage
  /// is inside), clearing only the polygon's box of it.
  void fill(const Polygon& poly, const Rgba& c, float alpha = 1.0f) const;
  void outline(const Polygon& poly, const Rgba& c, float width) const;
  void quad(const std::array<Vec2, 4>& q, const Rgba& c) const;
  void polyline(const std::vector<Vec2>& points, const Rgba& c, float width, float alpha) const;

 private:
  const MapTransform& t_;
  int height_;
};

/// Multiplies a look-at camera onto the model-view matrix.
void lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& at, const Eigen::Vector3d& up);
/// An upright box over a convex footprint, from z0 to z1, with normals.
void extrude(const std::array<Vec2, 4>& c, double z0, double z1);
/// Reads the GL frame into an Image, flipping OSMesa's bottom-up rows.
Image readBack(const std::vector<std::uint8_t>& buffer, int w, int h);

}  // namespace tmprl::render
