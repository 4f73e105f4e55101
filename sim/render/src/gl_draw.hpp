#pragma once
// Drawing with OpenGL 1.x into an OSMesa context, for the perspective view (private to the
// module libtmprl_render_gl, perspective.cpp): colours, the camera, extruded boxes and the
// frame's read-back. Everything here draws into the current context.

#include <GL/gl.h>

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "shapes.hpp"
#include "tmprl/render/image.hpp"

namespace tmprl::render {

inline void colour(const Rgba& c, float alpha = 1.0f) {
  glColor4f(c.r / 255.f, c.g / 255.f, c.b / 255.f, alpha * c.a / 255.f);
}

/// Multiplies a look-at camera onto the model-view matrix.
void lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& at, const Eigen::Vector3d& up);
/// An upright box over a convex footprint, from z0 to z1, with normals.
void extrude(const std::array<Vec2, 4>& c, double z0, double z1);
/// Reads the GL frame into an Image, flipping OSMesa's bottom-up rows.
Image readBack(const std::vector<std::uint8_t>& buffer, int w, int h);

}  // namespace tmprl::render
