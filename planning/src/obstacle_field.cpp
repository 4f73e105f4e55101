#include "tmprl/planning/obstacle_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tmprl/check.hpp"

namespace tmprl::planning {
namespace {

// Liang-Barsky: whether the segment a + t (b - a), t in [0, 1], meets the box |x| <= hx,
// |y| <= hy (both in the box's frame); [t0, t1] is the part inside when it does.
bool clipToBox(const Vec2& a, const Vec2& b, double hx, double hy, double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const Vec2 d = b - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() + hx, hx - a.x(), a.y() + hy, hy - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

bool segmentMeetsBox(const Vec2& a, const Vec2& b, double hx, double hy, double* entry = nullptr) {
  double t0, t1;
  if (!clipToBox(a, b, hx, hy, t0, t1)) return false;
  if (entry) *entry = t0;
  return true;
}

double segmentParam(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  return len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
}

double boxDistance(const Vec2& p, double hx, double hy) {
  const double dx = std::max(std::abs(p.x()) - hx, 0.0);
  const double dy = std::max(std::abs(p.y()) - hy, 0.0);
  return std::hypot(dx, dy);
}

Core rectCore(const Vec2& centre, const Vec2& axis, double half_length, double half_width, int door = -1) {
  Core c;
  c.kind = Core::Kind::Rect;
  c.centre = centre;
  c.axis = axis;
  c.half_length = half_length;
  c.half_width = half_width;
  c.door = door;
  return c;
}

}  // namespace

std::uint64_t DoorSet::hash() const {
  std::uint64_t h = 1469598103934665603ull ^ open_.size();
  for (std::size_t i = 0; i < open_.size(); ++i) h = (h ^ (open_[i] ? 0x9e37u + i : i)) * 1099511628211ull;
  return h;
}

double Core::distance(const Vec2& p) const {
  if (kind == Kind::Disc) return std::max((p - centre).norm() - radius, 0.0);
  const Vec2 d = p - centre;
  const Vec2 local(d.dot(axis), world::cross(axis, d));
  return boxDistance(local, half_length, half_width);
}

double Core::distance(const Vec2& a, const Vec2& b, double* at) const {
  if (kind == Kind::Disc) {
    if (at) *at = segmentParam(centre, a, b);
    return std::max(world::distanceToSegment(centre, a, b) - radius, 0.0);
  }
  const Vec2 da = a - centre, db = b - centre;
  const Vec2 la(da.dot(axis), world::cross(axis, da)), lb(db.dot(axis), world::cross(axis, db));
  if (segmentMeetsBox(la, lb, half_length, half_width, at)) return 0.0;
  // Apart, the nearest pair of points has an endpoint of the segment or a corner of the box.
  const double d0 = boxDistance(la, half_length, half_width), d1 = boxDistance(lb, half_length, half_width);
  double best = std::min(d0, d1), best_t = d0 <= d1 ? 0.0 : 1.0;
  for (double sx : {-half_length, half_length})
    for (double sy : {-half_width, half_width}) {
      const double d = world::distanceToSegment(Vec2(sx, sy), la, lb);
      if (d < best) {
        best = d;
        best_t = segmentParam(Vec2(sx, sy), la, lb);
      }
    }
  if (at) *at = best_t;
  return best;
}

bool Core::clearlyBeyond(const Vec2& a, const Vec2& b, double r) const {
  if (kind != Kind::Rect) return false;
  // The margin dwarfs the rounding of these few operations (1e-15 m), so that distance()
  // could never have come out below r for a segment that this calls beyond it.
  constexpr double kMargin = 1e-9;
  const Vec2 da = a - centre, db = b - centre;
  const double xa = da.dot(axis), xb = db.dot(axis);
  const double ya = world::cross(axis, da), yb = world::cross(axis, db);
  const double gx = half_length + r + kMargin, gy = half_width + r + kMargin;
  return (xa >= gx && xb >= gx) || (xa <= -gx && xb <= -gx) || (ya >= gy && yb >= gy) ||
         (ya <= -gy && yb <= -gy);
}

Vec2 Core::nearestPoint(const Vec2& p) const {
  if (kind == Kind::Disc) {
    const Vec2 d = p - centre;
    const double n = d.norm();
    return n <= radius ? p : Vec2(centre + d * (radius / n));
  }
  const Vec2 d = p - centre, normal(-axis.y(), axis.x());
  const double x = std::clamp(d.dot(axis), -half_length, half_length);
  const double y = std::clamp(world::cross(axis, d), -half_width, half_width);
  return centre + x * axis + y * normal;
}

std::vector<Vec2> Core::corners() const {
  if (kind == Kind::Disc) return {};
  const Vec2 n(-axis.y(), axis.x());
  const Vec2 u = half_length * axis, w = half_width * n;
  return {centre - u - w, centre + u - w, centre + u + w, centre - u + w};
}

std::vector<Core> worldCores(const world::WorldSpec& spec) {
  std::vector<Core> cores;
  for (const auto& w : spec.walls)
    cores.push_back(rectCore(w.center(), w.axis(), w.halfLength(), w.halfWidth()));
  for (const auto& o : spec.obstacles) {
    if (o.shape == world::ObstacleSpec::Shape::Box) {
      cores.push_back(rectCore(o.pose.position, o.pose.heading(), 0.5 * o.size.x(), 0.5 * o.size.y()));
    } else {
      Core c;
      c.kind = Core::Kind::Disc;
      c.centre = o.pose.position;
      c.radius = o.radius;
      cores.push_back(c);
    }
  }
  for (std::size_t i = 0; i < spec.doors.size(); ++i) {
    const auto& d = spec.doors[i];
    cores.push_back(rectCore(d.center, d.axis(), 0.5 * d.width, 0.5 * d.thickness, static_cast<int>(i)));
  }
  for (std::size_t i = 0; i < spec.doors.size(); ++i) {
    const auto& d = spec.doors[i];
    if (d.model != world::DoorModel::Hinge) continue;
    const world::Pose2 leaf = d.leafPose(d.swing.open_angle);
    cores.push_back(
        rectCore(leaf.position, leaf.heading(), 0.5 * d.width, 0.5 * d.thickness, static_cast<int>(i)));
    cores.back().when_open = true;
  }
  return cores;
}

ObstacleField::ObstacleField(const world::WorldSpec& spec, double max_radius, double bucket)
    : ObstacleField(worldCores(spec), max_radius, bucket) {}

ObstacleField::ObstacleField(std::vector<Core> cores, double max_radius, double bucket)
    : cores_(std::move(cores)), max_radius_(max_radius), bucket_(bucket) {
  for (const auto& c : cores_) doors_ = std::max<std::size_t>(doors_, static_cast<std::size_t>(c.door + 1));
  // The grid covers every core grown by max_radius; anything outside it is free.
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  auto extent = [](const Core& c) {
    const double r = c.kind == Core::Kind::Disc ? c.radius : std::hypot(c.half_length, c.half_width);
    return r;
  };
  for (const auto& c : cores_) {
    lo = lo.cwiseMin(c.centre - Vec2::Constant(extent(c)));
    hi = hi.cwiseMax(c.centre + Vec2::Constant(extent(c)));
  }
  if (cores_.empty()) lo = hi = Vec2::Zero();
  lo -= Vec2::Constant(max_radius_ + bucket_);
  hi += Vec2::Constant(max_radius_ + bucket_);
  origin_ = lo;
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / bucket_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / bucket_)));

  // Bucket b lists every core within max_radius of b's square.
  std::vector<std::vector<std::uint32_t>> lists(static_cast<std::size_t>(nx_) * ny_);
  const double half_diag = 0.5 * bucket_ * std::sqrt(2.0);
  for (std::uint32_t k = 0; k < cores_.size(); ++k) {
    const Core& c = cores_[k];
    const double reach = extent(c) + max_radius_;
    const int x0 = std::max(0, static_cast<int>(std::floor((c.centre.x() - reach - origin_.x()) / bucket_)));
    const int x1 =
        std::min(nx_ - 1, static_cast<int>(std::floor((c.centre.x() + reach - origin_.x()) / bucket_)));
    const int y0 = std::max(0, static_cast<int>(std::floor((c.centre.y() - reach - origin_.y()) / bucket_)));
    const int y1 =
        std::min(ny_ - 1, static_cast<int>(std::floor((c.centre.y() + reach - origin_.y()) / bucket_)));
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix) {
        const Vec2 mid = origin_ + Vec2((ix + 0.5) * bucket_, (iy + 0.5) * bucket_);
        if (c.distance(mid) <= max_radius_ + half_diag) lists[bucketIndex(ix, iy)].push_back(k);
      }
  }
  start_.assign(lists.size() + 1, 0);
  for (std::size_t i = 0; i < lists.size(); ++i)
    start_[i + 1] = start_[i] + static_cast<std::uint32_t>(lists[i].size());
  items_.reserve(start_.back());
  for (const auto& l : lists) items_.insert(items_.end(), l.begin(), l.end());
}

