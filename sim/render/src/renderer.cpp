#include "tmprl/render/renderer.hpp"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tmprl/render/font.hpp"
#include "tmprl/world/diagnostics.hpp"

namespace tmprl::render {

using namespace tmprl::world;
namespace {

constexpr int kPad = 16;
constexpr int kTitle = 30;

void colour(const Rgba& c, float alpha = 1.0f) { glColor4f(c.r / 255.f, c.g / 255.f, c.b / 255.f, alpha * c.a / 255.f); }

// The corners of an oriented rectangle, counter-clockwise.
std::array<Vec2, 4> rectCorners(const Vec2& c, const Vec2& u, double hl, double hw) {
  const Vec2 n(-u.y(), u.x());
  return {c - hl * u - hw * n, c + hl * u - hw * n, c + hl * u + hw * n, c - hl * u + hw * n};
}

struct WallBox {
  std::array<Vec2, 4> corners;
};

std::vector<WallBox> wallBoxes(const WorldSpec& w) {
  std::vector<WallBox> out;
  for (const auto& wall : w.walls)
    out.push_back({rectCorners(wall.center(), wall.axis(), wall.halfLength(), wall.halfWidth())});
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

Polygon circle(const Vec2& c, double r, int n = 32) {
  Polygon p;
  for (int i = 0; i < n; ++i) p.push_back(c + r * Vec2(std::cos(2 * kPi * i / n), std::sin(2 * kPi * i / n)));
  return p;
}

// Column-major 4x4 helpers for the perspective camera.
void lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& at, const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (at - eye).normalized(), s = f.cross(up).normalized(), u = s.cross(f);
  const double m[16] = {s.x(), u.x(), -f.x(), 0, s.y(), u.y(), -f.y(), 0, s.z(), u.z(), -f.z(), 0, 0, 0, 0, 1};
  glMultMatrixd(m);
  glTranslated(-eye.x(), -eye.y(), -eye.z());
}

// An upright box over a footprint polygon (convex), from z0 to z1, with normals.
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

}  // namespace

Rgba Palette::trajectory(std::size_t i) {
  static const Rgba colours[] = {{31, 119, 180, 255}, {255, 127, 14, 255}, {148, 103, 189, 255}, {23, 190, 207, 255},
                                 {140, 86, 75, 255},  {227, 119, 194, 255}, {188, 189, 34, 255}, {127, 127, 127, 255}};
  return colours[i % (sizeof(colours) / sizeof(colours[0]))];
}

struct Renderer::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;
  Font font;
  // The last top-down transform: pixel = origin + scale * (x - lo.x, hi.y - y)
  double scale = 1.0;
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
};

Renderer::Renderer(int width, int height) : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  if (width < 16 || height < 16) throw std::invalid_argument("Renderer: image too small");
  impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!impl_->context) throw std::runtime_error("OSMesa could not create a context (libosmesa6)");
  impl_->buffer.resize(4u * width * height);
}

Renderer::~Renderer() {
  if (impl_->context) OSMesaDestroyContext(impl_->context);
}

Eigen::Vector2d Renderer::toPixel(const Vec2& p) const {
  return impl_->origin + impl_->scale * Eigen::Vector2d(p.x() - impl_->lo.x(), impl_->hi.y() - p.y());
}

namespace {
// Reads the GL frame into an Image, flipping OSMesa's bottom-up rows.
Image readBack(const std::vector<std::uint8_t>& buffer, int w, int h) {
  glFinish();
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    std::copy_n(buffer.data() + 4u * static_cast<std::size_t>(h - 1 - y) * w, 4u * w, img.data() + 4u * static_cast<std::size_t>(y) * w);
  return img;
}
}  // namespace

