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

const char* peopleCsvHeader() {
  return "t,name,x,y,radius";
}

std::string peopleCsvLine(const PersonSample& p) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(3);
  out << p.t << ',' << p.name << ',';
  out.precision(4);
  out << p.position.x() << ',' << p.position.y() << ',' << p.radius;
  return out.str();
}

PeopleRecord readPeopleCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw LoadError({Diagnostic{{path, 0, 0}, "cannot open people file", ""}});
  PeopleRecord out;
  std::vector<Diagnostic> errors;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (n == 1 && line.rfind("t,", 0) == 0) continue;  // the header
    if (line.empty()) continue;
    // t,name,x,y,radius: the name is the one field that is not a number.
    const auto c1 = line.find(','), c2 = c1 == std::string::npos ? c1 : line.find(',', c1 + 1);
    PersonSample p;
    double x = 0, y = 0;
    char a = 0, b = 0;
    std::istringstream head(line.substr(0, c1 == std::string::npos ? 0 : c1));
    std::istringstream tail(c2 == std::string::npos ? std::string() : line.substr(c2 + 1));
    if (c2 == std::string::npos || c2 == c1 + 1 || !(head >> p.t) ||
        !(tail >> x >> a >> y >> b >> p.radius) || a != ',' || b != ',' || !(tail >> std::ws).eof()) {
      errors.push_back({{path, n, 1}, "expected t,name,x,y,radius, got '" + line + "'", ""});
      continue;
    }
    p.name = line.substr(c1 + 1, c2 - c1 - 1);
    p.position = Vec2(x, y);
    if (!out.empty() && p.t < out.back().t)
      errors.push_back({{path, n, 1}, "times go back (" + line + ")", ""});
    out.push_back(p);
  }
  if (!errors.empty()) throw LoadError(errors);
  return out;
}

void writePeopleCsv(const std::string& path, const PeopleRecord& people) {
  std::ofstream out(path);
  out << peopleCsvHeader() << '\n';
  for (const auto& p : people) out << peopleCsvLine(p) << '\n';
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::vector<PersonSample> peopleAt(const PeopleRecord& people, double t, double max_age) {
  // The first sample after t; the time just before it is the one shown.
  auto end = std::upper_bound(people.begin(), people.end(), t,
                              [](double v, const PersonSample& p) { return v < p.t; });
  if (end == people.begin()) return {};
  const double shown = std::prev(end)->t;
  if (t - shown > max_age) return {};
  auto begin = end;
  while (begin != people.begin() && std::prev(begin)->t == shown) --begin;
  return {begin, end};
}

}  // namespace tmprl::world
