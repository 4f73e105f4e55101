#include "tmprl/world/robot_model.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "robot_model_reader.hpp"
#include "tmprl/world/yaml_reader.hpp"

namespace tmprl::world {

void readRobotModel(yaml::Context& ctx, const YAML::Node& root, RobotModel& m, const std::string& prefix) {
  yaml::MapReader r(ctx, root, prefix);
  const std::string lp = prefix.empty() ? "lidar" : prefix + ".lidar";
  if (!r.valid()) return;
  r.read("name", m.name);
  r.readPositive("footprint_radius", m.footprint_radius);
  r.readPositive("height", m.height);
  r.readPositive("wheel_base", m.wheel_base);
  r.readPositive("wheel_radius", m.wheel_radius);
  r.readPositive("mass", m.mass);
  r.readPositive("max_wheel_speed", m.max_wheel_speed);
  r.readPositive("max_wheel_accel", m.max_wheel_accel);
  if (YAML::Node mesh = r.get("mesh"); mesh.IsDefined()) {
    // A visual mesh, relative to the file that names it; the renderer loads it with assimp.
    if (auto v = yaml::toString(ctx, mesh, r.pathOf("mesh"))) {
      std::filesystem::path p = *v;
      if (p.is_relative()) p = std::filesystem::path(ctx.file()).parent_path() / p;
      if (!std::filesystem::exists(p))
        ctx.error(mesh, r.pathOf("mesh"), "mesh file '" + p.string() + "' not found");
      m.mesh = p.lexically_normal().string();
    }
  }
  if (YAML::Node ln = r.get("lidar"); ln.IsDefined()) {
    yaml::MapReader l(ctx, ln, lp);
    if (l.valid()) {
      if (YAML::Node rays = l.get("rays"); rays.IsDefined()) {
        if (auto v = yaml::toInt(ctx, rays, lp + ".rays")) {
          if (*v < 1 || *v > 100000)
            ctx.error(rays, lp + ".rays", "must be between 1 and 100000");
          else
            m.lidar.rays = *v;
        }
      }
      double fov_deg = radToDeg(m.lidar.fov);
      if (YAML::Node f = l.get("fov"); f.IsDefined()) {
        if (auto v = yaml::toDouble(ctx, f, lp + ".fov")) {
          if (*v <= 0.0 || *v > 360.0)
            ctx.error(f, lp + ".fov", "must be in (0, 360] degrees");
          else
            fov_deg = *v;
        }
      }
      m.lidar.fov = degToRad(fov_deg);
      l.readNonNegative("range_min", m.lidar.range_min);
      l.readPositive("range_max", m.lidar.range_max);
      l.readNonNegative("noise_stddev", m.lidar.noise_stddev);
      l.readPositive("rate_hz", m.lidar.rate_hz);
      l.readPositive("height", m.lidar.height);
      l.finish();
      if (m.lidar.range_min >= m.lidar.range_max) ctx.error(ln, lp, "range_min must be below range_max");
      if (m.lidar.height >= m.height)
        ctx.error(ln, lp + ".height", "the lidar must sit below the robot's top");
    }
  }
  r.finish();
}

RobotModel loadRobotModel(const std::filesystem::path& file) {
  yaml::Context ctx(file.string());
  std::string text;
  if (std::string why = readInputFile(file, "robot model file", text); !why.empty()) {
    ctx.error(SourceLocation{file.string(), 0, 0}, "", why);
    ctx.throwIfFailed();
  }
  RobotModel m;
  m.source_file = file.string();
  YAML::Node root = ctx.parse(text);
  if (!ctx.failed()) readRobotModel(ctx, root, m, "");
  ctx.throwIfFailed();
  return m;
}

}  // namespace tmprl::world
