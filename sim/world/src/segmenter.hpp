#pragma once
// The room segmentation's working parts (private to tmprl::world; segmentation.hpp says what it
// does). The Segmenter's steps live in three files by job: segmentation_doorways.cpp finds the
// critical points and decides which are doorways, segmentation_regions.cpp cuts the free space
// into pieces and makes regions of them, segmentation.cpp places the doors' approach poses and
// names everything.

#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "cell_outline.hpp"
#include "tmprl/world/segmentation.hpp"

namespace tmprl::world::segmenting {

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
std::vector<int> components8(const std::vector<std::uint8_t>& mask, int w, int h, std::vector<int>& label);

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

  // Grid indices: the map's rows run down, the cell sets' (and polygons') y runs up.
  int upIndex(int c) const { return (h_ - 1 - c / w_) * w_ + c % w_; }
  int mapIndex(int x, int y_up) const { return (h_ - 1 - y_up) * w_ + x; }
  // The clearance of a cell's centre to the nearest blocked cell's box, at least.
  double boxClearance(int c) const { return metres(d2_walls_[c]) - 0.5 * std::sqrt(2.0) * res_; }

  // Doorways (segmentation_doorways.cpp).
  void prepare();
  void findCriticalPoints();
  void claim(const Candidate& cand, std::vector<std::uint8_t>& claimed) const;
  bool criticalLine(int c, Candidate& cand) const;
  bool wallEnd(const Candidate& cand, int k) const;
  bool widens(const Candidate& cand, double sign, std::int32_t need2, std::vector<int>& stamp, int& visit);
  void addAnnotatedDoors();

  // Pieces and regions (segmentation_regions.cpp).
  void drawBarrier(int door, int value);
  std::array<int, 2> sidesOf(const Candidate& d, const std::vector<int>& label) const;
  void cutAndLabel();
  void mergeSmallPieces();
  void buildRegions(Segmentation& out);
  void assignCells(std::vector<int>& owner, std::vector<int>& dist) const;
  int addFragments(std::vector<int>& owner, std::vector<std::uint8_t>& own, int regions) const;
  void describe(const cells::CellSet& set, SegmentedRegion& reg) const;
  void shape(const cells::CellSet& set, SegmentedRegion& reg) const;
  void fillIslands(cells::CellSet& set, const std::vector<int>& owner, int r) const;

  // Doors and names (segmentation.cpp).
  void buildDoors(Segmentation& out);
  void placeApproaches(SegmentedDoor& door, const Segmentation& out) const;
  void name(Segmentation& out) const;
};

}  // namespace tmprl::world::segmenting