void ObstacleField::checkDoors(const DoorSet& open) const {
  TMPRL_CHECK(
      open.size() == 0 || open.size() == doors_,
      "a DoorSet of " + std::to_string(open.size()) + " doors for a field of " + std::to_string(doors_));
}

// The bucket that lists every core within max_radius of p (outside the grid, none is).
int ObstacleField::bucketOf(const Vec2& p) const {
  const int ix = std::clamp(static_cast<int>(std::floor((p.x() - origin_.x()) / bucket_)), 0, nx_ - 1);
  const int iy = std::clamp(static_cast<int>(std::floor((p.y() - origin_.y()) / bucket_)), 0, ny_ - 1);
  return bucketIndex(ix, iy);
}

double ObstacleField::clearance(const Vec2& p, const DoorSet& open, double cap) const {
  checkDoors(open);
  if (cap > max_radius_) throw std::invalid_argument("ObstacleField: clearance cap above max_radius");
  const int b = bucketOf(p);
  double best = cap;
  for (std::uint32_t i = start_[b]; i < start_[b + 1]; ++i) {
    const Core& c = cores_[items_[i]];
    if (present(c, open) && !c.clearlyBeyond(p, p, best)) best = std::min(best, c.distance(p));
  }
  return best;
}

// clearance(p, open, radius) >= radius, stopping at the first present core nearer than radius.
bool ObstacleField::pointFree(const Vec2& p, double radius, const DoorSet& open) const {
  checkDoors(open);
  if (radius > max_radius_) throw std::invalid_argument("ObstacleField: clearance cap above max_radius");
  const int b = bucketOf(p);
  for (std::uint32_t i = start_[b]; i < start_[b + 1]; ++i) {
    const Core& c = cores_[items_[i]];
    if (present(c, open) && !c.clearlyBeyond(p, p, radius) && c.distance(p) < radius) return false;
  }
  return true;
}

