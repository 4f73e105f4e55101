// Room segmentation, step 1: the clearance, the critical points on the free space's Voronoi graph
// and their critical lines, and which of them are doorways (segmentation.hpp, steps 1-3).
#include <algorithm>
#include <cmath>

#include "segmenter.hpp"

namespace tmprl::world::segmenting {

// Blocked cells, their components, the specks that are noise, both distance transforms, and
// the cells the validation raster leaves free.
void Segmenter::prepare() {
  blocked_.assign(n_, 0);
  for (int c = 0; c < n_; ++c) blocked_[c] = map_.cells[c] != OccupancyMap::Free;
  blocked_size_ = components8(blocked_, w_, h_, blocked_comp_);
  const int speck = static_cast<int>(p_.speck_area / (res_ * res_));
  std::vector<std::uint8_t> cleaned = blocked_;
  for (int c = 0; c < n_; ++c)
    if (blocked_[c] && blocked_size_[blocked_comp_[c]] <= speck) cleaned[c] = 0;
  distanceTransform(cleaned, w_, h_, d2_, near_);
  std::vector<std::int32_t> unused;
  distanceTransform(blocked_, w_, h_, d2_walls_, unused);
  // The validation raster blocks a 5 cm cell whose centre lies within 3/4 of a cell of a wall
  // box; a map cell is kept when no such raster cell can fall inside it (its centre is farther
  // than that plus half a raster cell's diagonal from every blocked box).
  const double need = 0.75 * 0.05 + 0.5 * 0.05 * std::sqrt(2.0);
  const int reach = static_cast<int>(std::ceil(need / res_)) + 1;
  segmentable_.assign(n_, 0);
  for (int c = 0; c < n_; ++c) {
    if (blocked_[c]) continue;
    const double dc = metres(d2_walls_[c]);
    if (dc - 0.5 * res_ * std::sqrt(2.0) > need) {
      segmentable_[c] = 1;
      continue;
    }
    if (dc - 0.5 * res_ <= need) continue;
    const int cx = c % w_, cy = c / w_;
    bool clear = true;
    for (int dy = -reach; dy <= reach && clear; ++dy)
      for (int dx = -reach; dx <= reach && clear; ++dx) {
        const int x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= w_ || y >= h_ || !blocked_[y * w_ + x]) continue;
        const double ex = std::max(0.0, std::abs(dx) - 0.5) * res_,
                     ey = std::max(0.0, std::abs(dy) - 0.5) * res_;
        if (ex * ex + ey * ey <= need * need) clear = false;
      }
    segmentable_[c] = clear;
  }
}

// Critical points: cells of the free space's Voronoi graph (where the nearest blocked cells of
// two neighbouring cells lie apart, the two sides of a passage) whose clearance is doorway-wide
// and lowest among the graph's cells around them. Each is tested narrowest first; one within
// half a doorway of a line already taken is the same doorway.
void Segmenter::findCriticalPoints() {
  const int jump = 3;  // cells between the nearest blocked cells of two neighbours on the graph
  std::vector<std::uint8_t> graph(n_, 0);
  const double lo = 0.5 * p_.door_width_min, hi = 0.5 * (p_.door_width_max + 3.0 * res_);
  for (int c = 0; c < n_; ++c) {
    if (!segmentable_[c] || near_[c] < 0) continue;
    const double s = metres(d2_[c]);
    if (s < lo || s > hi) continue;
    const int cx = c % w_, cy = c / w_;
    const int fx = near_[c] % w_, fy = near_[c] / w_;
    for (int n :
         {cx + 1 < w_ ? c + 1 : -1, cy + 1 < h_ ? c + w_ : -1, cx > 0 ? c - 1 : -1, cy > 0 ? c - w_ : -1}) {
      if (n < 0 || near_[n] < 0 || blocked_[n]) continue;
      const int gx = near_[n] % w_ - fx, gy = near_[n] / w_ - fy;
      if (gx * gx + gy * gy >= jump * jump) {
        graph[c] = 1;
        break;
      }
    }
  }
  std::vector<int> points;
  for (int c = 0; c < n_; ++c)
    if (graph[c]) points.push_back(c);
  std::sort(points.begin(), points.end(),
            [&](int a, int b) { return d2_[a] != d2_[b] ? d2_[a] < d2_[b] : a < b; });
  std::vector<int> stamp(n_, -1);
  std::vector<std::uint8_t> claimed(n_, 0);
  int visit = 0;
  for (int c : points) {
    ++critical_points_;
    if (claimed[c]) continue;  // within half a doorway of one taken already
    Candidate cand;
    if (!criticalLine(c, cand)) continue;
    if (cand.width < p_.door_width_min || cand.width > p_.door_width_max) continue;
    const int structure = static_cast<int>(p_.structure_area / (res_ * res_));
    // A jamb of furniture (a chair, a bin, a column) is no jamb.
    if (blocked_size_[blocked_comp_[cand.jamb[0]]] < structure ||
        blocked_size_[blocked_comp_[cand.jamb[1]]] < structure)
      continue;
    if (!wallEnd(cand, 0) || !wallEnd(cand, 1)) continue;
    const double s = metres(d2_[c]);
    const double need = std::max(p_.widening_ratio * s, s + p_.widening_margin);
    const auto need2 = static_cast<std::int32_t>(std::ceil((need / res_) * (need / res_)));
    if (!widens(cand, +1.0, need2, stamp, visit) || !widens(cand, -1.0, need2, stamp, visit)) continue;
    claim(cand, claimed);
    doors_.push_back(cand);
  }
}

