#include "cell_outline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace tmprl::world::cells {

CellSet makeSet(int grid_width, const std::vector<int>& cells) {
  CellSet s;
  int x1 = -1, y1 = -1;
  s.x0 = s.y0 = std::numeric_limits<int>::max();
  for (int c : cells) {
    s.x0 = std::min(s.x0, c % grid_width);
    s.y0 = std::min(s.y0, c / grid_width);
    x1 = std::max(x1, c % grid_width);
    y1 = std::max(y1, c / grid_width);
  }
  // One empty cell of margin on every side, so that outside is always reachable.
  s.x0 -= 1;
  s.y0 -= 1;
  s.w = x1 - s.x0 + 2;
  s.h = y1 - s.y0 + 2;
  s.in.assign(static_cast<std::size_t>(s.w) * s.h, 0);
  for (int c : cells) s.set(c % grid_width, c / grid_width, true);
  return s;
}

std::vector<int> setComponents(const CellSet& s, std::vector<int>& label, bool of_complement) {
  label.assign(s.in.size(), -1);
  std::vector<int> sizes, stack;
  for (int start = 0; start < static_cast<int>(s.in.size()); ++start) {
    if ((s.in[start] != 0) == of_complement || label[start] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    label[start] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      ++sizes[id];
      const int cx = c % s.w, cy = c / s.w;
      const int nx[4] = {cx - 1, cx + 1, cx, cx}, ny[4] = {cy, cy, cy - 1, cy + 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= s.w || ny[k] >= s.h) continue;
        const int n = ny[k] * s.w + nx[k];
        if ((s.in[n] != 0) == of_complement || label[n] >= 0) continue;
        label[n] = id;
        stack.push_back(n);
      }
    }
  }
  return sizes;
}

void makeSimple(CellSet& s) {
  for (bool changed = true; changed;) {
    changed = false;
    for (int y = 0; y + 1 < s.h; ++y)
      for (int x = 0; x + 1 < s.w; ++x) {
        const bool a = s.in[y * s.w + x], b = s.in[y * s.w + x + 1];
        const bool c = s.in[(y + 1) * s.w + x], d = s.in[(y + 1) * s.w + x + 1];
        if (a && d && !b && !c) {
          s.in[y * s.w + x] = 0;
          changed = true;
        } else if (b && c && !a && !d) {
          s.in[y * s.w + x + 1] = 0;
          changed = true;
        }
      }
    std::vector<int> label;
    const std::vector<int> sizes = setComponents(s, label, false);
    if (sizes.size() > 1) {
      const int keep = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
      for (std::size_t i = 0; i < s.in.size(); ++i)
        if (s.in[i] && label[i] != keep) s.in[i] = 0;
      changed = true;
    }
    // Holes: components of the complement that do not reach the margin.
    std::vector<int> outside;
    const std::vector<int> holes = setComponents(s, outside, true);
    std::vector<std::uint8_t> border(holes.size(), 0);
    for (int x = 0; x < s.w; ++x) border[outside[x]] = border[outside[(s.h - 1) * s.w + x]] = 1;
    for (int y = 0; y < s.h; ++y) border[outside[y * s.w]] = border[outside[y * s.w + s.w - 1]] = 1;
    // Each hole's highest cell, leftmost of them; from each, a channel straight up. Holes are
    // opened together: a channel stops at the first cell outside the set, so one that meets
    // another hole leaves the rest to that hole's own channel.
    std::vector<int> top(holes.size(), -1);
    for (int i = 0; i < static_cast<int>(s.in.size()); ++i) {
      const int hole = outside[i];
      if (hole >= 0 && !border[hole] && (top[hole] < 0 || i / s.w > top[hole] / s.w)) top[hole] = i;
    }
    for (int hole = 0; hole < static_cast<int>(holes.size()); ++hole) {
      if (top[hole] < 0) continue;
      for (int y = top[hole] / s.w + 1, x = top[hole] % s.w; y < s.h && s.in[y * s.w + x]; ++y)
        s.in[y * s.w + x] = 0;
      changed = true;
    }
  }
}

std::vector<std::pair<int, int>> outline(const CellSet& s) {
  // Each boundary edge, with the set on its left, keyed by its start corner.
  std::map<std::pair<int, int>, std::pair<int, int>> next;
  for (int y = 0; y < s.h; ++y)
    for (int x = 0; x < s.w; ++x) {
      if (!s.in[y * s.w + x]) continue;
      const int gx = x + s.x0, gy = y + s.y0;
      auto empty = [&](int dx, int dy) { return !s.has(gx + dx, gy + dy); };
      if (empty(0, -1)) next[{gx, gy}] = {gx + 1, gy};
      if (empty(1, 0)) next[{gx + 1, gy}] = {gx + 1, gy + 1};
      if (empty(0, 1)) next[{gx + 1, gy + 1}] = {gx, gy + 1};
      if (empty(-1, 0)) next[{gx, gy + 1}] = {gx, gy};
    }
  std::vector<std::pair<int, int>> loop;
  if (next.empty()) return loop;
  const auto start = next.begin()->first;  // the lowest-left corner
  auto v = start;
  do {
    loop.push_back(v);
    v = next.at(v);
  } while (v != start && loop.size() <= next.size());
  std::vector<std::pair<int, int>> out;
  const std::size_t n = loop.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = loop[(i + n - 1) % n];
    const auto& b = loop[i];
    const auto& c = loop[(i + 1) % n];
    const bool straight =
        (a.first == b.first && b.first == c.first) || (a.second == b.second && b.second == c.second);
    if (!straight) out.push_back(b);
  }
  return out;
}

Polygon toPolygon(const Vec2& origin, double resolution, const std::vector<std::pair<int, int>>& corners) {
  auto nm = [](double v) { return std::round(v * 1e9) / 1e9; };
  Polygon poly;
  for (const auto& [x, y] : corners)
    poly.push_back(Vec2(nm(origin.x() + x * resolution), nm(origin.y() + y * resolution)));
  return poly;
}

}  // namespace tmprl::world::cells
