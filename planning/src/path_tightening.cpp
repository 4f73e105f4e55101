#include "path_tightening.hpp"

#include <algorithm>
#include <cmath>

#include "tmprl/planning/motion_planner.hpp"

namespace tmprl::planning {
namespace {

using world::Vec2;

constexpr int kBisections = 12;
constexpr int kMaxSweeps = 200;
constexpr double kStopGainFraction =
    0.1;                             // relaxation stops when a sweep gains less than this of the tolerance
constexpr double kTouch = 2e-3;      // metres: a segment this close to its clearance grazes
constexpr double kMinPinGap = 0.01;  // metres: no pin closer than this to a segment's end
// Vertices are pushed out this much beyond their clearance, so that the chord between two
// neighbours on one rounded corner (up to ~2 acos(r / (r + slack)) apart) stays clear of it.
constexpr double kPushSlack = 1e-3;

// The turn at b of the polyline a -> b -> c, radians in [0, pi].
double turnAngle(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 u = b - a, v = c - b;
  const double nu = u.norm(), nv = v.norm();
  if (nu < 1e-12 || nv < 1e-12) return 0.0;
  return std::atan2(std::abs(world::cross(u, v)), u.dot(v));
}

Vec2 closestOnSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  if (len2 < 1e-24) return a;
  const double t = std::clamp((p - a).dot(d) / len2, 0.0, 1.0);
  return a + t * d;
}

}  // namespace

void PathTightener::tighten(std::vector<Vec2>& points, std::vector<double>& radii) const {
  if (points.size() < 3) return;
  shortcut(points, radii);
  double previous = pathLength(points);
  for (int round = 0; round < max_rounds_ && points.size() >= 3; ++round) {
    relax(points, radii);
    dropCollinear(points, radii);
    const double now = pathLength(points);
    if (previous - now < tolerance_ && round > 0) break;
    previous = now;
    if (round + 1 < max_rounds_) {
      pinContacts(points, radii);
      splitSegments(points, radii);
    }
  }
}

int PathTightener::pinContacts(std::vector<Vec2>& p, std::vector<double>& r) const {
  std::vector<Vec2> out{p.front()};
  std::vector<double> out_r{r.front()};
  int pinned = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const Vec2 a = p[i - 1], b = p[i];
    const double len = (b - a).norm();
    const double radius = std::min(r[i - 1], r[i]);
    if (len > 2.0 * kMinPinGap) {
      const auto [clearance, t] = approach_(a, b, radius + kTouch);
      if (clearance < radius + kTouch && t * len > kMinPinGap && (1.0 - t) * len > kMinPinGap) {
        out.push_back(a + t * (b - a));
        out_r.push_back(radius);
        ++pinned;
      }
    }
    out.push_back(b);
    out_r.push_back(r[i]);
  }
  p.swap(out);
  r.swap(out_r);
  return pinned;
}

void PathTightener::splitSegments(std::vector<Vec2>& p, std::vector<double>& r) {
  std::vector<Vec2> out{p.front()};
  std::vector<double> out_r{r.front()};
  for (std::size_t i = 1; i < p.size(); ++i) {
    if ((p[i] - p[i - 1]).norm() > 2.0 * kMinPinGap) {
      out.push_back(0.5 * (p[i - 1] + p[i]));
      out_r.push_back(std::min(r[i - 1], r[i]));
    }
    out.push_back(p[i]);
    out_r.push_back(r[i]);
  }
  p.swap(out);
  r.swap(out_r);
}

void PathTightener::shortcut(std::vector<Vec2>& points, std::vector<double>& radii) const {
  std::vector<Vec2> out{points.front()};
  std::vector<double> out_r{radii.front()};
  std::size_t i = 0;
  while (i + 1 < points.size()) {
    std::size_t j = points.size() - 1;
    while (j > i + 1 && !segmentFree(points, radii, i, j)) --j;
    out.push_back(points[j]);
    out_r.push_back(radii[j]);
    i = j;
  }
  points.swap(out);
  radii.swap(out_r);
}

double PathTightener::relax(std::vector<Vec2>& p, const std::vector<double>& r) const {
  const std::size_t n = p.size();
  if (n < 3) return 0.0;
  std::vector<char> dirty(n, 1), next(n, 0);
  double total = 0.0;
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    double gain = 0.0;
    std::fill(next.begin(), next.end(), 0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      if (!dirty[i]) continue;
      const Vec2 a = p[i - 1], b = p[i + 1], v = p[i];
      const Vec2 target = closestOnSegment(v, a, b);
      if ((target - v).norm() < 1e-9) continue;
      const double ra = std::min(r[i - 1], r[i]), rb = std::min(r[i], r[i + 1]);
      const double before = (v - a).norm() + (b - v).norm();
      // A candidate at fraction t of the way to the chord, pushed out past this vertex's clearance.
      auto candidate = [&](double t) { return push_(v + t * (target - v), r[i] + kPushSlack); };
      auto better = [&](const Vec2& w) {
        return (w - a).norm() + (b - w).norm() < before - 1e-12 && free_(a, w, ra) && free_(w, b, rb);
      };
      Vec2 w = candidate(1.0);
      if (!better(w)) {
        double lo = 0.0, hi = 1.0;
        bool found = false;
        for (int k = 0; k < kBisections; ++k) {
          const double mid = 0.5 * (lo + hi);
          const Vec2 c = candidate(mid);
          if (better(c)) {
            lo = mid;
            w = c;
            found = true;
          } else {
            hi = mid;
          }
        }
        if (!found) continue;
      }
      const double after = (w - a).norm() + (b - w).norm();
      p[i] = w;
      gain += before - after;
      next[i - 1] = next[i] = next[i + 1] = 1;
    }
    total += gain;
    dirty.swap(next);
    if (gain < kStopGainFraction * tolerance_) break;
  }
  return total;
}

void PathTightener::dropCollinear(std::vector<Vec2>& p, std::vector<double>& r) {
  if (p.size() < 3) return;
  std::vector<Vec2> out{p.front()};
  std::vector<double> out_r{r.front()};
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    // Dropping a vertex on the line of its kept predecessor and its successor leaves the
    // path's points as they were, so no check is needed.
    if (turnAngle(out.back(), p[i], p[i + 1]) < 1e-6 || (p[i] - out.back()).norm() < 1e-9) continue;
    out.push_back(p[i]);
    out_r.push_back(r[i]);
  }
  out.push_back(p.back());
  out_r.push_back(r.back());
  p.swap(out);
  r.swap(out_r);
}

}  // namespace tmprl::planning