// Marks the cells within half the door's width (at least 0.3 m) of its line: a critical point
// there is the same doorway.
void Segmenter::claim(const Candidate& cand, std::vector<std::uint8_t>& claimed) const {
  const Vec2 a = centre(cand.jamb[0]), b = centre(cand.jamb[1]);
  const double reach = std::max(0.5 * cand.width, 0.3);
  const int k = static_cast<int>(std::ceil(reach / res_)) + 1;
  const int x0 = std::min(cand.jamb[0] % w_, cand.jamb[1] % w_) - k;
  const int x1 = std::max(cand.jamb[0] % w_, cand.jamb[1] % w_) + k;
  const int y0 = std::min(cand.jamb[0] / w_, cand.jamb[1] / w_) - k;
  const int y1 = std::max(cand.jamb[0] / w_, cand.jamb[1] / w_) + k;
  for (int y = std::max(0, y0); y <= std::min(h_ - 1, y1); ++y)
    for (int x = std::max(0, x0); x <= std::min(w_ - 1, x1); ++x)
      if (distanceToSegment(map_.cellCenter(x, y), a, b) < reach) claimed[y * w_ + x] = 1;
}

// The critical line of a critical point: its nearest blocked cell, and the nearest blocked
// cell on the far side of it (more than 120 degrees away as seen from the point), the two
// basis points of Thrun's critical line. Specks are passed over.
bool Segmenter::criticalLine(int c, Candidate& cand) const {
  const int f1 = near_[c];
  if (f1 < 0) return false;
  const int cx = c % w_, cy = c / w_;
  const double ux = f1 % w_ - cx, uy = f1 / w_ - cy, ul = std::hypot(ux, uy);
  if (ul < 1e-9) return false;
  const int speck = static_cast<int>(p_.speck_area / (res_ * res_));
  const int r = static_cast<int>(std::ceil(ul)) + 3;
  int best = -1, best_d2 = r * r + 1;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const int d2 = dx * dx + dy * dy;
      if (d2 >= best_d2) continue;
      const int x = cx + dx, y = cy + dy;
      if (x < 0 || y < 0 || x >= w_ || y >= h_) continue;
      const int q = y * w_ + x;
      if (!blocked_[q] || blocked_size_[blocked_comp_[q]] <= speck) continue;
      // More than 120 degrees around from the first basis point: cos < -1/2.
      const double along = dx * ux + dy * uy;
      if (along >= 0.0 || along * along < 0.25 * d2 * ul * ul) continue;
      best_d2 = d2;
      best = q;
    }
  if (best < 0) return false;
  cand.saddle = c;
  cand.jamb[0] = f1;
  cand.jamb[1] = best;
  cand.width = (centre(best) - centre(f1)).norm() - res_;
  return true;
}

