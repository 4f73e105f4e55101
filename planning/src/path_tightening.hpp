#pragma once
// PathTightener: pulls a collision-free polyline taut, toward the shortest path of its
// homotopy class. Deterministic; it needs only two questions about the obstacles: is a
// segment free, and where does a segment come closest to them.
//
//  1. Shortcut: from each kept vertex, jump to the farthest later vertex in plain view.
//  2. Relax: move each interior vertex v toward the nearest point c of the chord between
//     its neighbours a and b, pushed back out of any obstacle it enters (so a vertex on a
//     rounded corner slides along it); bisect toward c until both segments are free and the
//     path is shorter.
//  3. Pin contacts: a segment that grazes an obstacle part-way along blocks its end vertices
//     from sliding further, so the grazing point becomes a vertex of its own; relaxing again
//     lets the neighbours slide around it. Over rounds the vertices gather on the obstacles'
//     rounded corners and the path wraps them. Every segment is also split at its midpoint,
//     which frees a vertex held by a contact at its own end; collinear vertices are dropped.
// Rounds repeat until one gains less than the tolerance and pins nothing new.
//
// Each vertex carries the clearance `radius` that segments touching it must keep; a segment
// keeps the smaller of its two ends' (so a start inside the margin can still leave).

#include <functional>
#include <vector>

#include "tmprl/world/geometry.hpp"

namespace tmprl::planning {

class PathTightener {
 public:
  using SegmentFree = std::function<bool(const world::Vec2& a, const world::Vec2& b, double radius)>;
  /// The clearance at the segment's closest approach to the obstacles (capped at `cap`) and
  /// the parameter t in [0, 1] where it happens.
  using ClosestApproach =
      std::function<std::pair<double, double>(const world::Vec2& a, const world::Vec2& b, double cap)>;

  /// Moves a point straight out of the obstacles until it is `radius` clear.
  using PushOut = std::function<world::Vec2(const world::Vec2& p, double radius)>;

  PathTightener(SegmentFree free, ClosestApproach approach, PushOut push, double tolerance = 1e-4,
                int max_rounds = 12)
      : free_(std::move(free)),
        approach_(std::move(approach)),
        push_(std::move(push)),
        tolerance_(tolerance),
        max_rounds_(max_rounds) {}

  /// Tightens in place; the first and last points stay. `radii` has one entry per point.
  void tighten(std::vector<world::Vec2>& points, std::vector<double>& radii) const;

  void shortcut(std::vector<world::Vec2>& points, std::vector<double>& radii) const;
  /// Relaxation sweeps until one gains less than the tolerance; returns the total gain.
  double relax(std::vector<world::Vec2>& points, const std::vector<double>& radii) const;
  /// Pins the grazing point of every segment that touches an obstacle part-way along;
  /// returns how many it pinned.
  int pinContacts(std::vector<world::Vec2>& points, std::vector<double>& radii) const;
  /// Splits every segment longer than 2 cm at its midpoint, so that a vertex blocked by a
  /// contact at its own end gets a neighbour that can slide around the corner.
  static void splitSegments(std::vector<world::Vec2>& points, std::vector<double>& radii);
  static void dropCollinear(std::vector<world::Vec2>& points, std::vector<double>& radii);

 private:
  bool segmentFree(const std::vector<world::Vec2>& p, const std::vector<double>& r, std::size_t i,
                   std::size_t j) const {
    return free_(p[i], p[j], std::min(r[i], r[j]));
  }
  SegmentFree free_;
  ClosestApproach approach_;
  PushOut push_;
  double tolerance_;
  int max_rounds_;
};

}  // namespace tmprl::planning
