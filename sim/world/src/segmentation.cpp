// Room segmentation (segmentation.hpp, and docs/real-maps.md, "Segmentation", for the method,
// its parameters and its limits): the Segmenter's last steps, the doors' approach poses and the
// names, and segmentMap.
#include "tmprl/world/segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "segmenter.hpp"

namespace tmprl::world {
namespace segmenting {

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

void Segmenter::buildDoors(Segmentation& out) {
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
void Segmenter::placeApproaches(SegmentedDoor& door, const Segmentation& out) const {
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
void Segmenter::name(Segmentation& out) const {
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

}  // namespace segmenting

Segmentation segmentMap(const OccupancyMap& map, const SegmentationParams& params,
                        const SegmentationHints& hints) {
  return segmenting::Segmenter(map, params, hints).run();
}

}  // namespace tmprl::world
