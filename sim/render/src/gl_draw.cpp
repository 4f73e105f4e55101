#include "gl_draw.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace tmprl::render {

using world::cross;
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

bool convex(const Polygon& p) {
  int sign = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double z = cross(p[(i + 1) % p.size()] - p[i], p[(i + 2) % p.size()] - p[(i + 1) % p.size()]);
    if (std::abs(z) < 1e-12) continue;
    const int s = z > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  return true;
}

Polygon circle(const Vec2& c, double r, int n) {
  Polygon p;
  for (int i = 0; i < n; ++i) p.push_back(c + r * Vec2(std::cos(2 * kPi * i / n), std::sin(2 * kPi * i / n)));
  return p;
}

void MapPainter::vertex(const Vec2& p) const {
  const Eigen::Vector2d q = t_.toPixel(p);
  glVertex2d(q.x(), q.y());
}

void MapPainter::fill(const Polygon& poly, const Rgba& c, float alpha) const {
  if (convex(poly)) {
    colour(c, alpha);
    glBegin(GL_TRIANGLE_FAN);
    for (const Vec2& p : poly) vertex(p);
    glEnd();
    return;
  }
  auto [plo, phi] = world::bounds(poly);
  const Eigen::Vector2d a = t_.toPixel({plo.x(), phi.y()}), b = t_.toPixel({phi.x(), plo.y()});
  glEnable(GL_SCISSOR_TEST);
  glScissor(static_cast<int>(a.x()) - 2, height_ - static_cast<int>(b.y()) - 2,
            static_cast<int>(b.x() - a.x()) + 4, static_cast<int>(b.y() - a.y()) + 4);
  glEnable(GL_STENCIL_TEST);
  glClear(GL_STENCIL_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilFunc(GL_ALWAYS, 0, 1);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
  glBegin(GL_TRIANGLE_FAN);
  for (const Vec2& p : poly) vertex(p);
  glEnd();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilFunc(GL_EQUAL, 1, 1);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  colour(c, alpha);
  glBegin(GL_TRIANGLE_FAN);
  for (const Vec2& p : poly) vertex(p);
  glEnd();
  glDisable(GL_STENCIL_TEST);
}

void MapPainter::outline(const Polygon& poly, const Rgba& c, float width) const {
  glLineWidth(width);
  colour(c);
  glBegin(GL_LINE_LOOP);
  for (const Vec2& p : poly) vertex(p);
  glEnd();
}

void MapPainter::quad(const std::array<Vec2, 4>& q, const Rgba& c) const {
  colour(c);
  glBegin(GL_QUADS);
  for (const Vec2& p : q) vertex(p);
  glEnd();
}

void MapPainter::polyline(const std::vector<Vec2>& points, const Rgba& c, float width, float alpha) const {
  glLineWidth(width);
  colour(c, alpha);
  glBegin(GL_LINE_STRIP);
  for (const Vec2& p : points) vertex(p);
  glEnd();
}

void lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& at, const Eigen::Vector3d& up) {
  // Column-major, as GL takes it.
  const Eigen::Vector3d f = (at - eye).normalized(), s = f.cross(up).normalized(), u = s.cross(f);
  const double m[16] = {s.x(), u.x(), -f.x(), 0, s.y(), u.y(), -f.y(), 0,
                        s.z(), u.z(), -f.z(), 0, 0,     0,     0,      1};
  glMultMatrixd(m);
  glTranslated(-eye.x(), -eye.y(), -eye.z());
}

void extrude(const std::array<Vec2, 4>& c, double z0, double z1) {
  glBegin(GL_QUADS);
  glNormal3d(0, 0, 1);
  for (int i = 0; i < 4; ++i) glVertex3d(c[i].x(), c[i].y(), z1);
  for (int i = 0; i < 4; ++i) {
    const Vec2 a = c[i], b = c[(i + 1) % 4];
    const Vec2 e = b - a;
    const Vec2 n = Vec2(e.y(), -e.x()).normalized();
    glNormal3d(n.x(), n.y(), 0);
    glVertex3d(a.x(), a.y(), z0);
    glVertex3d(b.x(), b.y(), z0);
    glVertex3d(b.x(), b.y(), z1);
    glVertex3d(a.x(), a.y(), z1);
  }
  glEnd();
}

Image readBack(const std::vector<std::uint8_t>& buffer, int w, int h) {
  glFinish();
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    std::copy_n(buffer.data() + 4u * static_cast<std::size_t>(h - 1 - y) * w, 4u * w,
                img.data() + 4u * static_cast<std::size_t>(y) * w);
  return img;
}

}  // namespace tmprl::render
