// A lit perspective snapshot: the floor, walls, obstacles and closed doors extruded to their
// heights, the people, the robot by its mesh (or a cylinder), its trail on the floor, from behind and above.
// Drawn with OSMesa, in the module libtmprl_render_gl.so, which the renderer loads on first use
// (renderer_impl.hpp).
#include <GL/osmesa.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gl_draw.hpp"
#include "perspective_view.hpp"

namespace tmprl::render {
namespace {

using world::kPi;
using world::ObstacleSpec;
using world::WorldSpec;

constexpr double kNearClip = 0.05;                   // m
constexpr double kFarClip = 200.0;                   // m
constexpr double kFieldOfView = 60.0 * kPi / 180.0;  // rad, vertical
constexpr double kCameraTargetHeight = 0.4;          // m: the camera looks at this point above the robot
constexpr double kObstacleHeight = 1.0;              // m
constexpr double kMaxDoorHeight = 2.0;               // m
constexpr double kTrailHeight = 0.01;                // m above the floor
constexpr int kCylinderSides = 32;

enum class Lid { No, Yes };

// An upright cylinder from the floor to `height`.
void drawCylinder(const Vec2& c, double r, double height, Lid lid) {
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= kCylinderSides; ++i) {
    const double a = 2 * kPi * i / kCylinderSides;
    glNormal3d(std::cos(a), std::sin(a), 0);
    glVertex3d(c.x() + r * std::cos(a), c.y() + r * std::sin(a), 0);
    glVertex3d(c.x() + r * std::cos(a), c.y() + r * std::sin(a), height);
  }
  glEnd();
  if (lid == Lid::No) return;
  glBegin(GL_TRIANGLE_FAN);
  glNormal3d(0, 0, 1);
  glVertex3d(c.x(), c.y(), height);
  for (int i = 0; i <= kCylinderSides; ++i) {
    const double a = 2 * kPi * i / kCylinderSides;
    glVertex3d(c.x() + r * std::cos(a), c.y() + r * std::sin(a), height);
  }
  glEnd();
}

// The robot: its mesh at its pose, or a cylinder of its footprint.
void drawRobot(const PerspectiveScene& scene) {
  const WorldSpec& w = *scene.world;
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
    drawCylinder(Vec2::Zero(), w.robot.footprint_radius, w.robot.height, Lid::No);
  }
  glPopMatrix();
}

// An OSMesa context and its frame.
class GlPerspective final : public PerspectiveView {
 public:
  GlPerspective(int width, int height)
      : context_(OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr)),
        buffer_(4u * width * height),
        width_(width),
        height_(height) {
    if (!context_) throw std::runtime_error("OSMesa could not create a context (libosmesa6)");
  }
  ~GlPerspective() override { OSMesaDestroyContext(context_); }
  GlPerspective(const GlPerspective&) = delete;
  GlPerspective& operator=(const GlPerspective&) = delete;
  Image draw(const PerspectiveScene& scene) override;

 private:
  OSMesaContext context_;
  std::vector<std::uint8_t> buffer_;
  int width_, height_;
};

Image GlPerspective::draw(const PerspectiveScene& scene) {
  const WorldSpec& w = *scene.world;
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesa could not make its context current");
  glViewport(0, 0, width_, height_);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double near = kNearClip, far = kFarClip, fov = kFieldOfView;
  const double top = near * std::tan(fov / 2), right = top * width_ / height_;
  glFrustum(-right, right, -top, top, near, far);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const Vec2 h = scene.robot.heading();
  const Eigen::Vector3d target(scene.robot.position.x(), scene.robot.position.y(), kCameraTargetHeight);
  const Eigen::Vector3d eye = target + Eigen::Vector3d(-scene.camera_distance * h.x(),
                                                       -scene.camera_distance * h.y(), scene.camera_height);
  lookAt(eye, target, {0, 0, 1});

  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glClearColor(0.80f, 0.86f, 0.93f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  const GLfloat sun[4] = {0.4f, 0.3f, 1.0f, 0.0f}, ambient[4] = {0.35f, 0.35f, 0.38f, 1},
                diffuse[4] = {0.75f, 0.75f, 0.72f, 1};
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
  for (const auto& b : wallBoxes(w)) extrude(b, 0.0, w.wall_height);
  colour(Palette::obstacle);
  for (const auto& o : w.obstacles)
    if (o.shape == ObstacleSpec::Shape::Box)
      extrude(rectCorners(o.pose.position, o.pose.heading(), 0.5 * o.size.x(), 0.5 * o.size.y()), 0.0,
              kObstacleHeight);
  for (std::size_t d = 0; d < w.doors.size(); ++d) {
    const auto& door = w.doors[d];
    const bool open = d < scene.door_open.size() && scene.door_open[d];
    if (door.model == world::DoorModel::Hinge) {  // the leaf where it is
      const double angle = scene.leafAngle(d);
      const Pose2 leaf = door.leafPose(angle);
      colour(angle < 1e-3 ? Palette::door_closed : open ? Palette::door_open : Palette::door_moving);
      extrude(rectCorners(leaf.position, leaf.heading(), 0.5 * door.width, 0.5 * door.thickness), 0.0,
              std::min(kMaxDoorHeight, w.wall_height));
      continue;
    }
    if (open) continue;  // an open door is out of the way
    colour(Palette::door_closed);
    extrude(rectCorners(door.center, door.axis(), 0.5 * door.width, 0.5 * door.thickness), 0.0,
            std::min(kMaxDoorHeight, w.wall_height));
  }

  drawRobot(scene);
  colour(Palette::person);
  for (const auto& p : scene.people) drawCylinder(p.position, p.radius, p.height, Lid::Yes);

  if (scene.trail && !scene.trail->points.empty()) {
    glDisable(GL_LIGHTING);
    glLineWidth(3.0f);
    colour(scene.trail->colour.value_or(Palette::trajectory(0)));
    glBegin(GL_LINE_STRIP);
    for (const Vec2& p : scene.trail->points) glVertex3d(p.x(), p.y(), kTrailHeight);
    glEnd();
  }
  glDisable(GL_LIGHTING);
  glDisable(GL_COLOR_MATERIAL);

  return readBack(buffer_, width_, height_);
}

}  // namespace
}  // namespace tmprl::render

extern "C" tmprl::render::PerspectiveView* tmprl_render_gl_make_perspective_view(int width, int height) {
  return new tmprl::render::GlPerspective(width, height);
}
