// The walls, obstacles and doors that walkers keep out of: oriented boxes in square buckets
// (BoxIndex) and, per bucket, the nearest boxes a walker can touch (WallField). See people.hpp.
#include <algorithm>
#include <cmath>

#include "people.hpp"

namespace tmprl::sim {

using world::Vec2;

// --- BoxIndex ---------------------------------------------------------------------------------

Vec2 BoxIndex::Box::nearest(const Vec2& p) const {
  const Vec2 n(-axis.y(), axis.x());
  const Vec2 d = p - centre;
  const double u = std::clamp(d.dot(axis), -half_length, half_length);
  const double v = std::clamp(d.dot(n), -half_width, half_width);
  return centre + u * axis + v * n;
}

BoxIndex::BoxIndex(const world::WorldSpec& spec, Parts parts, double bucket) : bucket_(bucket) {
  if (parts != Parts::Doors) {
    for (const auto& w : spec.walls)
      boxes_.push_back({w.center(), w.axis(), w.halfLength(), w.halfWidth(), -1});
    for (const auto& o : spec.obstacles) {
      if (o.shape == world::ObstacleSpec::Shape::Box)
        boxes_.push_back({o.pose.position, o.pose.heading(), 0.5 * o.size.x(), 0.5 * o.size.y(), -1});
      else
        boxes_.push_back({o.pose.position, Vec2(1, 0), o.radius, o.radius, -1});  // a disc, as its square
    }
  }
  if (parts != Parts::Statics)
    for (std::size_t d = 0; d < spec.doors.size(); ++d) {
      const auto& door = spec.doors[d];
      boxes_.push_back(
          {door.center, door.axis(), 0.5 * door.width, 0.5 * door.thickness, static_cast<int>(d)});
    }
  const auto [lo, hi] = spec.bounds();
  origin_ = lo - Vec2::Constant(bucket_);
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - origin_.x()) / bucket_)) + 1);
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - origin_.y()) / bucket_)) + 1);
  cells_.assign(static_cast<std::size_t>(nx_) * ny_, {});
  for (int b = 0; b < static_cast<int>(boxes_.size()); ++b) {
    const Box& box = boxes_[b];
    const double reach = std::hypot(box.half_length, box.half_width);
    const int x0 = std::max(0, static_cast<int>((box.centre.x() - reach - origin_.x()) / bucket_));
    const int x1 = std::min(nx_ - 1, static_cast<int>((box.centre.x() + reach - origin_.x()) / bucket_));
    const int y0 = std::max(0, static_cast<int>((box.centre.y() - reach - origin_.y()) / bucket_));
    const int y1 = std::min(ny_ - 1, static_cast<int>((box.centre.y() + reach - origin_.y()) / bucket_));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) cells_[static_cast<std::size_t>(y) * nx_ + x].push_back(b);
  }
  seen_.assign(boxes_.size(), 0);
}

template <class F>
void BoxIndex::near(const Vec2& p, double reach, F&& f) const {
  const int x0 = std::max(0, static_cast<int>(std::floor((p.x() - reach - origin_.x()) / bucket_)));
  const int x1 = std::min(nx_ - 1, static_cast<int>(std::floor((p.x() + reach - origin_.x()) / bucket_)));
  const int y0 = std::max(0, static_cast<int>(std::floor((p.y() - reach - origin_.y()) / bucket_)));
  const int y1 = std::min(ny_ - 1, static_cast<int>(std::floor((p.y() + reach - origin_.y()) / bucket_)));
  // A box listed in several buckets is visited once per query.
  ++query_;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      for (int b : cells_[static_cast<std::size_t>(y) * nx_ + x]) {
        if (seen_[b] == query_) continue;
        seen_[b] = query_;
        f(boxes_[b]);
      }
}

double BoxIndex::clearance(const Vec2& p, const std::vector<char>& door_closed, double cap) const {
  double best = cap;
  near(p, cap, [&](const Box& b) {
    if (b.door >= 0 && !door_closed.empty() && !door_closed[b.door]) return;
    best = std::min(best, (b.nearest(p) - p).norm());
  });
  return best;
}

// --- WallField --------------------------------------------------------------------------------

WallField::WallField(const world::WorldSpec& spec, const BoxIndex& statics, const BoxIndex& doors,
                     double reach, double cell)
    : boxes_(statics.boxes()), cell_(cell) {
  const auto [lo, hi] = spec.bounds();
  origin_ = lo - Vec2::Constant(cell_);
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - origin_.x()) / cell_)) + 2);
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - origin_.y()) / cell_)) + 2);
  first_.assign(static_cast<std::size_t>(nx_) * ny_, -1);
  second_ = first_;
  door_.assign(first_.size(), -1);
  // A cell's boxes are those nearest its centre within reach plus half its diagonal, so that
  // they are the nearest for every point of the cell that has one within reach.
  const double margin = cell_ * std::sqrt(0.5);
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix) {
      const Vec2 c = origin_ + Vec2((ix + 0.5) * cell_, (iy + 0.5) * cell_);
      const std::size_t k = static_cast<std::size_t>(iy) * nx_ + ix;
      double d1 = reach + margin, d2 = reach + margin;
      statics.near(c, reach + margin, [&](const BoxIndex::Box& b) {
        const double d = (b.nearest(c) - c).norm();
        const auto index = static_cast<std::int32_t>(&b - statics.boxes().data());
        if (d < d1) {
          d2 = d1;
          second_[k] = first_[k];
          d1 = d;
          first_[k] = index;
        } else if (d < d2) {
          d2 = d;
          second_[k] = index;
        }
      });
      double best_door = reach + margin;
      doors.near(c, best_door, [&](const BoxIndex::Box& b) {
        if (const double d = (b.nearest(c) - c).norm(); d < best_door) {
          best_door = d;
          door_[k] = static_cast<std::int16_t>(b.door);
        }
      });
    }
}

int WallField::cellOf(const Vec2& p) const {
  const int ix = static_cast<int>(std::floor((p.x() - origin_.x()) / cell_));
  const int iy = static_cast<int>(std::floor((p.y() - origin_.y()) / cell_));
  if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) return -1;
  return iy * nx_ + ix;
}

int WallField::boxesNear(const Vec2& p, const BoxIndex::Box* out[2]) const {
  const int k = cellOf(p);
  if (k < 0) return 0;
  int n = 0;
  if (first_[k] >= 0) out[n++] = &boxes_[first_[k]];
  if (second_[k] >= 0) out[n++] = &boxes_[second_[k]];
  return n;
}

int WallField::door(const Vec2& p) const {
  const int k = cellOf(p);
  return k < 0 ? -1 : door_[k];
}

}  // namespace tmprl::sim
