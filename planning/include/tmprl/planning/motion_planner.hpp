#pragma once
// MotionPlanner: the global planner. Plans collision-free 2D paths for the disc robot over a
// world's static geometry (walls, obstacles, and the doors that a query says are closed),
// with every obstacle grown by the footprint radius plus a margin.
//
// How it plans (docs/navigation.md has the measurements behind each choice):
//  1. A roadmap, built once per planner by OMPL's PRM* (k-nearest connections with
//     k = e (1 + 1/d) log n) over seeded samples: first the world's own query points
//     (landmarks, door approach poses and doorways), then a randomly shifted Halton sequence.
//     Validity and motions are checked exactly against the ObstacleField, with every door
//     open; each edge remembers the doors it passes, so one roadmap serves every DoorSet.
//  2. A query joins the start and the goal to their nearest visible milestones and runs A*
//     over the edges that the query's closed doors (and extra obstacles) leave free.
//  3. The roadmap path is tightened: greedy shortcuts, then repeated rounds that slide each
//     vertex toward the chord of its neighbours as far as the clearance allows, subdividing
//     where the path bends around a corner. The result is within a fraction of a percent of
//     the shortest path of the same homotopy class.
// Paths and costs are cached per exact (from, to, doors); the TMP inner loop asks for the same
// pairs again and again, and a cached answer is bit for bit what planning again would give. A planner is not
// thread-safe; give each thread its own.
//
//   MotionPlanner planner(spec, seed);
//   MotionPath p = planner.plan(from, to, DoorSet::allOpen(spec.doors.size()));
//   if (p.status == PathStatus::Exact) follow(p.points);

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tmprl/planning/obstacle_field.hpp"

namespace tmprl::planning {

enum class PathStatus {
  Exact,         ///< a path to the goal
  Approximate,   ///< no path to the goal; the path ends at the reachable point nearest it
  NoPath,        ///< the goal cannot be reached
  InvalidStart,  ///< the start is in collision (closer to an obstacle than the footprint)
  InvalidGoal,   ///< the goal is in collision
};
std::string toString(PathStatus status);

struct MotionPath {
  PathStatus status = PathStatus::NoPath;
  std::vector<Vec2> points;  ///< from the start to the goal (or the approximate end)
  double length = 0.0;       ///< metres
  bool ok() const { return status == PathStatus::Exact; }
};

struct MotionPlannerConfig {
  double margin = 0.08;             ///< metres added to the footprint radius
  double milestone_spacing = 0.45;  ///< metres; the roadmap has about free area / spacing^2 milestones
  int max_milestones = 20000;
  int connect_candidates = 24;     ///< nearest milestones tried when joining a query point
  double refine_tolerance = 1e-4;  ///< metres; tightening stops when a round gains less
  bool cache = true;
};

/// Extra obstacles for one query, on top of the world's: points (such as lidar returns), each
/// grown by the planning radius plus its own radius.
struct ExtraObstacles {
  std::vector<Vec2> points;
  double radius = 0.0;
};

struct PlanOptions {
  const ExtraObstacles* extra = nullptr;
  bool allow_approximate = false;
  /// Look up and store the answer in the cache (off for one-off queries, such as the
  /// Navigator's from wherever the robot stands).
  bool use_cache = true;
  /// Metres: tightening stops when a round gains less; 0 for MotionPlannerConfig's. A detour
  /// around obstacles seen on the way needs centimetres, not tenths of a millimetre.
  double refine_tolerance = 0.0;
};

class MotionPlanner {
 public:
  MotionPlanner(const world::WorldSpec& spec, std::uint64_t seed, MotionPlannerConfig config = {});
  ~MotionPlanner();
  MotionPlanner(const MotionPlanner&) = delete;
  MotionPlanner& operator=(const MotionPlanner&) = delete;
  /// Another planner on this one's roadmap, shared and not copied, with a cache of its own: one
  /// per thread, one roadmap in memory. It plans exactly as this one does (the roadmap is
  /// never changed after it is built, and a cache returns what it would compute).
  std::unique_ptr<MotionPlanner> share() const;

  /// A path from `from` to `to` with the doors in `open` open. The start and goal may lie
  /// within the margin of an obstacle (the robot often stops there); closer than the
  /// footprint radius they are invalid.
  MotionPath plan(const Vec2& from, const Vec2& to, const DoorSet& open, const PlanOptions& options = {});
  /// The length of plan(from, to, open), cached; +inf when there is no path.
  double cost(const Vec2& from, const Vec2& to, const DoorSet& open);

  /// Footprint radius plus margin: the clearance every planned path keeps.
  double radius() const;
  double footprintRadius() const;
  const ObstacleField& field() const;
  std::size_t milestones() const;
  std::size_t roadmapEdges() const;
  std::size_t cacheSize() const;
  void clearCache();

 private:
  struct Impl;
  explicit MotionPlanner(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// The OMPL version the motion planner was built with, e.g. "1.5.2".
std::string omplVersion();

/// Total length of a polyline.
double pathLength(const std::vector<Vec2>& points);

}  // namespace tmprl::planning
