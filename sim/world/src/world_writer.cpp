#include "tmprl/world/world_writer.hpp"

#include <fmt/format.h>

#include <sstream>

namespace tmprl::world {

namespace {

std::string num(double v) {
  return fmt::format("{}", v);
}
std::string point(const Vec2& p) {
  return "[" + num(p.x()) + ", " + num(p.y()) + "]";
}
std::string pose(const Pose2& p) {
  return "[" + num(p.position.x()) + ", " + num(p.position.y()) + ", " + num(radToDeg(p.yaw)) + "]";
}
std::string openTime(const OpenTimeSpec& t) {
  return t.never ? "never" : "{mean: " + num(t.mean) + ", stddev: " + num(t.stddev) + "}";
}

}  // namespace

std::string worldToYaml(const WorldSpec& w, const std::string& robot_ref, const std::string& header) {
  std::ostringstream o;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) o << (line.empty() ? "#" : "# " + line) << '\n';
  o << "name: " << w.name << '\n';
  o << "robot: " << robot_ref << '\n';
  o << "wall_height: " << num(w.wall_height) << '\n';
  o << "walls:\n";
  for (const auto& wall : w.walls)
    o << "  - {from: " << point(wall.from) << ", to: " << point(wall.to)
      << ", thickness: " << num(wall.thickness) << "}\n";
  if (!w.obstacles.empty()) {
    o << "obstacles:\n";
    for (const auto& ob : w.obstacles) {
      o << "  - name: " << ob.name << '\n';
      if (ob.shape == ObstacleSpec::Shape::Box)
        o << "    box: {center: " << point(ob.pose.position) << ", size: " << point(ob.size)
          << ", yaw: " << num(radToDeg(ob.pose.yaw)) << "}\n";
      else
        o << "    cylinder: {center: " << point(ob.pose.position) << ", radius: " << num(ob.radius) << "}\n";
    }
  }
  o << "regions:\n";
  for (const auto& r : w.regions) {
    o << "  - name: " << r.name << "\n    kind: " << r.kind << "\n    polygon: [";
    for (std::size_t i = 0; i < r.polygon.size(); ++i) o << (i ? ", " : "") << point(r.polygon[i]);
    o << "]\n";
  }
  if (!w.doors.empty()) {
    o << "doors:\n";
    for (const auto& d : w.doors) {
      const std::string& a = w.regions[d.regions[0]].name;
      const std::string& b = w.regions[d.regions[1]].name;
      o << "  - name: " << d.name << "\n    between: [" << a << ", " << b
        << "]\n    center: " << point(d.center) << "\n    yaw: " << num(radToDeg(d.yaw))
        << "\n    width: " << num(d.width) << "\n    thickness: " << num(d.thickness) << "\n    approach: {"
        << a << ": " << pose(d.approach[0]) << ", " << b << ": " << pose(d.approach[1])
        << "}\n    open_time: " << openTime(d.open_time) << '\n';
    }
  }
  if (!w.landmarks.empty()) {
    o << "landmarks:\n";
    for (const auto& l : w.landmarks) o << "  - {name: " << l.name << ", pose: " << pose(l.pose) << "}\n";
  }
  if (w.start_landmark >= 0)
    o << "start: {landmark: " << w.landmarks[w.start_landmark].name << "}\n";
  else
    o << "start: {pose: " << pose(w.start) << "}\n";
  return o.str();
}

}  // namespace tmprl::world
