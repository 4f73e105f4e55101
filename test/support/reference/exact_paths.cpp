#include "reference/exact_paths.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace tmprl::reference {

using planning::Core;
using planning::DoorSet;
using planning::ObstacleField;
using world::Vec2;
namespace {

constexpr double kTol = 1e-6;      // metres of slack for contacts that are exact in theory
constexpr double kArcStep = 0.01;  // metres between checked points along an arc
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Tangent {
  Vec2 p, q;  // on the first and the second circle
};

// Tangent segments between circle (c1, r1) and (c2, r2): with n the line's unit normal, the
// touching points are c_i - s_i r_i n, and n . (c2 - c1) = s2 r2 - s1 r1. Taking s1 = +1
// and both signs of s2 and of n's perpendicular part gives all four (or the two of a point,
// r1 = 0, each twice).
void tangents(const Vec2& c1, double r1, const Vec2& c2, double r2, std::vector<Tangent>& out) {
  out.clear();
  const Vec2 d = c2 - c1;
  const double D = d.norm();
  if (D < 1e-12) return;
  const Vec2 u = d / D, perp(-u.y(), u.x());
  for (double s2 : {1.0, -1.0}) {
    const double c = (s2 * r2 - r1) / D;
    if (std::abs(c) > 1.0) continue;
    const double h = std::sqrt(std::max(0.0, 1.0 - c * c));
    for (double sign : {1.0, -1.0}) {
      const Vec2 n = c * u + sign * h * perp;
      out.push_back({c1 - r1 * n, c2 - s2 * r2 * n});
    }
  }
}

double angleOn(const Vec2& centre, const Vec2& p) {
  return std::atan2(p.y() - centre.y(), p.x() - centre.x());
}

}  // namespace