// Calls visit(bucket) for every bucket the segment passes through (Amanatides-Woo), in order,
// until visit returns false; returns false if it did.
template <class Visit>
bool ObstacleField::visitAlong(const Vec2& a0, const Vec2& b0, Visit&& visit) const {
  // Clip to the grid; outside it nothing is near.
  const Vec2 size(nx_ * bucket_, ny_ * bucket_);
  const Vec2 half = 0.5 * size, mid = origin_ + half;
  Vec2 a = a0 - mid, b = b0 - mid;
  {
    double t0, t1;
    if (!clipToBox(a, b, half.x(), half.y(), t0, t1)) return true;
    const Vec2 d = b - a;
    const Vec2 a1 = a + t0 * d, b1 = a + t1 * d;
    a = a1 + mid - origin_;
    b = b1 + mid - origin_;
  }
  int ix = std::clamp(static_cast<int>(std::floor(a.x() / bucket_)), 0, nx_ - 1);
  int iy = std::clamp(static_cast<int>(std::floor(a.y() / bucket_)), 0, ny_ - 1);
  const int ex = std::clamp(static_cast<int>(std::floor(b.x() / bucket_)), 0, nx_ - 1);
  const int ey = std::clamp(static_cast<int>(std::floor(b.y() / bucket_)), 0, ny_ - 1);
  const Vec2 d = b - a;
  const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double dtx = d.x() != 0.0 ? bucket_ / std::abs(d.x()) : inf;
  const double dty = d.y() != 0.0 ? bucket_ / std::abs(d.y()) : inf;
  double tx = d.x() != 0.0 ? ((ix + (sx > 0 ? 1 : 0)) * bucket_ - a.x()) / d.x() : inf;
  double ty = d.y() != 0.0 ? ((iy + (sy > 0 ? 1 : 0)) * bucket_ - a.y()) / d.y() : inf;
  for (int guard = nx_ + ny_ + 2; guard > 0; --guard) {
    if (!visit(bucketIndex(ix, iy))) return false;
    if (ix == ex && iy == ey) break;
    if (tx < ty) {
      ix += sx;
      tx += dtx;
    } else {
      iy += sy;
      ty += dty;
    }
    if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_) break;
  }
  return true;
}

