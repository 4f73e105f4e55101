// Room segmentation, steps 4-6: the doorways' lines cut the free space into pieces, small pieces
// join their neighbours, and each region takes its cells, its outline and its shape.
#include <algorithm>
#include <cmath>
#include <map>

#include "segmenter.hpp"

namespace tmprl::world::segmenting {

void Segmenter::drawBarrier(int door, int value) {
  const Vec2 a = centre(doors_[door].jamb[0]), b = centre(doors_[door].jamb[1]);
  const double len = (b - a).norm();
  for (double t = 0.0; t <= len + 1e-9; t += 0.25 * res_) {
    const int q = cellAt(a + (len > 0 ? t / len : 0.0) * (b - a));
    if (q >= 0 && !blocked_[q]) barrier_[q] = value;
  }
}

// The sides of a door's line: the labels found a cell or two off the line, on each side.
std::array<int, 2> Segmenter::sidesOf(const Candidate& d, const std::vector<int>& label) const {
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
void Segmenter::cutAndLabel() {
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
// no door to another piece is no region (its free cells go to the nearest region, or, walled
// in, are a fragment of their own: buildRegions).
void Segmenter::mergeSmallPieces() {
  const int min_cells = static_cast<int>(p_.min_region_area / (res_ * res_));
  const int pieces = static_cast<int>(piece_cells_.size());
  Sets sets(pieces);
  std::vector<int> cells = piece_cells_;
  std::vector<std::uint8_t> door_gone(doors_.size(), 0), dropped(pieces, 0);
  for (bool changed = true; changed;) {
    changed = false;
    int smallest = -1;
    for (int r = 0; r < pieces; ++r)
      if (sets.find(r) == r && !dropped[r] && cells[r] < min_cells &&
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
      dropped[smallest] = 1;
    } else {
      door_gone[via] = 1;
      const auto& d = doors_[via];
      const int other =
          sets.find(d.side_region[0]) == smallest ? sets.find(d.side_region[1]) : sets.find(d.side_region[0]);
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

// Each free cell to the nearest piece through free space, and the blocked cells next to free
// space one cell deep into the wall (breadth first): `owner` the region, `dist` the steps.
void Segmenter::assignCells(std::vector<int>& owner, std::vector<int>& dist) const {
  owner.assign(n_, -1);
  dist.assign(n_, -1);
  std::vector<int> queue;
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
      if (n < 0 || dist[n] >= 0 || annotatedAt(n) >= 0 || (blocked_[n] && blocked_[c])) continue;
      dist[n] = dist[c] + 1;
      owner[n] = owner[c];
      queue.push_back(n);
    }
  }
}

// Free space enclosed on its own that no region reaches (too thin for the raster's margin, or
// too small a piece): a region of its own, numbered from `regions`, when it is min_piece_area or
// more. Marks every region's own cells (its pieces, or its fragment); returns the region count.
int Segmenter::addFragments(std::vector<int>& owner, std::vector<std::uint8_t>& own, int regions) const {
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
  own.assign(n_, 0);
  for (int c = 0; c < n_; ++c) {
    if (raw[c] >= 0 && raw_region[raw[c]] >= 0) owner[c] = raw_region[raw[c]];
    own[c] = owner[c] >= 0 && (piece_[c] == owner[c] || (raw[c] >= 0 && raw_region[raw[c]] == owner[c]));
  }
  return regions;
}

// The regions: the partition of the free space (every free cell's nearest region), and for each
// its polygon, the outline of what the world can hold of it: its own cells, the free cells
// within a rim of them (the raster's margin, the door lines), the wall one cell deep and the
// blocked islands it encloses; not free space beyond a gap that the validation raster closes,
// which would be a piece of it that no door reaches.
void Segmenter::buildRegions(Segmentation& out) {
  std::vector<int> owner, dist;
  assignCells(owner, dist);
  std::vector<std::uint8_t> own;
  const int regions = addFragments(owner, own, static_cast<int>(piece_cells_.size()));
  out.label.assign(n_, -1);
  for (int c = 0; c < n_; ++c)
    if (!blocked_[c]) out.label[c] = owner[c];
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
    describe(set, reg);
    shape(cells::makeSet(w_, outline_members[r]), reg);
    const bool corridor = reg.width > 0.0 && reg.length / reg.width >= p_.corridor_elongation &&
                          reg.length >= p_.corridor_min_length;
    reg.kind = corridor ? "corridor" : "room";
  }
}

// What the world holds of a region (the free cells of its simple set): their count and area,
// those the raster leaves free, and the most open of them, where its landmark stands.
void Segmenter::describe(const cells::CellSet& set, SegmentedRegion& reg) const {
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
  if (best_cell < 0) return;
  reg.open_point = centre(best_cell);
  reg.clearance = boxClearance(best_cell);
  reg.standable = reg.clearance >= p_.robot_radius + p_.approach_margin;
}

// A region's width and length from its outer outline, furniture, pockets of unknown cells and
// all (clutter narrows the free space, not the room): 4 x the mean distance of the cells inside
// it to the outside, a rectangle's width when it is long, and the area over that.
void Segmenter::shape(const cells::CellSet& set, SegmentedRegion& reg) const {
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

// Holes of region r's set that hold no other region's cells and no room of the raster
// (furniture, a pillar, a speck of free space enclosed by unknown cells) are its own.
void Segmenter::fillIslands(cells::CellSet& set, const std::vector<int>& owner, int r) const {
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

}  // namespace tmprl::world::segmenting
