#pragma once
// ObstacleField: a world's static geometry as exact convex shapes, for motion planning.
//
// Every wall, door and obstacle of a WorldSpec becomes a core: an oriented rectangle or a
// disc. A disc robot of radius r stands free at p when dist(p, core) >= r for every core
// present, and a straight motion a -> b is free when the whole segment keeps that distance.
// Both checks are exact (no sampling along the segment) and look only at the cores listed
// in the buckets the point or segment passes through.
//
// Doors are cores that are present only while closed: each query takes a DoorSet saying
// which doors are open.
//
//   ObstacleField field(spec);
//   DoorSet open = DoorSet::allOpen(spec.doors.size());
//   bool ok = field.segmentFree(a, b, 0.3, open);

#include <cstdint>
#include <vector>

#include "tmprl/world/world_spec.hpp"

namespace tmprl::planning {

using world::Vec2;

/// Which doors are open. Indexed like WorldSpec::doors.
class DoorSet {
 public:
  DoorSet() = default;
  static DoorSet allOpen(std::size_t doors) { return DoorSet(doors, true); }
  static DoorSet allClosed(std::size_t doors) { return DoorSet(doors, false); }

  std::size_t size() const { return open_.size(); }
  bool open(int door) const { return open_[static_cast<std::size_t>(door)]; }
  void set(int door, bool open) { open_[static_cast<std::size_t>(door)] = open; }
  bool operator==(const DoorSet& other) const { return open_ == other.open_; }
  /// A hash of the open doors, for hash tables (equality compares the doors themselves).
  std::uint64_t hash() const;

 private:
  DoorSet(std::size_t n, bool open) : open_(n, open) {}
  std::vector<bool> open_;
};

/// One convex obstacle: an oriented rectangle or a disc.
struct Core {
  enum class Kind { Rect, Disc };
  Kind kind = Kind::Rect;
  Vec2 centre = Vec2::Zero();
  Vec2 axis = Vec2(1, 0);    ///< rect: unit direction of the half length
  double half_length = 0.0;  ///< rect
  double half_width = 0.0;   ///< rect
  double radius = 0.0;       ///< disc
  int door = -1;             ///< the door this core is, or -1
  /// A hinged door's leaf at its open angle: present while the door is open (a door's own core,
  /// the shut leaf, is present while it is closed).
  bool when_open = false;

  /// Distance from p to the shape (zero inside).
  double distance(const Vec2& p) const;
  /// Distance from the segment [a, b] to the shape (zero when they meet). With `at`, also
  /// the parameter t in [0, 1] of the segment's point a + t (b - a) nearest the shape.
  double distance(const Vec2& a, const Vec2& b, double* at = nullptr) const;
  /// True when a cheap bound shows the segment [a, b] lies farther than `r` (and a nanometre)
  /// from a rectangle: both ends beyond one of its sides. False says nothing.
  bool clearlyBeyond(const Vec2& a, const Vec2& b, double r) const;
  /// The point of the shape nearest p (p itself inside).
  Vec2 nearestPoint(const Vec2& p) const;
  /// The rectangle's corners, counter-clockwise (empty for a disc).
  std::vector<Vec2> corners() const;
};

/// The cores of a world's walls (boxes over each segment, extended by half the thickness at
/// both ends, as the simulator builds them), obstacles and doors: a door's shut leaf, and a
/// hinged door's leaf at its open angle (Core::when_open).
std::vector<Core> worldCores(const world::WorldSpec& spec);

class ObstacleField {
 public:
  /// Indexes the cores in square buckets of `bucket` metres. Queries may use any radius up to
  /// `max_radius`; larger ones throw std::invalid_argument.
  ObstacleField(std::vector<Core> cores, double max_radius, double bucket = 1.0);
  /// The world's cores (see worldCores).
  ObstacleField(const world::WorldSpec& spec, double max_radius, double bucket = 1.0);

  const std::vector<Core>& cores() const { return cores_; }
  double maxRadius() const { return max_radius_; }
  bool empty() const { return cores_.empty(); }

  /// How many doors a DoorSet for this field holds: one past the highest door of any core.
  std::size_t doors() const { return doors_; }

  /// Distance from p to the nearest present core, or `cap` if none is nearer than `cap`
  /// (cap <= max_radius). Doors open in `open` are absent; an empty DoorSet means every
  /// door is closed. Any other DoorSet must hold doors() doors (InternalError otherwise), for
  /// this and every query below.
  double clearance(const Vec2& p, const DoorSet& open, double cap) const;
  bool pointFree(const Vec2& p, double radius, const DoorSet& open) const;
  bool segmentFree(const Vec2& a, const Vec2& b, double radius, const DoorSet& open) const;
  /// Moves p straight away from the nearest present core until it stands `radius` clear of
  /// it (a few times over, for corners between two cores); p itself if it is clear already.
  Vec2 pushOut(const Vec2& p, double radius, const DoorSet& open) const;
  /// The segment's closest approach to any present core within `cap` (<= max_radius): the
  /// clearance there (or `cap`) and the segment parameter t in [0, 1] where it happens.
  std::pair<double, double> closestApproach(const Vec2& a, const Vec2& b, const DoorSet& open,
                                            double cap) const;
  /// The doors whose shut leaves come within `radius` of the segment, whatever their state (an
  /// open leaf is not counted: what is clear with every door open is clear of it, shut or not).
  void doorsNear(const Vec2& a, const Vec2& b, double radius, std::vector<int>& out) const;

 private:
  bool present(const Core& c, const DoorSet& open) const {
    if (c.door < 0) return true;
    const bool is_open = open.size() != 0 && open.open(c.door);
    return c.when_open ? is_open : !is_open;
  }
  void checkDoors(const DoorSet& open) const;
  int bucketIndex(int ix, int iy) const { return iy * nx_ + ix; }
  int bucketOf(const Vec2& p) const;
  template <class Visit>
  bool visitAlong(const Vec2& a, const Vec2& b, Visit&& visit) const;

  std::vector<Core> cores_;
  double max_radius_;
  double bucket_;
  std::size_t doors_ = 0;
  Vec2 origin_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_;  // CSR: bucket i lists items_[start_[i] .. start_[i+1])
  std::vector<std::uint32_t> items_;
};

}  // namespace tmprl::planning
