#pragma once
// The motion planner's roadmap as its searches read it (private to planning/).
#include <vector>

#include "tmprl/planning/obstacle_field.hpp"

namespace tmprl::planning {

// The roadmap in compressed rows: the edges start[i] .. start[i + 1] leave milestone i. What the
// search reads at every edge, its end and its length, is packed on its own; the doors an edge
// passes are looked at only for the few edges that are gated.
struct Roadmap {
  std::vector<Vec2> points;
  std::vector<int> start;
  std::vector<int> to;          // per edge: the milestone it reaches
  std::vector<double> length;   // per edge, m
  std::vector<char> gated;      // per edge: it, or the milestone it reaches, is near a door
  std::vector<int> doors_from;  // per edge, and one past the last: edge k's doors are
                                // doors[doors_from[k] .. doors_from[k + 1])
  std::vector<int> doors;
  std::vector<std::vector<int>> point_doors;  // the doors each milestone stands in
};

inline bool doorsOpen(const std::vector<int>& doors, const DoorSet& open) {
  for (int d : doors)
    if (!open.open(d)) return false;
  return true;
}

// Edge k and the milestone it reaches clear of closed doors.
inline bool edgeDoorsOpen(const Roadmap& roadmap, int k, const DoorSet& open) {
  for (int i = roadmap.doors_from[k]; i < roadmap.doors_from[k + 1]; ++i)
    if (!open.open(roadmap.doors[i])) return false;
  return doorsOpen(roadmap.point_doors[roadmap.to[k]], open);
}

}  // namespace tmprl::planning