// Whether jamb k is the end of a wall that the door's line runs through: beyond it, along the
// line, the blocked cells form a band across the line no thicker than wall_thickness_max with
// free space on both of its sides; or the line passes the end of a wall that runs across it
// (two doorways side by side, a partition between them), which is blocked on one side of the
// line for more than that and free within half of it on the other. A desk or a table is
// thicker; a line that meets a wall head-on runs into the wall's length on both sides.
bool Segmenter::wallEnd(const Candidate& cand, int k) const {
  const Vec2 a = centre(cand.jamb[k]), b = centre(cand.jamb[1 - k]);
  const Vec2 out = (a - b).normalized(), n(-out.y(), out.x());
  const double cap = 2.0 * p_.wall_thickness_max;
  int thin = 0, samples = 0;
  for (double beyond : {1.0, 2.0, 3.0}) {
    const Vec2 q = a + beyond * res_ * out;
    const int cq = cellAt(q);
    if (cq < 0 || !blocked_[cq]) continue;  // the wall ends here: a stub, measured before
    ++samples;
    double run[2];
    for (int side = 0; side < 2; ++side) {
      double t = 0.0;
      for (; t <= cap; t += 0.5 * res_) {
        const int m = cellAt(q + (side ? -t : t) * n);
        if (m < 0 || !blocked_[m]) break;
      }
      run[side] = t;
    }
    const double shorter = std::min(run[0], run[1]), longer = std::max(run[0], run[1]);
    const bool band = longer <= cap && run[0] + run[1] <= p_.wall_thickness_max + res_;
    const bool end_of_wall = shorter <= 0.5 * p_.wall_thickness_max && longer > cap;
    if (band || end_of_wall) ++thin;
  }
  return samples == 0 || 2 * thin >= samples;
}

// Whether the free space on one side of the candidate's line (sign: along its normal) opens
// up within widening_reach of the line: it widens (core_area of cells with clearance need2),
// or it runs sideways past both jambs by sideways_margin, as a corridor does beyond a doorway
// as wide as itself.
bool Segmenter::widens(const Candidate& cand, double sign, std::int32_t need2, std::vector<int>& stamp,
                       int& visit) {
  ++visit;
  const Vec2 a = centre(cand.jamb[0]), b = centre(cand.jamb[1]);
  const double len = (b - a).norm();
  const Vec2 u = (b - a) / len, n(-u.y(), u.x());
  for (double t = 0.0; t <= len; t += 0.25 * res_)  // the line is a wall for this search
    if (const int q = cellAt(a + t * u); q >= 0) stamp[q] = visit;
  std::vector<std::pair<int, int>> queue;
  for (double f : {0.3, 0.5, 0.7}) {
    const int q = cellAt(a + f * len * u + sign * 1.5 * res_ * n);
    if (q >= 0 && !blocked_[q] && stamp[q] != visit) {
      stamp[q] = visit;
      queue.push_back({q, 0});
    }
  }
  const int steps = static_cast<int>(p_.widening_reach / res_);
  const int core = std::max(1, static_cast<int>(p_.core_area / (res_ * res_)));
  const double past = p_.sideways_margin;
  int wide = 0;
  bool before = false, after = false;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const auto [q, k] = queue[head];
    if (d2_[q] >= need2 && ++wide >= core) return true;
    const double along = (centre(q) - a).dot(u);
    before = before || along < -past;
    after = after || along > len + past;
    if (before && after) return true;
    if (k >= steps) continue;
    const int qx = q % w_, qy = q / w_;
    for (int m :
         {qx > 0 ? q - 1 : -1, qx + 1 < w_ ? q + 1 : -1, qy > 0 ? q - w_ : -1, qy + 1 < h_ ? q + w_ : -1})
      if (m >= 0 && !blocked_[m] && stamp[m] != visit) {
        stamp[m] = visit;
        queue.push_back({m, k + 1});
      }
  }
  return false;
}

// Annotated doors are doors: their lines cut the free space, and a doorway found within 0.5 m
// of one is that door.
void Segmenter::addAnnotatedDoors() {
  std::vector<Candidate> kept;
  for (const Candidate& cand : doors_) {
    const Vec2 mid = 0.5 * (centre(cand.jamb[0]) + centre(cand.jamb[1]));
    bool near = false;
    for (const auto& [a, b] : hints_.doors) near = near || distanceToSegment(mid, a, b) < 0.5;
    if (!near) kept.push_back(cand);
  }
  doors_ = std::move(kept);
  for (const auto& [a, b] : hints_.doors) {
    Candidate cand;
    cand.annotated = true;
    cand.jamb[0] = cellAt(a);
    cand.jamb[1] = cellAt(b);
    if (cand.jamb[0] < 0 || cand.jamb[1] < 0) continue;
    cand.width = (b - a).norm();
    doors_.push_back(cand);
  }
}

}  // namespace tmprl::world::segmenting
