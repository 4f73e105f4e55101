// Room segmentation: critical lines at the saddles of the clearance (segmentation.hpp, and
// docs/real-maps.md, "Segmentation", for the method, its parameters and its limits).
#include "tmprl/world/segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <set>

#include "cell_outline.hpp"

namespace tmprl::world {
namespace {

constexpr std::int32_t kFar = std::numeric_limits<std::int32_t>::max() / 4;

// The lower envelope of the parabolas (x - q)^2 + f[q] over the q with f[q] < kFar, evaluated at
// every x (Felzenszwalb and Huttenlocher, section 3).
void envelope(const std::int32_t* f, int n, std::int32_t* d, std::int32_t* arg, std::vector<int>& v,
              std::vector<double>& z) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= kFar) continue;
    double s = 0.0;
    while (k >= 0) {
      const int p = v[k];
      s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -std::numeric_limits<double>::infinity() : s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  if (k < 0) {
    std::fill(d, d + n, kFar);
    std::fill(arg, arg + n, -1);
    return;
  }
  k = 0;
  for (int x = 0; x < n; ++x) {
    while (z[k + 1] < x) ++k;
    const std::int64_t dx = x - v[k];
    d[x] = static_cast<std::int32_t>(std::min<std::int64_t>(kFar, dx * dx + f[v[k]]));
    arg[x] = v[k];
  }
}

// Union-find over cells, with path halving.
struct Sets {
  std::vector<std::int32_t> parent;
  explicit Sets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
};

// 8-connected components of a mask, a label per cell (-1 outside it); returns their sizes.
std::vector<int> components8(const std::vector<std::uint8_t>& mask, int w, int h, std::vector<int>& label) {
  label.assign(mask.size(), -1);
  std::vector<int> sizes, stack;
  for (int start = 0; start < w * h; ++start) {
    if (!mask[start] || label[start] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    label[start] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      ++sizes[id];
      const int cx = c % w, cy = c / w;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = cx + dx, ny = cy + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const int n = ny * w + nx;
          if (mask[n] && label[n] < 0) {
            label[n] = id;
            stack.push_back(n);
          }
        }
    }
  }
  return sizes;
}

// 4-connected components of the cells where `in` holds; returns the count.
template <class In>
int components4(int w, int h, In in, std::vector<int>& label) {
  label.assign(static_cast<std::size_t>(w) * h, -1);
  std::vector<int> stack;
  int count = 0;
  for (int start = 0; start < w * h; ++start) {
    if (label[start] >= 0 || !in(start)) continue;
    label[start] = count;
    stack.push_back(start);
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int cx = c % w, cy = c / w;
      const int nb[4] = {cx > 0 ? c - 1 : -1, cx + 1 < w ? c + 1 : -1, cy > 0 ? c - w : -1,
                         cy + 1 < h ? c + w : -1};
      for (int n : nb)
        if (n >= 0 && label[n] < 0 && in(n)) {
          label[n] = count;
          stack.push_back(n);
        }
    }
    ++count;
  }
  return count;
}

// A doorway found at a saddle: its critical line between two blocked jamb cells.
struct Candidate {
  int saddle = -1;
  int jamb[2] = {-1, -1};
  double width = 0.0;  // m, between the jambs' faces
  bool annotated = false;
  int side_region[2] = {-1, -1};
};

class Segmenter {
 public:
  Segmenter(const OccupancyMap& map, const SegmentationParams& p, const SegmentationHints& hints)
      : map_(map), p_(p), hints_(hints), w_(map.width), h_(map.height), n_(w_ * h_), res_(map.resolution) {}

  Segmentation run() {
    prepare();
    findCriticalPoints();
    addAnnotatedDoors();
    cutAndLabel();
    mergeSmallPieces();
    Segmentation out;
    buildRegions(out);
    buildDoors(out);
    name(out);
    out.critical_points = critical_points_;
    return out;
  }

 private:
  const OccupancyMap& map_;
  const SegmentationParams& p_;
  const SegmentationHints& hints_;
  const int w_, h_, n_;
  const double res_;

