#include "tmprl/world/scan.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tmprl/world/diagnostics.hpp"

namespace tmprl::world {

Vec2 LidarScan::point(int i) const {
  const double a = pose.yaw + angleOf(i);
  return pose.position + static_cast<double>(ranges[i]) * Vec2(std::cos(a), std::sin(a));
}

std::string scanCsvHeader() {
  return "t,x,y,yaw,angle_min,angle_increment,range_max,ranges";
}

std::string scanCsvLine(const LidarScan& s) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(4);
  out << s.time << ',' << s.pose.position.x() << ',' << s.pose.position.y() << ',' << s.pose.yaw << ',';
  out.precision(6);
  out << s.angle_min << ',' << s.angle_increment << ',';
  out.precision(3);
  out << s.range_max << ',';
  for (std::size_t i = 0; i < s.ranges.size(); ++i) out << (i ? ";" : "") << s.ranges[i];
  return out.str();
}

std::vector<LidarScan> readScansCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw LoadError({Diagnostic{{path, 0, 0}, "cannot open scan file", ""}});
  std::vector<LidarScan> out;
  std::vector<Diagnostic> errors;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if ((n == 1 && line.rfind("t,", 0) == 0) || line.empty()) continue;
    LidarScan s;
    double x = 0, y = 0;
    char c[7] = {};
    std::istringstream f(line);
    f >> s.time >> c[0] >> x >> c[1] >> y >> c[2] >> s.pose.yaw >> c[3] >> s.angle_min >> c[4] >>
        s.angle_increment >> c[5] >> s.range_max >> c[6];
    bool ok = static_cast<bool>(f);
    for (char k : c) ok = ok && k == ',';
    for (std::string r; ok && std::getline(f, r, ';');) {
      char* end = nullptr;
      const float v = std::strtof(r.c_str(), &end);
      if (end == r.c_str()) ok = false;
      s.ranges.push_back(v);
    }
    if (!ok) {
      errors.push_back(
          {{path, n, 1}, "expected t,x,y,yaw,angle_min,angle_increment,range_max,r0;r1;...", ""});
      continue;
    }
    s.pose.position = Vec2(x, y);
    out.push_back(std::move(s));
  }
  if (!errors.empty()) throw LoadError(errors);
  return out;
}

}  // namespace tmprl::world
