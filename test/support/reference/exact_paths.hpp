#pragma once
// Exact shortest paths for a disc robot among the cores of an ObstacleField: the reference
// that the sampling-based MotionPlanner is measured against (tests and `tmprl bench nav`).
//
// Grown by the robot's radius R, a rectangle core becomes a rectangle with its corners
// rounded by circles of radius R, and a disc core of radius rc a disc of radius rc + R. A
// shortest path in the free space is a chain of straight segments tangent to those circles
// and arcs along them (the tangent visibility graph). The graph holds every free tangent
// segment between two circles, every free arc between neighbouring tangent points on one
// circle, and, per query, the tangents from the start and the goal. Every path in the graph is
// collision free and the optimum is one of them, so Dijkstra on it is exact. Arcs are checked
// at points 1 cm apart, so an intrusion thinner than that could be missed, which can only make
// the reference shorter (the ratio planner / reference larger).

#include <vector>

#include "tmprl/planning/obstacle_field.hpp"

namespace tmprl::reference {

using planning::Core;
using planning::DoorSet;
using planning::ObstacleField;
using world::Vec2;

struct ExactPath {
  bool found = false;
  double length = 0.0;
  std::vector<Vec2> points;  ///< the tangent points in order (arcs are between them)
};

class TangentGraph {
 public:
  /// Builds the static graph for a robot of radius `radius` (<= field.maxRadius()) with the
  /// doors in `open` open.
  TangentGraph(const ObstacleField& field, double radius, const DoorSet& open);

  /// The shortest collision-free path from `from` to `to`; not found if either is in
  /// collision or no path exists.
  ExactPath shortest(const Vec2& from, const Vec2& to) const;
  /// Shortest lengths from `from` to each target (+inf where unreachable), in one search.
  std::vector<double> shortestLengths(const Vec2& from, const std::vector<Vec2>& targets) const;

  std::size_t circles() const { return circles_.size(); }
  std::size_t nodes() const { return nodes_.size(); }

 private:
  struct Circle {
    Vec2 centre;
    double radius;
    std::vector<int> nodes;  // sorted by angle
  };
  struct Node {
    Vec2 p;
    int circle;    // -1 for a query point
    double angle;  // on its circle
  };
  struct Edge {
    int to;
    double length;
  };
  /// The static graph plus, for one query, its points and their tangents.
  struct Query {
    std::vector<Vec2> positions;           // of nodes past the static ones
    std::vector<std::vector<Edge>> extra;  // extra edges of every node, static or not
    int first_point = 0;                   // id of the first query point
  };
  bool segmentFree(const Vec2& a, const Vec2& b) const;
  bool arcFree(int circle, double from_angle, double to_angle) const;
  double arcLength(int circle, double from_angle, double to_angle) const;
  /// The query points' tangents and arcs, and direct segments between the points.
  Query augment(const std::vector<Vec2>& points) const;
  void dijkstra(const Query& q, int source, std::vector<double>& dist, std::vector<int>& parent) const;
  Vec2 position(const Query& q, int id) const;

  const ObstacleField& field_;
  double radius_;
  DoorSet open_;
  std::vector<Circle> circles_;
  std::vector<Node> nodes_;
  std::vector<std::vector<Edge>> edges_;
};

}  // namespace tmprl::reference