Image Renderer::topDown(const TopDownScene& scene) {
  if (!scene.world) throw std::invalid_argument("Renderer: no world");
  const WorldSpec& w = *scene.world;
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesa could not make its context current");

  // Fit the world's bounds, kept square, below the title.
  auto [lo, hi] = w.bounds();
  lo -= Vec2(0.3, 0.3);
  hi += Vec2(0.3, 0.3);
  const double sx = (width_ - 2.0 * kPad) / (hi.x() - lo.x()), sy = (height_ - 2.0 * kPad - kTitle) / (hi.y() - lo.y());
  impl_->scale = std::min(sx, sy);
  impl_->lo = lo;
  impl_->hi = hi;
  impl_->origin = Eigen::Vector2d((width_ - impl_->scale * (hi.x() - lo.x())) / 2.0,
                                  kTitle + (height_ - kTitle - impl_->scale * (hi.y() - lo.y())) / 2.0);

  glViewport(0, 0, width_, height_);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width_, height_, 0, -1, 1);  // pixel coordinates, y down
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glClearColor(1, 1, 1, 1);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  auto vertex = [&](const Vec2& p) {
    const Eigen::Vector2d q = toPixel(p);
    glVertex2d(q.x(), q.y());
  };
  // Any simple polygon: convex ones as a fan, others through the stencil buffer (odd coverage
  // is inside), clearing only the polygon's box of it.
  auto fill = [&](const Polygon& poly, const Rgba& c, float alpha = 1.0f) {
    if (convex(poly)) {
      colour(c, alpha);
      glBegin(GL_TRIANGLE_FAN);
      for (const Vec2& p : poly) vertex(p);
      glEnd();
      return;
    }
    auto [plo, phi] = bounds(poly);
    const Eigen::Vector2d a = toPixel({plo.x(), phi.y()}), b = toPixel({phi.x(), plo.y()});
    glEnable(GL_SCISSOR_TEST);
    glScissor(static_cast<int>(a.x()) - 2, height_ - static_cast<int>(b.y()) - 2, static_cast<int>(b.x() - a.x()) + 4,
              static_cast<int>(b.y() - a.y()) + 4);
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
  };
  auto outline = [&](const Polygon& poly, const Rgba& c, float width) {
    glLineWidth(width);
    colour(c);
    glBegin(GL_LINE_LOOP);
    for (const Vec2& p : poly) vertex(p);
    glEnd();
  };
  auto quad = [&](const std::array<Vec2, 4>& q, const Rgba& c) {
    colour(c);
    glBegin(GL_QUADS);
    for (const Vec2& p : q) vertex(p);
    glEnd();
  };

  for (const auto& r : w.regions) fill(r.polygon, r.kind == "corridor" ? Palette::corridor : Palette::floor);
  for (const auto& r : w.regions) outline(r.polygon, {190, 190, 196, 255}, 1.0f);
  for (const auto& b : wallBoxes(w)) quad(b.corners, Palette::wall);
  for (const auto& o : w.obstacles) {
    if (o.shape == ObstacleSpec::Shape::Box) quad(rectCorners(o.pose.position, o.pose.heading(), 0.5 * o.size.x(), 0.5 * o.size.y()), Palette::obstacle);
    else fill(circle(o.pose.position, o.radius), Palette::obstacle);
  }
  for (std::size_t d = 0; d < w.doors.size(); ++d) {
    const auto& door = w.doors[d];
    const bool open = d < scene.door_open.size() && scene.door_open[d];
    const auto c = rectCorners(door.center, door.axis(), 0.5 * door.width, std::max(0.5 * door.thickness, 1.5 / impl_->scale));
    if (open) {
      // An open door: its doorway outlined, with a pale fill, so the way through shows.
      fill(Polygon(c.begin(), c.end()), Palette::door_open, 0.35f);
      outline(Polygon(c.begin(), c.end()), Palette::door_open, 2.0f);
    } else {
      quad(c, Palette::door_closed);
    }
  }
  // Trajectories, then start and end marks.
  glEnable(GL_LINE_SMOOTH);
  for (std::size_t i = 0; i < scene.trajectories.size(); ++i) {
    const auto& t = scene.trajectories[i];
    const Rgba c = t.colour.value_or(Palette::trajectory(i));
    glLineWidth(3.0f);
    colour(c, 0.9f);
    glBegin(GL_LINE_STRIP);
    for (const Vec2& p : t.points) vertex(p);
    glEnd();
    if (!t.points.empty()) {
      fill(circle(t.points.front(), 5.0 / impl_->scale, 16), c);
      outline(circle(t.points.back(), 5.0 / impl_->scale, 16), c, 2.0f);
    }
  }
  glDisable(GL_LINE_SMOOTH);
  for (const auto& l : w.landmarks) {
    const double r = 5.0 / impl_->scale;
    const Vec2 p = l.pose.position;
    fill({p + Vec2(r, 0), p + Vec2(0, r), p - Vec2(r, 0), p - Vec2(0, r)}, Palette::landmark);
  }
  if (scene.scan) {
    glPointSize(3.0f);
    colour(Palette::scan);
    glBegin(GL_POINTS);
    for (int i = 0; i < static_cast<int>(scene.scan->ranges.size()); ++i)
      if (scene.scan->ranges[i] < scene.scan->range_max) vertex(scene.scan->point(i));
    glEnd();
  }
  if (scene.robot) {
    const double r = w.robot.footprint_radius;
    fill(circle(scene.robot->position, r), Palette::robot, 0.5f);
    outline(circle(scene.robot->position, r), Palette::robot, 2.0f);
    glLineWidth(2.0f);
    colour(Palette::wall);
    glBegin(GL_LINES);
    vertex(scene.robot->position);
    vertex(scene.robot->position + r * scene.robot->heading());
    glEnd();
  }

  Image img = readBack(impl_->buffer, width_, height_);

  // Text: region and landmark names, the title, the legend.
  Font& font = impl_->font;
  const int small = std::clamp(static_cast<int>(impl_->scale * 0.45), 9, 14);
  if (scene.region_names)
    for (const auto& r : w.regions) {
      const Eigen::Vector2d c = toPixel(centroid(r.polygon));
      const int tw = font.measure(r.name, small);
      font.draw(img, static_cast<int>(c.x()) - tw / 2, static_cast<int>(c.y()) + small / 2, r.name, small, {130, 130, 140, 255});
    }
  if (scene.landmark_names)
    for (const auto& l : w.landmarks) {
      const Eigen::Vector2d c = toPixel(l.pose.position);
      font.draw(img, static_cast<int>(c.x()) + 7, static_cast<int>(c.y()) - 5, l.name, small, Palette::landmark);
    }
  if (!scene.title.empty()) font.draw(img, kPad, kTitle - 8, scene.title, 18, {20, 20, 20, 255});
  int ly = kTitle + 10;
  for (std::size_t i = 0; i < scene.trajectories.size(); ++i) {
    const auto& t = scene.trajectories[i];
    if (t.label.empty()) continue;
    const Rgba c = t.colour.value_or(Palette::trajectory(i));
    const int tw = font.measure(t.label, 13);
    img.fillRect(kPad + 2, ly - 12, kPad + 30 + tw + 10, ly + 5, {255, 255, 255, 255});
    img.fillRect(kPad + 6, ly - 6, kPad + 24, ly - 1, c);
    font.draw(img, kPad + 30, ly, t.label, 13, {20, 20, 20, 255});
    ly += 18;
  }
  return img;
}