TangentGraph::TangentGraph(const ObstacleField& field, double radius, const DoorSet& open)
    : field_(field), radius_(radius), open_(open) {
  // The rounding circles of every present core.
  for (const Core& c : field.cores()) {
    if (c.door >= 0 && c.when_open != (open.size() > 0 && open.open(c.door))) continue;  // absent now
    if (c.kind == Core::Kind::Disc) {
      circles_.push_back({c.centre, c.radius + radius, {}});
    } else {
      for (const Vec2& corner : c.corners()) circles_.push_back({corner, radius, {}});
    }
  }
  // A circle whose every point is inside another core's grown shape can hold no node; the
  // free-segment check below drops its tangents anyway, so no separate pruning is needed.
  std::vector<Tangent> ts;
  for (int i = 0; i < static_cast<int>(circles_.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(circles_.size()); ++j) {
      tangents(circles_[i].centre, circles_[i].radius, circles_[j].centre, circles_[j].radius, ts);
      for (const Tangent& t : ts) {
        if (!segmentFree(t.p, t.q)) continue;
        const int a = static_cast<int>(nodes_.size());
        nodes_.push_back({t.p, i, angleOn(circles_[i].centre, t.p)});
        nodes_.push_back({t.q, j, angleOn(circles_[j].centre, t.q)});
        edges_.emplace_back();
        edges_.emplace_back();
        const double len = (t.q - t.p).norm();
        edges_[a].push_back({a + 1, len});
        edges_[a + 1].push_back({a, len});
        circles_[i].nodes.push_back(a);
        circles_[j].nodes.push_back(a + 1);
      }
    }
  // Arcs between angular neighbours on each circle.
  for (int ci = 0; ci < static_cast<int>(circles_.size()); ++ci) {
    auto& ids = circles_[ci].nodes;
    std::sort(ids.begin(), ids.end(), [&](int a, int b) { return nodes_[a].angle < nodes_[b].angle; });
    const int m = static_cast<int>(ids.size());
    if (m < 2) continue;
    for (int k = 0; k < m; ++k) {
      const int a = ids[k], b = ids[(k + 1) % m];
      if (!arcFree(ci, nodes_[a].angle, nodes_[b].angle)) continue;
      const double len = arcLength(ci, nodes_[a].angle, nodes_[b].angle);
      edges_[a].push_back({b, len});
      edges_[b].push_back({a, len});
    }
  }
}

bool TangentGraph::segmentFree(const Vec2& a, const Vec2& b) const {
  return field_.segmentFree(a, b, radius_ - kTol, open_);
}

// The counter-clockwise arc from `from_angle` to `to_angle`.
double TangentGraph::arcLength(int circle, double from_angle, double to_angle) const {
  double sweep = to_angle - from_angle;
  while (sweep < 0.0) sweep += 2.0 * world::kPi;
  while (sweep >= 2.0 * world::kPi) sweep -= 2.0 * world::kPi;
  return sweep * circles_[circle].radius;
}

bool TangentGraph::arcFree(int circle, double from_angle, double to_angle) const {
  const Circle& c = circles_[circle];
  const double len = arcLength(circle, from_angle, to_angle);
  const int steps = std::max(1, static_cast<int>(std::ceil(len / kArcStep)));
  const double sweep = len / c.radius;
  for (int s = 0; s <= steps; ++s) {
    const double t = from_angle + sweep * s / steps;
    const Vec2 p = c.centre + c.radius * Vec2(std::cos(t), std::sin(t));
    if (!field_.pointFree(p, radius_ - kTol, open_)) return false;
  }
  return true;
}

TangentGraph::Query TangentGraph::augment(const std::vector<Vec2>& points) const {
  Query q;
  const int n_static = static_cast<int>(nodes_.size());
  struct Temp {
    Vec2 p;
    int circle;
    double angle;
  };
  std::vector<Temp> temps;
  std::vector<std::pair<int, int>> temp_of_point;  // (point index, temp index)
  std::vector<Tangent> ts;
  for (int pi = 0; pi < static_cast<int>(points.size()); ++pi) {
    if (!field_.pointFree(points[pi], radius_ - kTol, open_)) continue;
    for (int ci = 0; ci < static_cast<int>(circles_.size()); ++ci) {
      tangents(points[pi], 0.0, circles_[ci].centre, circles_[ci].radius, ts);
      // From a point (r1 = 0) the first two tangents are the two distinct ones.
      for (std::size_t k = 0; k < std::min<std::size_t>(2, ts.size()); ++k) {
        if (!segmentFree(points[pi], ts[k].q)) continue;
        temp_of_point.emplace_back(pi, static_cast<int>(temps.size()));
        temps.push_back({ts[k].q, ci, angleOn(circles_[ci].centre, ts[k].q)});
      }
    }
  }
  const int n_temp = static_cast<int>(temps.size());
  q.first_point = n_static + n_temp;
  q.extra.assign(static_cast<std::size_t>(q.first_point) + points.size(), {});
  for (const Temp& t : temps) q.positions.push_back(t.p);
  for (const Vec2& p : points) q.positions.push_back(p);
  auto link = [&](int a, int b, double len) {
    q.extra[a].push_back({b, len});
    q.extra[b].push_back({a, len});
  };
  for (const auto& [pi, ti] : temp_of_point)
    link(q.first_point + pi, n_static + ti, (temps[ti].p - points[pi]).norm());
  // Each temporary node joins its neighbours on its circle, static or temporary.
  std::vector<std::vector<int>> on_circle(circles_.size());
  for (int ti = 0; ti < n_temp; ++ti) on_circle[temps[ti].circle].push_back(ti);
  for (int ci = 0; ci < static_cast<int>(circles_.size()); ++ci) {
    if (on_circle[ci].empty()) continue;
    std::vector<std::pair<double, int>> all;  // (angle, node id)
    for (int id : circles_[ci].nodes) all.emplace_back(nodes_[id].angle, id);
    for (int ti : on_circle[ci]) all.emplace_back(temps[ti].angle, n_static + ti);
    std::sort(all.begin(), all.end());
    const int m = static_cast<int>(all.size());
    if (m < 2) continue;
    for (int k = 0; k < m; ++k) {
      const auto& [a_angle, a] = all[k];
      const auto& [b_angle, b] = all[(k + 1) % m];
      if (a < n_static && b < n_static) continue;  // a static arc, already in the graph
      if (!arcFree(ci, a_angle, b_angle)) continue;
      link(a, b, arcLength(ci, a_angle, b_angle));
    }
  }
  for (int i = 0; i < static_cast<int>(points.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(points.size()); ++j)
      if (segmentFree(points[i], points[j]))
        link(q.first_point + i, q.first_point + j, (points[j] - points[i]).norm());
  return q;
}

Vec2 TangentGraph::position(const Query& q, int id) const {
  const int n_static = static_cast<int>(nodes_.size());
  return id < n_static ? nodes_[id].p : q.positions[id - n_static];
}

void TangentGraph::dijkstra(const Query& q, int source, std::vector<double>& dist,
                            std::vector<int>& parent) const {
  const int n = static_cast<int>(q.extra.size());
  const int n_static = static_cast<int>(nodes_.size());
  dist.assign(n, kInf);
  parent.assign(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[source] = 0.0;
  open.push({0.0, source});
  while (!open.empty()) {
    // Plain variables, not a structured binding: clang 14 cannot capture those in a lambda.
    const double d = open.top().first;
    const int u = open.top().second;
    open.pop();
    if (d > dist[u]) continue;
    auto relax = [&](const Edge& e) {
      const double nd = d + e.length;
      if (nd < dist[e.to]) {
        dist[e.to] = nd;
        parent[e.to] = u;
        open.push({nd, e.to});
      }
    };
    if (u < n_static)
      for (const Edge& e : edges_[u]) relax(e);
    for (const Edge& e : q.extra[u]) relax(e);
  }
}

ExactPath TangentGraph::shortest(const Vec2& from, const Vec2& to) const {
  const Query q = augment({from, to});
  ExactPath out;
  std::vector<double> dist;
  std::vector<int> parent;
  dijkstra(q, q.first_point, dist, parent);
  const int goal = q.first_point + 1;
  if (!std::isfinite(dist[goal])) return out;
  out.found = true;
  out.length = dist[goal];
  for (int id = goal; id >= 0; id = parent[id]) out.points.push_back(position(q, id));
  std::reverse(out.points.begin(), out.points.end());
  return out;
}

std::vector<double> TangentGraph::shortestLengths(const Vec2& from, const std::vector<Vec2>& targets) const {
  std::vector<Vec2> points{from};
  points.insert(points.end(), targets.begin(), targets.end());
  const Query q = augment(points);
  std::vector<double> dist;
  std::vector<int> parent;
  dijkstra(q, q.first_point, dist, parent);
  std::vector<double> out;
  for (std::size_t i = 0; i < targets.size(); ++i) out.push_back(dist[q.first_point + 1 + i]);
  return out;
}

}  // namespace tmprl::reference
