// The robots of a world file: `robot:` (the model of a world's one robot) and `robots:`, a fleet
// of named robots each with its model and start (docs/fleet.md), and the fleet's checks: every
// start resolved and standable, no two robots overlapping where they start.
#include <set>

#include "robot_model_reader.hpp"
#include "world_parse.hpp"

namespace tmprl::world {

using yaml::Context;
using yaml::MapReader;

namespace {
// m two robots keep between their bodies where they start: room for the first step of either.
constexpr double kStartClearance = 0.1;
}  // namespace

void readRobot(Context& ctx, const YAML::Node& n, const std::filesystem::path& base_dir,
               const std::string& path, RobotModel& model) {
  if (!n.IsScalar()) {
    readRobotModel(ctx, n, model, path);
    return;
  }
  const std::filesystem::path file = base_dir / n.Scalar();
  try {
    model = loadRobotModel(file);
  } catch (const LoadError& e) {
    for (const auto& d : e.diagnostics()) ctx.diagnostics().push_back(d);
    ctx.error(n, path, "cannot load robot model '" + file.string() + "'");
  }
}

void readRobots(Context& ctx, const YAML::Node& list, const std::filesystem::path& base_dir, Parsed& p) {
  if (list.IsSequence() && list.size() == 0) {
    ctx.error(list, "robots", "a fleet needs at least one robot");
    return;
  }
  std::set<std::string> names;
  forEachEntry(ctx, list, "robots", "robots", [&](MapReader& r, std::size_t, const std::string& path) {
    FleetRobotSpec robot;
    robot.model = p.spec.robot;
    r.read("name", robot.name, yaml::Key::Required);
    if (!robot.name.empty() && !names.insert(robot.name).second)
      ctx.error(r.get("name"), path + ".name", "duplicate robot name '" + robot.name + "'");
    if (const YAML::Node m = r.get("model"); m.IsDefined()) {
      if (m.IsScalar()) robot.model_ref = m.Scalar();
      readRobot(ctx, m, base_dir, path + ".model", robot.model);
    }
    StartAsWritten start{{r.where(), path}, {}, {}};
    if (const YAML::Node st = r.require("start"); st.IsDefined())
      readStartAt(ctx, st, path + ".start", start, robot.start);
    r.finish();
    p.spec.robots.push_back(std::move(robot));
    p.robot_where.push_back({r.where(), path});
    p.robot_starts.push_back(start);
  });
  // Robot 0 is the world's robot: everything that knows one robot (the geometry's checks, the
  // planners) knows it.
  if (!p.spec.robots.empty()) p.spec.robot = p.spec.robots.front().model;
}

void validateFleet(Parsed& p, std::vector<Diagnostic>& out) {
  WorldSpec& s = p.spec;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    FleetRobotSpec& r = s.robots[i];
    resolveStart(out, s, p.robot_starts[i], "robot '" + r.name + "': start", r.model.footprint_radius,
                 r.start, r.start_landmark);
    if (r.start_landmark >= 0 && r.model.footprint_radius > s.robot.footprint_radius)  // else checked
      checkStandable(out, s, r.start.position, p.robot_starts[i].where, "robot '" + r.name + "': start",
                     r.model.footprint_radius);
    for (std::size_t j = 0; j < i; ++j) {
      const FleetRobotSpec& o = s.robots[j];
      const double gap =
          (r.start.position - o.start.position).norm() - r.model.footprint_radius - o.model.footprint_radius;
      if (gap < kStartClearance)
        out.push_back({p.robot_starts[i].where.loc,
                       "robot '" + r.name + "' starts " + shortNumber(gap, 3) + " m from robot '" + o.name +
                           "', closer than " + shortNumber(kStartClearance, 3) + " m between their bodies",
                       p.robot_starts[i].where.path});
    }
  }
  if (s.robots.empty()) return;
  s.start = s.robots.front().start;
  s.start_landmark = s.robots.front().start_landmark;
}

}  // namespace tmprl::world
