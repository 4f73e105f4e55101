#include "gl_draw.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace tmprl::render {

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
