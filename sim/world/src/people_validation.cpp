// People and crowds against the geometry: every waypoint stands free inside a region, a crowd
// names known regions, fits them, and has exits, the openings of its regions onto free space
// outside them, where its members come and go (docs/people.md).
#include <algorithm>
#include <cmath>
#include <map>

#include "tmprl/world/occupancy.hpp"
#include "world_parse.hpp"

namespace tmprl::world {
namespace {

constexpr double kCrowdGrid = 0.1;      // metres per cell of the crowd raster
constexpr double kAreaPerPerson = 1.0;  // m^2 a member of a crowd needs (a dense, still walkable crowd)

std::string num(double v) {
  return shortNumber(v, 3);
}

void checkWaypoints(std::vector<Diagnostic>& out, const Parsed& p) {
  const WorldSpec& s = p.spec;
  for (std::size_t i = 0; i < s.people.size(); ++i) {
    const PersonSpec& person = s.people[i];
    for (std::size_t k = 0; k < person.route.size(); ++k) {
      const Vec2& w = person.route[k];
      const Where& at = k < p.waypoint_where[i].size() ? p.waypoint_where[i][k] : p.person_where[i];
      const std::string what = "waypoint " + std::to_string(k) + " of person '" + person.name + "' at (" +
                               num(w.x()) + ", " + num(w.y()) + ")";
      if (s.regionAt(w) < 0) {
        out.push_back({at.loc, what + " is outside every region", at.path});
        continue;
      }
      const double gap = std::min(distanceToWalls(s, w), distanceToObstacles(s, w));
      if (gap <= 0.0)
        out.push_back({at.loc, what + " is inside a wall or an obstacle", at.path});
      else if (gap < person.body.radius)
        out.push_back({at.loc,
                       what + " is " + num(gap) +
                           " m from a wall or obstacle, closer than the person's radius " +
                           num(person.body.radius) + " m",
                       at.path});
    }
  }
}

// The free cells of the crowd's regions that touch free cells outside them, grouped into
// openings; each opening's exit is its cell nearest the opening's centre.
std::vector<Vec2> crowdExits(const GridMap& grid, const std::vector<char>& inside) {
  std::vector<char> edge(grid.blocked.size(), 0);
  for (int iy = 0; iy < grid.height; ++iy)
    for (int ix = 0; ix < grid.width; ++ix) {
      const int c = grid.index(ix, iy);
      if (!inside[c] || grid.blocked[c]) continue;
      for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        if (!grid.contains(ix + dx, iy + dy)) continue;
        const int n = grid.index(ix + dx, iy + dy);
        if (!inside[n] && !grid.blocked[n]) edge[c] = 1;
      }
    }
  std::vector<Vec2> exits;
  std::vector<char> seen(edge.size(), 0);
  for (int start = 0; start < static_cast<int>(edge.size()); ++start) {
    if (!edge[start] || seen[start]) continue;
    std::vector<int> cells{start}, stack{start};
    seen[start] = 1;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int cx = c % grid.width, cy = c / grid.width;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (!grid.contains(cx + dx, cy + dy)) continue;
          const int n = grid.index(cx + dx, cy + dy);
          if (edge[n] && !seen[n]) {
            seen[n] = 1;
            cells.push_back(n);
            stack.push_back(n);
          }
        }
    }
    Vec2 mean = Vec2::Zero();
    for (int c : cells) mean += grid.cellCenter(c % grid.width, c / grid.width);
    mean /= static_cast<double>(cells.size());
    const int best = *std::min_element(cells.begin(), cells.end(), [&](int a, int b) {
      return (grid.cellCenter(a % grid.width, a / grid.width) - mean).squaredNorm() <
             (grid.cellCenter(b % grid.width, b / grid.width) - mean).squaredNorm();
    });
    exits.push_back(grid.cellCenter(best % grid.width, best / grid.width));
  }
  return exits;
}

void checkCrowds(std::vector<Diagnostic>& out, Parsed& p) {
  WorldSpec& s = p.spec;
  for (std::size_t i = 0; i < s.crowds.size(); ++i) {
    CrowdSpec& crowd = s.crowds[i];
    const Where& at = p.crowd_where[i];
    crowd.regions.clear();
    for (const auto& [name, where] : p.crowd_regions[i]) {
      const int r = s.regionIndex(name);
      if (r < 0)
        out.push_back(
            {where.loc, "crowd '" + crowd.name + "' names an " + s.unknownRegion(name), where.path});
      else
        crowd.regions.push_back(r);
    }
    if (crowd.regions.empty()) continue;
    // Free space for the members' centres: walls, obstacles and closed doors grown by their radius.
    const GridMap grid = rasterize(s, Doorways::Closed, kCrowdGrid, crowd.body.radius);
    std::vector<char> inside(grid.blocked.size(), 0);
    int free_cells = 0;
    for (int iy = 0; iy < grid.height; ++iy)
      for (int ix = 0; ix < grid.width; ++ix) {
        const Vec2 c = grid.cellCenter(ix, iy);
        const int region = s.regionAt(c);
        if (std::find(crowd.regions.begin(), crowd.regions.end(), region) == crowd.regions.end()) continue;
        inside[grid.index(ix, iy)] = 1;
        free_cells += !grid.blocked[grid.index(ix, iy)];
      }
    const double area = free_cells * kCrowdGrid * kCrowdGrid;
    const int capacity = static_cast<int>(area / kAreaPerPerson);
    if (crowd.count > capacity)
      out.push_back({at.loc,
                     "crowd '" + crowd.name + "' of " + std::to_string(crowd.count) +
                         " people does not fit its regions: " + num(area) +
                         " m^2 of free space hold at most " + std::to_string(capacity) + " (" +
                         num(kAreaPerPerson) + " m^2 each)",
                     at.path});
    crowd.exits = crowdExits(grid, inside);
    if (crowd.exits.empty())
      out.push_back({at.loc,
                     "crowd '" + crowd.name +
                         "' cannot walk in or out: walls and closed doors enclose its regions; "
                         "add a region it can come from",
                     at.path});
  }
}

}  // namespace

void validatePeople(Parsed& p, std::vector<Diagnostic>& out) {
  checkWaypoints(out, p);
  checkCrowds(out, p);
}

}  // namespace tmprl::world
