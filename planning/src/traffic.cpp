#include "traffic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tmprl::planning::detail {

double distanceToPolyline(const Vec2& p, const std::vector<Vec2>& line) {
  if (line.empty()) return std::numeric_limits<double>::infinity();
  if (line.size() == 1) return (p - line.front()).norm();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i)
    best = std::min(best, world::distanceToSegment(p, line[i], line[i + 1]));
  return best;
}

double distanceBetween(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double step) {
  double best = std::numeric_limits<double>::infinity();
  if (a.size() == 1) return distanceToPolyline(a.front(), b);
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    const Vec2 d = a[i + 1] - a[i];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / step)));
    for (int k = 0; k <= n; ++k) best = std::min(best, distanceToPolyline(a[i] + d * (double(k) / n), b));
  }
  return best;
}

}  // namespace tmprl::planning::detail