bool ObstacleField::segmentFree(const Vec2& a, const Vec2& b, double radius, const DoorSet& open) const {
  checkDoors(open);
  if (radius > max_radius_) throw std::invalid_argument("ObstacleField: radius above max_radius");
  return visitAlong(a, b, [&](int bucket) {
    for (std::uint32_t i = start_[bucket]; i < start_[bucket + 1]; ++i) {
      const Core& c = cores_[items_[i]];
      if (present(c, open) && !c.clearlyBeyond(a, b, radius) && c.distance(a, b) < radius) return false;
    }
    return true;
  });
}

Vec2 ObstacleField::pushOut(const Vec2& p0, double radius, const DoorSet& open) const {
  checkDoors(open);
  Vec2 p = p0;
  for (int iteration = 0; iteration < 4; ++iteration) {
    const int ix = std::clamp(static_cast<int>(std::floor((p.x() - origin_.x()) / bucket_)), 0, nx_ - 1);
    const int iy = std::clamp(static_cast<int>(std::floor((p.y() - origin_.y()) / bucket_)), 0, ny_ - 1);
    const int b = bucketIndex(ix, iy);
    const Core* nearest = nullptr;
    double best = radius;
    for (std::uint32_t i = start_[b]; i < start_[b + 1]; ++i) {
      const Core& c = cores_[items_[i]];
      if (!present(c, open) || c.clearlyBeyond(p, p, best)) continue;
      const double d = c.distance(p);
      if (d < best) {
        best = d;
        nearest = &c;
      }
    }
    if (!nearest) return p;
    const Vec2 q = nearest->nearestPoint(p);
    const Vec2 away = p - q;
    if (away.norm() < 1e-12) return p;  // inside the core: no direction to push in
    p = q + away.normalized() * (radius * (1.0 + 1e-9) + 1e-12);
  }
  return p;
}

std::pair<double, double> ObstacleField::closestApproach(const Vec2& a, const Vec2& b, const DoorSet& open,
                                                         double cap) const {
  checkDoors(open);
  double best = cap, best_t = 0.0;
  visitAlong(a, b, [&](int bucket) {
    for (std::uint32_t i = start_[bucket]; i < start_[bucket + 1]; ++i) {
      const Core& c = cores_[items_[i]];
      if (!present(c, open) || c.clearlyBeyond(a, b, best)) continue;
      double t = 0.0;
      const double d = c.distance(a, b, &t);
      if (d < best) {
        best = d;
        best_t = t;
      }
    }
    return true;
  });
  return {best, best_t};
}

void ObstacleField::doorsNear(const Vec2& a, const Vec2& b, double radius, std::vector<int>& out) const {
  out.clear();
  visitAlong(a, b, [&](int bucket) {
    for (std::uint32_t i = start_[bucket]; i < start_[bucket + 1]; ++i) {
      const Core& c = cores_[items_[i]];
      if (c.door < 0 || c.when_open || std::find(out.begin(), out.end(), c.door) != out.end()) continue;
      if (c.distance(a, b) < radius) out.push_back(c.door);
    }
    return true;
  });
}

}  // namespace tmprl::planning