  std::vector<std::uint8_t> blocked_;    // occupied or unknown, as the world's walls are
  std::vector<int> blocked_comp_;        // 8-connected component of each blocked cell
  std::vector<int> blocked_size_;        // cells per component
  std::vector<std::int32_t> d2_, near_;  // clearance (specks ignored) and the nearest blocked cell
  std::vector<std::int32_t> d2_walls_;   // clearance to every blocked cell, specks included
  std::vector<std::uint8_t> segmentable_;
  std::vector<Candidate> doors_;
  std::vector<int> barrier_;  // per cell, the door whose line crosses it, or -1
  std::vector<int> piece_;    // per cell, the new region (piece) it belongs to, or -1
  std::vector<int> piece_cells_;
  int critical_points_ = 0;

  double metres(std::int32_t d2) const { return std::sqrt(static_cast<double>(d2)) * res_; }
  Vec2 centre(int c) const { return map_.cellCenter(c % w_, c / w_); }
  int cellAt(const Vec2& q) const {
    int col, row;
    return map_.cellOf(q, col, row) ? row * w_ + col : -1;
  }
  int annotatedAt(int c) const {
    return hints_.region_of_cell.empty() ? -1 : hints_.region_of_cell[static_cast<std::size_t>(c)];
  }

  // Blocked cells, their components, the specks that are noise, both distance transforms, and
  // the cells the validation raster leaves free.
  void prepare() {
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
  void findCriticalPoints() {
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
  void claim(const Candidate& cand, std::vector<std::uint8_t>& claimed) const {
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
  bool criticalLine(int c, Candidate& cand) const {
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
  bool wallEnd(const Candidate& cand, int k) const {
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
  bool widens(const Candidate& cand, double sign, std::int32_t need2, std::vector<int>& stamp, int& visit) {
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
  void addAnnotatedDoors() {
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

  void drawBarrier(int door, int value) {
    const Vec2 a = centre(doors_[door].jamb[0]), b = centre(doors_[door].jamb[1]);
    const double len = (b - a).norm();
    for (double t = 0.0; t <= len + 1e-9; t += 0.25 * res_) {
      const int q = cellAt(a + (len > 0 ? t / len : 0.0) * (b - a));
      if (q >= 0 && !blocked_[q]) barrier_[q] = value;
    }
  }

  // The sides of a door's line: the labels found a cell or two off the line, on each side.
  std::array<int, 2> sidesOf(const Candidate& d, const std::vector<int>& label) const {
    const Vec2 a = centre(d.jamb[0]), b = centre(d.jamb[1]);
    const Vec2 u = (b - a).normalized(), n(-u.y(), u.x());
    std::array<std::map<int, int>, 2> votes;
    for (double f : {0.2, 0.35, 0.5, 0.65, 0.8})
      for (double off : {1.5, 2.5, 3.5})
        for (int k = 0; k < 2; ++k) {
          const int q = cellAt(a + f * (b - a) + (k == 0 ? 1.0 : -1.0) * off * res_ * n);
          if (q >= 0 && label[q] >= 0) ++votes[k][label[q]];
        }
    std::array<int, 2> out{-1, -1};
    for (int k = 0; k < 2; ++k) {
      int best = 0;
      for (const auto& [l, v] : votes[k])
        if (v > best) {
          best = v;
          out[k] = l;
        }
    }
    return out;
  }

  // Cut the free space along every door line; a found door whose sides stay connected around it
  // is no door. Then the new regions are the pieces of what no annotated region covers.
  void cutAndLabel() {
    barrier_.assign(n_, -1);
    for (int i = 0; i < static_cast<int>(doors_.size()); ++i) drawBarrier(i, i);
    std::vector<int> comp;
    auto open = [&](int c) { return segmentable_[c] && barrier_[c] < 0; };
    components4(w_, h_, open, comp);
    std::vector<Candidate> kept;
    for (int i = 0; i < static_cast<int>(doors_.size()); ++i) {
      const auto sides = sidesOf(doors_[i], comp);
      if (doors_[i].annotated || (sides[0] >= 0 && sides[1] >= 0 && sides[0] != sides[1]))
        kept.push_back(doors_[i]);
    }
    doors_ = std::move(kept);
    barrier_.assign(n_, -1);
    for (int i = 0; i < static_cast<int>(doors_.size()); ++i) drawBarrier(i, i);
    auto uncovered = [&](int c) { return open(c) && annotatedAt(c) < 0; };
    const int pieces = components4(w_, h_, uncovered, piece_);
    piece_cells_.assign(pieces, 0);
    for (int c = 0; c < n_; ++c)
      if (piece_[c] >= 0) ++piece_cells_[piece_[c]];
    // Each side of a found door is a piece or an annotated region (encoded -2 - index).
    std::vector<int> side_label(n_, -1);
    for (int c = 0; c < n_; ++c) {
      if (!open(c)) continue;
      const int ann = annotatedAt(c);
      side_label[c] = ann >= 0 ? pieces + ann : piece_[c];
    }
    for (auto& d : doors_) {
      const auto sides = sidesOf(d, side_label);
      for (int k = 0; k < 2; ++k)
        d.side_region[k] = sides[k] < 0 ? -1 : sides[k] >= pieces ? -2 - (sides[k] - pieces) : sides[k];
    }
  }

  // Pieces smaller than min_region_area join the neighbour across their widest door; one with
  // no door to another piece is no region.
  void mergeSmallPieces() {
    const int min_cells = static_cast<int>(p_.min_region_area / (res_ * res_));
    const int pieces = static_cast<int>(piece_cells_.size());
    Sets sets(pieces);
    std::vector<int> cells = piece_cells_;
    std::vector<std::uint8_t> door_gone(doors_.size(), 0), dropped(pieces, 0), alone(pieces, 0);
    const int min_piece = static_cast<int>(p_.min_piece_area / (res_ * res_));
    for (bool changed = true; changed;) {
      changed = false;
      int smallest = -1;
      for (int r = 0; r < pieces; ++r)
        if (sets.find(r) == r && !dropped[r] && !alone[r] && cells[r] < min_cells &&
            (smallest < 0 || cells[r] < cells[smallest]))
          smallest = r;
      if (smallest < 0) break;
      int via = -1;
      for (int i = 0; i < static_cast<int>(doors_.size()); ++i) {
        const auto& d = doors_[i];
        if (door_gone[i] || d.annotated) continue;
        for (int k = 0; k < 2; ++k) {
          const int here = d.side_region[k], there = d.side_region[1 - k];
          if (here < 0 || there < 0 || sets.find(here) != smallest || sets.find(there) == smallest) continue;
          if (via < 0 || d.width > doors_[via].width) via = i;
        }
      }
      if (via < 0) {
        // A piece on its own (free space that walls or unknown cells enclose): a region when
        // it is large enough to stand in, else nothing.
        if (cells[smallest] < min_piece)
          dropped[smallest] = 1;
        else
          alone[smallest] = 1;
      } else {
        door_gone[via] = 1;
        const auto& d = doors_[via];
        const int other = sets.find(d.side_region[0]) == smallest ? sets.find(d.side_region[1])
                                                                  : sets.find(d.side_region[0]);
        sets.parent[smallest] = other;
        cells[other] += cells[smallest];
      }
      changed = true;
    }
    // Renumber: surviving roots in order; doors between two pieces now one are gone.
    std::vector<int> id(pieces, -1);
    int next = 0;
    for (int r = 0; r < pieces; ++r)
      if (sets.find(r) == r && !dropped[r]) id[r] = next++;
    for (int c = 0; c < n_; ++c)
      if (piece_[c] >= 0) piece_[c] = id[sets.find(piece_[c])];
    std::vector<Candidate> kept;
    for (std::size_t i = 0; i < doors_.size(); ++i) {
      if (door_gone[i]) {
        continue;
      }
      Candidate d = doors_[i];
      for (int k = 0; k < 2; ++k)
        if (d.side_region[k] >= 0) d.side_region[k] = id[sets.find(d.side_region[k])];
      kept.push_back(d);
    }
    doors_ = std::move(kept);
    piece_cells_.assign(next, 0);
    for (int c = 0; c < n_; ++c)
      if (piece_[c] >= 0) ++piece_cells_[piece_[c]];
  }

  // Each region's cells: its pieces' cells, then the free cells the validation raster blocks,
  // the door lines' cells and the blocked cells next to free space, each to the nearest region
  // (breadth first), and the blocked islands it encloses; their outline is its polygon.
  void buildRegions(Segmentation& out) {
    int regions = static_cast<int>(piece_cells_.size());
    std::vector<int> owner(n_, -1), queue, dist(n_, -1);
    for (int c = 0; c < n_; ++c)
      if (piece_[c] >= 0) {
        owner[c] = piece_[c];
        dist[c] = 0;
        queue.push_back(c);
      } else if (annotatedAt(c) >= 0 && !blocked_[c]) {
        dist[c] = 0;  // an annotated region's: never given to a new one
      }
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int c = queue[head];
      const int cx = c % w_, cy = c / w_;
      const int nb[4] = {cx > 0 ? c - 1 : -1, cx + 1 < w_ ? c + 1 : -1, cy > 0 ? c - w_ : -1,
                         cy + 1 < h_ ? c + w_ : -1};
      for (int n : nb) {
        if (n < 0 || dist[n] >= 0 || annotatedAt(n) >= 0) continue;
        // Free cells as far as free space goes (the raster's margin, the door lines, thin
        // strips), blocked ones one cell deep into the wall.
        if (blocked_[n] && blocked_[c]) continue;
        dist[n] = dist[c] + 1;
        owner[n] = owner[c];
        queue.push_back(n);
      }
    }
    // Free space enclosed on its own that holds no piece (too thin for the raster's margin):
    // a region of its own when it is min_piece_area or more.
    std::vector<int> raw;
    const int raw_count = components4(
        w_, h_, [&](int c) { return !blocked_[c] && annotatedAt(c) < 0; }, raw);
    std::vector<int> raw_size(raw_count, 0);
    std::vector<std::uint8_t> raw_owned(raw_count, 0);
    for (int c = 0; c < n_; ++c)
      if (raw[c] >= 0) {
        ++raw_size[raw[c]];
        if (owner[c] >= 0) raw_owned[raw[c]] = 1;
      }
    const int min_piece = static_cast<int>(p_.min_piece_area / (res_ * res_));
    std::vector<int> raw_region(raw_count, -1);
    for (int k = 0; k < raw_count; ++k)
      if (!raw_owned[k] && raw_size[k] >= min_piece) raw_region[k] = regions++;
    std::vector<std::uint8_t> own(n_, 0);  // a region's own cells: its pieces, or its fragment
    for (int c = 0; c < n_; ++c) {
      if (raw[c] >= 0 && raw_region[raw[c]] >= 0) owner[c] = raw_region[raw[c]];
      own[c] = owner[c] >= 0 && (piece_[c] == owner[c] || (raw[c] >= 0 && raw_region[raw[c]] == owner[c]));
    }
    // The segmentation's partition: every free cell to its nearest region through free space.
    out.label.assign(n_, -1);
    for (int c = 0; c < n_; ++c)
      if (!blocked_[c]) out.label[c] = owner[c];
    // What the world holds of each: its own cells, the free cells within a rim of them (the
    // raster's margin, the door lines), the wall one cell deep; not free space beyond a gap
    // that the validation raster closes, which would be a piece of it that no door reaches.
    const int rim = static_cast<int>(std::ceil(0.15 / res_)) + 1;
    std::vector<std::vector<int>> members(regions), outline_members(regions);
    for (int c = 0; c < n_; ++c) {
      if (owner[c] < 0) continue;
      outline_members[owner[c]].push_back(upIndex(c));
      if (own[c] || blocked_[c] || (!segmentable_[c] && dist[c] <= rim))
        members[owner[c]].push_back(upIndex(c));
    }
    out.regions.resize(regions);
    for (int r = 0; r < regions; ++r) {
      cells::CellSet set = cells::makeSet(w_, members[r]);
      fillIslands(set, owner, r);
      cells::makeSimple(set);
      SegmentedRegion& reg = out.regions[r];
      reg.polygon = cells::toPolygon(map_.origin, res_, cells::outline(set));
      // What the world will hold: the free cells inside the simple set.
      std::int32_t best = -1;
      int best_cell = -1;
      for (int y = 0; y < set.h; ++y)
        for (int x = 0; x < set.w; ++x) {
          if (!set.in[y * set.w + x]) continue;
          const int c = mapIndex(x + set.x0, y + set.y0);
          if (blocked_[c]) continue;
          ++reg.cells;
          if (segmentable_[c]) ++reg.open_cells;
          if (d2_walls_[c] > best || (d2_walls_[c] == best && c < best_cell)) {
            best = d2_walls_[c];
            best_cell = c;
          }
        }
      reg.area = reg.cells * res_ * res_;
      shape(cells::makeSet(w_, outline_members[r]), reg);
      const bool corridor = reg.width > 0.0 && reg.length / reg.width >= p_.corridor_elongation &&
                            reg.length >= p_.corridor_min_length;
      reg.kind = corridor ? "corridor" : "room";
      if (best_cell >= 0) {
        reg.open_point = centre(best_cell);
        reg.clearance = boxClearance(best_cell);
        reg.standable = reg.clearance >= p_.robot_radius + p_.approach_margin;
      }
    }
  }

  // A region's width and length from its outer outline, furniture, pockets of unknown cells and
  // all (clutter narrows the free space, not the room): 4 x the mean distance of the cells inside
  // it to the outside, a rectangle's width when it is long, and the area over that.
  void shape(const cells::CellSet& set, SegmentedRegion& reg) const {
    // Outside: the complement's part that reaches the window's margin (holes are the region's).
    std::vector<int> label;
    const std::vector<int> sizes = cells::setComponents(set, label, true);
    std::vector<std::uint8_t> border(sizes.size(), 0);
    for (int x = 0; x < set.w; ++x) border[label[x]] = border[label[(set.h - 1) * set.w + x]] = 1;
    for (int y = 0; y < set.h; ++y) border[label[y * set.w]] = border[label[y * set.w + set.w - 1]] = 1;
    std::vector<std::uint8_t> outside(set.in.size());
    for (std::size_t i = 0; i < set.in.size(); ++i) outside[i] = !set.in[i] && border[label[i]];
    std::vector<std::int32_t> d2, unused;
    distanceTransform(outside, set.w, set.h, d2, unused);
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < set.in.size(); ++i)
      if (!outside[i]) {
        sum += metres(d2[i]) - 0.5 * res_;
        ++n;
      }
    reg.width = n > 0 ? 4.0 * sum / n : 0.0;
    reg.length = reg.width > 0.0 ? n * res_ * res_ / reg.width : 0.0;
  }

  // Grid indices: the map's rows run down, the cell sets' (and polygons') y runs up.
  int upIndex(int c) const { return (h_ - 1 - c / w_) * w_ + c % w_; }
  int mapIndex(int x, int y_up) const { return (h_ - 1 - y_up) * w_ + x; }

  // The clearance of a cell's centre to the nearest blocked cell's box, at least.
  double boxClearance(int c) const { return metres(d2_walls_[c]) - 0.5 * std::sqrt(2.0) * res_; }

  // Holes of region r's set that hold no other region's cells and no room of the raster
  // (furniture, a pillar, a speck of free space enclosed by unknown cells) are its own.
  void fillIslands(cells::CellSet& set, const std::vector<int>& owner, int r) const {
    std::vector<int> label;
    const std::vector<int> sizes = cells::setComponents(set, label, true);
    std::vector<std::uint8_t> fill(sizes.size(), 1);
    for (int x = 0; x < set.w; ++x) fill[label[x]] = fill[label[(set.h - 1) * set.w + x]] = 0;
    for (int y = 0; y < set.h; ++y) fill[label[y * set.w]] = fill[label[y * set.w + set.w - 1]] = 0;
    for (int y = 0; y < set.h; ++y)
      for (int x = 0; x < set.w; ++x) {
        const int l = label[y * set.w + x];
        if (l < 0 || !fill[l]) continue;
        const int c = mapIndex(x + set.x0, y + set.y0);
        if (annotatedAt(c) >= 0 || (owner[c] >= 0 && owner[c] != r) || segmentable_[c]) fill[l] = 0;
      }
    for (int i = 0; i < set.w * set.h; ++i)
      if (label[i] >= 0 && fill[label[i]]) set.in[i] = 1;
  }

  void buildDoors(Segmentation& out) {
    const int annotated = static_cast<int>(hints_.regions.size());
    for (const Candidate& d : doors_) {
      if (d.annotated) continue;
      SegmentedDoor door;
      bool ok = true;
      for (int k = 0; k < 2; ++k) {
        const int s = d.side_region[k];
        if (s == -1) ok = false;
        door.regions[k] = s >= 0 ? annotated + s : -2 - s;
      }
      if (!ok || door.regions[0] == door.regions[1] ||
          (door.regions[0] < annotated && door.regions[1] < annotated))
        continue;
      door.end[0] = centre(d.jamb[0]);
      door.end[1] = centre(d.jamb[1]);
      door.width = d.width;
      placeApproaches(door, out);
      out.doors.push_back(door);
    }
  }

  // Per side, the pose nearest the preferred distance along the door's normal (beyond a leaf's
  // sweep) where the robot stands clear, in that side's region, facing the door.
  void placeApproaches(SegmentedDoor& door, const Segmentation& out) const {
    const Vec2 c = door.center(), u = (door.end[1] - door.end[0]).normalized(), n(-u.y(), u.x());
    const double r = p_.robot_radius, w = (door.end[1] - door.end[0]).norm();
    const double preferred =
        std::max({0.75, r + 0.4, std::sqrt(std::pow(w + r + 0.1, 2) - 0.25 * w * w) + 0.05});
    const int annotated = static_cast<int>(hints_.regions.size());
    for (int k = 0; k < 2; ++k) {
      const int region = door.regions[k];
      // Which way this side lies: where its cells are.
      double sign = 0.0;
      for (double s : {1.0, -1.0}) {
        const int q = cellAt(c + s * 3.0 * res_ * n);
        if (q < 0) continue;
        const int here = region >= annotated ? out.label[q] + annotated : annotatedAt(q);
        if ((region >= annotated && out.label[q] >= 0 && here == region) ||
            (region < annotated && here == region)) {
          sign = s;
          break;
        }
      }
      if (sign == 0.0) continue;
      for (int step = 0; step <= static_cast<int>(1.6 / (0.5 * res_)); ++step) {
        const double off = (step % 2 ? 1.0 : -1.0) * ((step + 1) / 2) * 0.5 * res_;
        const double t = preferred + off;
        if (t < r + 0.05 || t > 2.0) continue;
        const Vec2 at = c + sign * t * n;
        const int q = cellAt(at);
        if (q < 0 || blocked_[q]) continue;
        const bool mine = region >= annotated ? out.label[q] == region - annotated : annotatedAt(q) == region;
        if (!mine || boxClearance(q) < r + p_.approach_margin) continue;
        const Vec2 face = c - at;
        door.approach[k] = Pose2{at, std::atan2(face.y(), face.x())};
        break;
      }
    }
  }

  // Names in reading order (north to south, west to east) of the most open points, numbered per
  // kind; doors by the regions they join, in the same order.
  void name(Segmentation& out) const {
    std::set<std::string> taken(hints_.taken_names.begin(), hints_.taken_names.end());
    std::vector<int> order(out.regions.size());
    std::iota(order.begin(), order.end(), 0);
    auto key = [&](const Vec2& p) { return std::pair{-std::round(p.y() / res_), std::round(p.x() / res_)}; };
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return key(out.regions[a].open_point) < key(out.regions[b].open_point); });
    std::map<std::string, int> count;
    for (int r : order) {
      auto& reg = out.regions[r];
      std::string name;
      do name = reg.kind + "_" + std::to_string(++count[reg.kind]);
      while (taken.count(name));
      reg.name = name;
      taken.insert(name);
    }
    std::vector<int> dorder(out.doors.size());
    std::iota(dorder.begin(), dorder.end(), 0);
    std::sort(dorder.begin(), dorder.end(),
              [&](int a, int b) { return key(out.doors[a].center()) < key(out.doors[b].center()); });
    const int annotated = static_cast<int>(hints_.regions.size());
    auto regionName = [&](int i) {
      return i >= annotated ? out.regions[i - annotated].name : hints_.regions[i];
    };
    for (int i : dorder) {
      auto& d = out.doors[i];
      const std::string base = "door_" + regionName(std::min(d.regions[0], d.regions[1])) + "_" +
                               regionName(std::max(d.regions[0], d.regions[1]));
      std::string name = base;
      for (int k = 2; taken.count(name); ++k) name = base + "_" + std::to_string(k);
      d.name = name;
      taken.insert(name);
    }
    int best = -1;
    for (int r = 0; r < static_cast<int>(out.regions.size()); ++r) {
      const auto& reg = out.regions[r];
      if (!reg.standable) continue;
      const bool corridor = reg.kind == "corridor";
      if (best < 0) {
        best = r;
        continue;
      }
      const bool best_corridor = out.regions[best].kind == "corridor";
      if ((corridor && !best_corridor) || (corridor == best_corridor && reg.area > out.regions[best].area))
        best = r;
    }
    out.start_region = best;
  }
};

}  // namespace

void distanceTransform(const std::vector<std::uint8_t>& blocked, int width, int height,
                       std::vector<std::int32_t>& squared, std::vector<std::int32_t>& nearest) {
  const std::size_t n = static_cast<std::size_t>(width) * height;
  // Columns: the squared distance to the nearest blocked cell in the same column, and its row.
  std::vector<std::int32_t> g(n, kFar), grow(n, -1);
  for (int x = 0; x < width; ++x) {
    int last = -1;
    for (int y = 0; y < height; ++y) {
      if (blocked[static_cast<std::size_t>(y) * width + x]) last = y;
      if (last >= 0) {
        const std::int64_t dy = y - last;
        g[static_cast<std::size_t>(y) * width + x] =
            static_cast<std::int32_t>(std::min<std::int64_t>(kFar, dy * dy));
        grow[static_cast<std::size_t>(y) * width + x] = last;
      }
    }
    last = -1;
    for (int y = height - 1; y >= 0; --y) {
      const std::size_t i = static_cast<std::size_t>(y) * width + x;
      if (blocked[i]) last = y;
      if (last >= 0) {
        const std::int64_t dy = last - y;
        if (dy * dy < g[i]) {
          g[i] = static_cast<std::int32_t>(dy * dy);
          grow[i] = last;
        }
      }
    }
  }
  // Rows: the lower envelope over the columns.
  squared.assign(n, kFar);
  nearest.assign(n, -1);
  std::vector<int> v(width + 1);
  std::vector<double> z(width + 2);
  std::vector<std::int32_t> arg(width);
  for (int y = 0; y < height; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * width;
    envelope(&g[row], width, &squared[row], arg.data(), v, z);
    for (int x = 0; x < width; ++x)
      if (arg[x] >= 0) nearest[row + x] = grow[row + arg[x]] * width + arg[x];
  }
}

Segmentation segmentMap(const OccupancyMap& map, const SegmentationParams& params,
                        const SegmentationHints& hints) {
  return Segmenter(map, params, hints).run();
}

}  // namespace tmprl::world