Image Renderer::perspective(const PerspectiveScene& scene) {
  if (!scene.world) throw std::invalid_argument("Renderer: no world");
  const WorldSpec& w = *scene.world;
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesa could not make its context current");
  glViewport(0, 0, width_, height_);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double near = 0.05, far = 200.0, fov = 60.0 * kPi / 180.0;
  const double top = near * std::tan(fov / 2), right = top * width_ / height_;
  glFrustum(-right, right, -top, top, near, far);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const Vec2 h = scene.robot.heading();
  const Eigen::Vector3d target(scene.robot.position.x(), scene.robot.position.y(), 0.4);
  const Eigen::Vector3d eye = target + Eigen::Vector3d(-scene.camera_distance * h.x(), -scene.camera_distance * h.y(), scene.camera_height);
  lookAt(eye, target, {0, 0, 1});

  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glClearColor(0.80f, 0.86f, 0.93f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  const GLfloat sun[4] = {0.4f, 0.3f, 1.0f, 0.0f}, ambient[4] = {0.35f, 0.35f, 0.38f, 1}, diffuse[4] = {0.75f, 0.75f, 0.72f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, sun);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);

  auto [lo, hi] = w.bounds();
  colour(Palette::floor);
  glBegin(GL_QUADS);
  glNormal3d(0, 0, 1);
  glVertex3d(lo.x(), lo.y(), 0);
  glVertex3d(hi.x(), lo.y(), 0);
  glVertex3d(hi.x(), hi.y(), 0);
  glVertex3d(lo.x(), hi.y(), 0);
  glEnd();
  colour({200, 200, 205, 255});
  for (const auto& b : wallBoxes(w)) extrude(b.corners, 0.0, w.wall_height);
  colour(Palette::obstacle);
  for (const auto& o : w.obstacles)
    if (o.shape == ObstacleSpec::Shape::Box) extrude(rectCorners(o.pose.position, o.pose.heading(), 0.5 * o.size.x(), 0.5 * o.size.y()), 0.0, 1.0);
  for (std::size_t d = 0; d < w.doors.size(); ++d) {
    const auto& door = w.doors[d];
    const bool open = d < scene.door_open.size() && scene.door_open[d];
    if (open) continue;  // an open door is out of the way
    colour(Palette::door_closed);
    extrude(rectCorners(door.center, door.axis(), 0.5 * door.width, 0.5 * door.thickness), 0.0, std::min(2.0, w.wall_height));
  }

  // The robot: its mesh at its pose, or a cylinder of its footprint.
  glPushMatrix();
  glTranslated(scene.robot.position.x(), scene.robot.position.y(), 0.0);
  glRotated(scene.robot.yaw * 180.0 / kPi, 0, 0, 1);
  if (scene.robot_mesh) {
    const Mesh& m = *scene.robot_mesh;
    glBegin(GL_TRIANGLES);
    for (unsigned idx : m.indices) {
      glColor3f(m.colours[idx].x(), m.colours[idx].y(), m.colours[idx].z());
      glNormal3f(m.normals[idx].x(), m.normals[idx].y(), m.normals[idx].z());
      glVertex3f(m.vertices[idx].x(), m.vertices[idx].y(), m.vertices[idx].z());
    }
    glEnd();
  } else {
    colour(Palette::robot);
    const double r = w.robot.footprint_radius, z = w.robot.height;
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 32; ++i) {
      const double a = 2 * kPi * i / 32;
      glNormal3d(std::cos(a), std::sin(a), 0);
      glVertex3d(r * std::cos(a), r * std::sin(a), 0);
      glVertex3d(r * std::cos(a), r * std::sin(a), z);
    }
    glEnd();
  }
  glPopMatrix();

  if (scene.trail && !scene.trail->points.empty()) {
    glDisable(GL_LIGHTING);
    glLineWidth(3.0f);
    colour(scene.trail->colour.value_or(Palette::trajectory(0)));
    glBegin(GL_LINE_STRIP);
    for (const Vec2& p : scene.trail->points) glVertex3d(p.x(), p.y(), 0.01);
    glEnd();
  }
  glDisable(GL_LIGHTING);
  glDisable(GL_COLOR_MATERIAL);

  Image img = readBack(impl_->buffer, width_, height_);
  if (!scene.title.empty()) impl_->font.draw(img, kPad, kTitle - 8, scene.title, 18, {20, 20, 20, 255});
  return img;
}

}  // namespace tmprl::render
