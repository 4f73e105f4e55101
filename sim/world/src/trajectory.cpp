#include "tmprl/world/trajectory.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tmprl/world/diagnostics.hpp"

namespace tmprl::world {

Trajectory readTrajectoryCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw LoadError({Diagnostic{{path, 0, 0}, "cannot open trajectory file", ""}});
  Trajectory out;
  std::vector<Diagnostic> errors;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (n == 1 && line.rfind("t,", 0) == 0) continue;  // the header
    if (line.empty()) continue;
    TrajectorySample p;
    double x = 0, y = 0;
    char c1 = 0, c2 = 0, c3 = 0;
    std::istringstream fields(line);
    if (!(fields >> p.t >> c1 >> x >> c2 >> y >> c3 >> p.pose.yaw) || c1 != ',' || c2 != ',' || c3 != ',') {
      errors.push_back({{path, n, 1}, "expected t,x,y,yaw numbers, got '" + line + "'", ""});
      continue;
    }
    p.pose.position = Vec2(x, y);
    out.push_back(p);
  }
  if (!errors.empty()) throw LoadError(errors);
  return out;
}

void writeTrajectoryCsv(const std::string& path, const Trajectory& trajectory) {
  std::ofstream out(path);
  out << "t,x,y,yaw\n";
  out.setf(std::ios::fixed);
  for (const auto& p : trajectory) {
    out.precision(3);
    out << p.t << ',';
    out.precision(4);
    out << p.pose.position.x() << ',' << p.pose.position.y() << ',' << p.pose.yaw << '\n';
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::vector<Vec2> positions(const Trajectory& trajectory) {
  std::vector<Vec2> out;
  for (const auto& p : trajectory) out.push_back(p.pose.position);
  return out;
}

Pose2 poseAt(const Trajectory& trajectory, double t) {
  if (trajectory.empty()) return {};
  auto it = std::upper_bound(trajectory.begin(), trajectory.end(), t,
                             [](double v, const TrajectorySample& p) { return v < p.t; });
  return it == trajectory.begin() ? trajectory.front().pose : std::prev(it)->pose;
}

}  // namespace tmprl::world
