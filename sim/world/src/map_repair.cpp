#include "map_repair.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <optional>
#include <set>

#include "cell_outline.hpp"
#include "tmprl/world/occupancy.hpp"

namespace tmprl::world::repair {
namespace {

std::string num(double v) {
  return shortNumber(v, 3);
}
std::string at(const Vec2& p) {
  return "(" + num(p.x()) + ", " + num(p.y()) + ")";
}
std::string area(std::size_t cells, double res) {
  return num(static_cast<double>(cells) * res * res) + " m^2";
}

// The validation raster (world_validation.cpp's checkRegions): 5 cm cells, walls and closed
// doors grown by three quarters of a cell.
constexpr double kRes = 0.05;
GridMap closedRaster(const WorldSpec& spec) {
  return rasterize(spec, Doorways::Closed, kRes, 0.75 * kRes);
}

// A region's cells, reshaped: the outline of a simple version of the set.
Polygon reshape(const GridMap& g, const std::vector<int>& cells) {
  cells::CellSet s = cells::makeSet(g.width, cells);
  cells::makeSimple(s);
  return cells::toPolygon(g.origin, g.resolution, cells::outline(s));
}

std::string freeName(const WorldSpec& spec, const std::set<std::string>& taken, const std::string& base,
                     int& k) {
  for (;; ++k) {
    const std::string name = base + "." + std::to_string(k);
    if (spec.regionIndex(name) < 0 && !taken.count(name)) return name;
  }
}

}  // namespace

std::optional<double> snapDistance(const OccupancyMap& map, const Vec2& end, const Vec2& outwards,
                                   double limit) {
  const double step = 0.25 * map.resolution;
  for (double t = 0.0; t <= limit; t += step) {
    int col, row;
    const Vec2 q = end + t * outwards;
    if (!map.cellOf(q, col, row)) break;
    if (map.blocked(col, row)) return t;
  }
  return std::nullopt;
}

void cutPaintedDoors(OccupancyMap& map, const std::vector<MapDoor>& doors, std::vector<RepairNote>& notes) {
  for (const auto& d : doors) {
    int col, row;
    const Vec2 mid = 0.5 * (d.corner1 + d.corner2);
    if (!map.cellOf(mid, col, row) || !map.blocked(col, row)) continue;
    const Vec2 u = (d.corner2 - d.corner1).normalized(), n(-u.y(), u.x());
    const double length = (d.corner2 - d.corner1).norm(), step = 0.25 * map.resolution;
    std::set<std::pair<int, int>> cut;
    bool wall = true;
    for (double t = 0.0; t <= length && wall; t += step)
      for (double side : {1.0, -1.0}) {
        double s = 0.0;
        for (; s <= kPaintedWall; s += step) {
          const Vec2 q = d.corner1 + t * u + side * s * n;
          if (!map.cellOf(q, col, row) || !map.blocked(col, row)) break;
          const double along = (map.cellCenter(col, row) - d.corner1).dot(u);
          if (along > 0.0 && along < length) cut.insert({col, row});
        }
        if (s > kPaintedWall) wall = false;
      }
    if (!wall || cut.empty()) continue;
    for (const auto& [c, r] : cut)
      map.cells[static_cast<std::size_t>(r) * map.width + c] = OccupancyMap::Free;
    notes.push_back({RepairNote::Subject::Door, d.name, d.where,
                     "door '" + d.name + "' is painted into the map as wall: its doorway from " +
                         at(d.corner1) + " to " + at(d.corner2) + " is cut into the wall (" +
                         std::to_string(cut.size()) + " cells cleared)"});
  }
}

std::string RegionParts::partAt(const WorldSpec& spec, const std::string& name, const Vec2& p) const {
  for (const auto& [old, parts] : parts_) {
    if (old != name) continue;
    for (const auto& part : parts) {
      const int r = spec.regionIndex(part);
      if (r >= 0 && pointInPolygon(p, spec.regions[r].polygon)) return part;
    }
  }
  return name;
}

namespace {

// One repair of a file's regions, in four steps: claim the raster's cells, settle the
// overlaps (each contested cell to one claimant), reshape the regions that lost cells or that
// walls split, and rewrite the spec.
class RegionRepair {
 public:
  explicit RegionRepair(Parsed& p)
      : p_(p), s_(p.spec), n_(static_cast<int>(p.map_regions)), grid_(closedRaster(p.spec)) {}

  RegionParts run(std::vector<RepairNote>& notes) {
    claim();
    settleOverlaps(notes);
    std::vector<Reshaped> reshaped;
    for (int r = 0; r < n_; ++r)
      if (auto rs = reshapeRegion(r)) reshaped.push_back(std::move(*rs));
    return rewrite(reshaped, notes);
  }

 private:
  struct Reshaped {
    int region;
    std::vector<std::vector<int>> parts;  // cells of each part, the largest first
    std::size_t slivers = 0;              // free cells dropped
  };
  // Overlaps that validation reports: at least this many cells in common.
  static constexpr int kMinOverlapCells = 4;

  bool smaller(int a, int b) const {
    return polygon_area_[a] < polygon_area_[b] || (polygon_area_[a] == polygon_area_[b] && a < b);
  }
  bool contested(const std::vector<int>& who) const {
    for (std::size_t i = 0; i < who.size(); ++i)
      for (std::size_t j = i + 1; j < who.size(); ++j)
        if (reported_.count({who[i], who[j]})) return true;
    return false;
  }

  // Each region's cells, who claims each cell, and each region's free cells per room.
  void claim() {
    cells_.resize(n_);
    claims_.resize(grid_.blocked.size());
    for (int r = 0; r < n_; ++r) {
      cells_[r] = cellsInPolygon(grid_, s_.regions[r].polygon);
      for (int c : cells_[r]) claims_[c].push_back(r);
    }
    labelComponents(grid_, label_);
    in_room_.resize(n_);
    for (int r = 0; r < n_; ++r)
      for (int c : cells_[r])
        if (label_[c] >= 0) ++in_room_[r][label_[c]];
    polygon_area_.resize(n_);
    for (int r = 0; r < n_; ++r) polygon_area_[r] = std::abs(signedArea(s_.regions[r].polygon));
    // A region with no free space is dropped later; it claims nothing from the others.
    for (int r = 0; r < n_; ++r)
      if (in_room_[r].empty())
        for (int c : cells_[r]) claims_[c].erase(std::find(claims_[c].begin(), claims_[c].end(), r));
  }

  // The cell goes to `winner`; the others lose it, and each reported pair counts where it went.
  void award(std::size_t c, int winner) {
    const auto& who = claims_[c];
    for (int r : who)
      if (r != winner) lost_[r].insert(static_cast<int>(c));
    for (std::size_t i = 0; i < who.size(); ++i)
      for (std::size_t j = i + 1; j < who.size(); ++j)
        if (reported_.count({who[i], who[j]})) {
          if (winner == who[i]) ++went_[{who[i], who[j]}][0];
          if (winner == who[j]) ++went_[{who[i], who[j]}][1];
        }
  }

  void settleOverlaps(std::vector<RepairNote>& notes) {
    for (const auto& who : claims_)
      for (std::size_t i = 0; i < who.size(); ++i)
        for (std::size_t j = i + 1; j < who.size(); ++j) ++shared_[{who[i], who[j]}];
    for (const auto& [pair, count] : shared_)
      if (count >= kMinOverlapCells) reported_.insert(pair);
    lost_.resize(n_);
    // Free cells first, each to the claimant with most free cells in the cell's room.
    std::vector<int> free_won(n_, 0);
    for (std::size_t c = 0; c < claims_.size(); ++c) {
      const auto& who = claims_[c];
      if (who.size() < 2 || label_[c] < 0 || !contested(who)) continue;
      int winner = who[0];
      for (int r : who) {
        const int mine = in_room_[r][label_[c]], best = in_room_[winner][label_[c]];
        if (r != winner && (mine > best || (mine == best && smaller(r, winner)))) winner = r;
      }
      ++free_won[winner];
      award(c, winner);
    }
    // Then the wall between them, to the claimant that won most of the free space (so that the
    // region drawn into its neighbour is the one reshaped), else to the smaller one.
    for (std::size_t c = 0; c < claims_.size(); ++c) {
      const auto& who = claims_[c];
      if (who.size() < 2 || label_[c] >= 0 || !contested(who)) continue;
      int winner = who[0];
      for (int r : who)
        if (r != winner &&
            (free_won[r] > free_won[winner] || (free_won[r] == free_won[winner] && smaller(r, winner))))
          winner = r;
      award(c, winner);
    }
    for (const auto& [pair, count] : went_) noteOverlap(pair, count, notes);
  }

  // Told of the region that gives up more of the overlap: the one drawn into its neighbour.
  void noteOverlap(const std::pair<int, int>& pair, const std::array<int, 2>& count,
                   std::vector<RepairNote>& notes) {
    const bool first_gives = count[0] < count[1];
    const int giver = first_gives ? pair.first : pair.second, taker = first_gives ? pair.second : pair.first;
    const std::string& ng = s_.regions[giver].name;
    const std::string& nt = s_.regions[taker].name;
    const int to_giver = first_gives ? count[0] : count[1], to_taker = first_gives ? count[1] : count[0];
    std::string text = "region '" + ng + "' overlaps region '" + nt + "' by " +
                       area(static_cast<std::size_t>(shared_[pair]), kRes) + "; ";
    if (to_giver)
      text += area(to_taker, kRes) + " of it goes to '" + nt + "' and " + area(to_giver, kRes) +
              " stays with '" + ng + "'";
    else
      text += "it goes to '" + nt + "', whose room it lies in";
    if (to_giver) text += ", the room each part lies in";
    notes.push_back({RepairNote::Subject::Region, ng, p_.region_where[giver].loc, text});
  }

  // With the overlaps gone, region r's parts: one per room (doors closed) that holds its
  // largest piece or at least a robot's footprint of it. Nullopt when r stays as it is.
  std::optional<Reshaped> reshapeRegion(int r) const {
    const double footprint = kPi * s_.robot.footprint_radius * s_.robot.footprint_radius / (kRes * kRes);
    std::vector<int> kept;
    for (int c : cells_[r])
      if (!lost_[r].count(c)) kept.push_back(c);
    std::map<int, int> votes;
    for (int c : kept)
      if (label_[c] >= 0) ++votes[label_[c]];
    if (votes.empty()) return Reshaped{r, {}, 0};  // drawn over walls only: nothing of it can be reached
    std::vector<std::pair<int, int>> rooms;        // (cells, component)
    for (const auto& [comp, count] : votes) rooms.push_back({count, comp});
    std::stable_sort(rooms.begin(), rooms.end(),
                     [](const auto& x, const auto& y) { return x.first > y.first; });
    std::vector<int> part_rooms{rooms[0].second};
    for (std::size_t i = 1; i < rooms.size(); ++i)
      if (rooms[i].first >= footprint) part_rooms.push_back(rooms[i].second);
    if (part_rooms.size() == 1 && lost_[r].empty()) return std::nullopt;
    return partsOf(r, kept, part_rooms);
  }

  // Each part: its room's free cells, and the region's walls nearest to it (breadth first).
  Reshaped partsOf(int r, const std::vector<int>& kept, const std::vector<int>& part_rooms) const {
    std::map<int, int> part_of_room;
    for (std::size_t k = 0; k < part_rooms.size(); ++k) part_of_room[part_rooms[k]] = static_cast<int>(k);
    std::map<int, int> part;  // cell -> part
    std::vector<int> queue;
    std::size_t slivers = 0;
    for (int c : kept) {
      if (label_[c] < 0) continue;
      if (auto it = part_of_room.find(label_[c]); it != part_of_room.end()) {
        part[c] = it->second;
        queue.push_back(c);
      } else {
        ++slivers;
      }
    }
    std::set<int> walls;
    for (int c : kept)
      if (label_[c] < 0) walls.insert(c);
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int c = queue[q], cx = c % grid_.width, cy = c / grid_.width;
      const int nx[4] = {cx - 1, cx + 1, cx, cx}, ny[4] = {cy, cy, cy - 1, cy + 1};
      for (int k = 0; k < 4; ++k) {
        if (!grid_.contains(nx[k], ny[k])) continue;
        const int nb = grid_.index(nx[k], ny[k]);
        if (!walls.count(nb) || part.count(nb)) continue;
        part[nb] = part[c];
        queue.push_back(nb);
      }
    }
    Reshaped rs{r, std::vector<std::vector<int>>(part_rooms.size()), slivers};
    for (const auto& [c, k] : part) rs.parts[k].push_back(c);
    return rs;
  }

  // Rewrites the spec, from the last region back, so that inserted parts do not move those
  // still to come; the notes come out in the regions' order.
  RegionParts rewrite(const std::vector<Reshaped>& reshaped, std::vector<RepairNote>& notes) {
    RegionParts result;
    std::set<std::string> taken;
    std::vector<RepairNote> split_notes;
    for (auto it = reshaped.rbegin(); it != reshaped.rend(); ++it) {
      const int r = it->region;
      const RegionSpec original = s_.regions[r];
      const Where where = p_.region_where[r];
      if (it->parts.empty()) {
        s_.regions.erase(s_.regions.begin() + r);
        p_.region_where.erase(p_.region_where.begin() + r);
        --p_.map_regions;
        split_notes.push_back(
            {RepairNote::Subject::Region, original.name, where.loc,
             "region '" + original.name + "' has no free space (it covers only walls); it is dropped"});
        result.add(original.name, {});
        continue;
      }
      std::vector<std::string> names{original.name};
      int suffix = 2;
      for (std::size_t k = 1; k < it->parts.size(); ++k) {
        names.push_back(freeName(s_, taken, original.name, suffix));
        taken.insert(names.back());
      }
      s_.regions[r].polygon = reshape(grid_, it->parts[0]);
      for (std::size_t k = 1; k < it->parts.size(); ++k) {
        RegionSpec part = original;
        part.name = names[k];
        part.polygon = reshape(grid_, it->parts[k]);
        s_.regions.insert(s_.regions.begin() + r + static_cast<std::ptrdiff_t>(k), part);
        p_.region_where.insert(p_.region_where.begin() + r + static_cast<std::ptrdiff_t>(k), where);
      }
      p_.map_regions += it->parts.size() - 1;
      if (it->parts.size() > 1)
        split_notes.push_back(
            {RepairNote::Subject::Region, original.name, where.loc, splitText(original.name, *it, names)});
      result.add(original.name, names);
    }
    notes.insert(notes.end(), split_notes.rbegin(), split_notes.rend());
    return result;
  }

  static std::string splitText(const std::string& name, const Reshaped& rs,
                               const std::vector<std::string>& names) {
    std::string text = "region '" + name + "' is split by walls into " + std::to_string(rs.parts.size()) +
                       " parts that only doors join; the largest (" + area(rs.parts[0].size(), kRes) +
                       ") keeps the name, ";
    for (std::size_t k = 1; k < rs.parts.size(); ++k)
      text += std::string(k > 1 ? (k + 1 == rs.parts.size() ? " and " : ", ") : "") + "'" + names[k] + "' (" +
              area(rs.parts[k].size(), kRes) + ")";
    text += rs.parts.size() > 2 ? " are new regions" : " is a new region";
    if (rs.slivers) text += "; slivers of " + area(rs.slivers, kRes) + " beyond its walls are dropped";
    return text;
  }

  Parsed& p_;
  WorldSpec& s_;
  const int n_;
  const GridMap grid_;
  std::vector<std::vector<int>> cells_;   // each region's raster cells
  std::vector<std::vector<int>> claims_;  // each cell's claimants
  std::vector<int> label_;                // each cell's room (component), -1 for walls
  std::vector<std::map<int, int>> in_room_;
  std::vector<double> polygon_area_;
  std::map<std::pair<int, int>, int> shared_;  // cells in common per pair
  std::set<std::pair<int, int>> reported_;
  std::vector<std::set<int>> lost_;
  std::map<std::pair<int, int>, std::array<int, 2>> went_;  // pair -> cells to first, to second
};

}  // namespace

RegionParts repairRegions(Parsed& p, std::vector<RepairNote>& notes) {
  if (p.map_regions == 0) return RegionParts();
  return RegionRepair(p).run(notes);
}

void repairApproaches(Parsed& p, std::size_t first_door, std::vector<RepairNote>& notes) {
  WorldSpec& s = p.spec;
  const double radius = s.robot.footprint_radius;
  auto clearance = [&](const Vec2& q) { return std::min(distanceToWalls(s, q), distanceToObstacles(s, q)); };
  for (std::size_t i = first_door; i < s.doors.size(); ++i) {
    const DoorSpec& d = s.doors[i];
    for (int k = 0; k < 2; ++k) {
      const std::string& name = p.door_between[i][k].first;
      const int r = s.regionIndex(name);
      auto it = p.door_approach[i].find(name);
      if (r < 0 || it == p.door_approach[i].end()) continue;
      Pose2& pose = it->second.first;
      const Where& where = it->second.second;
      if (!pointInPolygon(pose.position, s.regions[r].polygon)) continue;  // a strict error
      const double before = clearance(pose.position);
      if (before >= radius) continue;
      const double side = (pose.position - d.center).dot(d.normal()) >= 0.0 ? 1.0 : -1.0;
      const Vec2 out = side * d.normal();
      std::optional<Vec2> found;
      const double step = 0.01;
      for (int j = 1; j * step <= kApproachSearch + 1e-9 && !found; ++j)
        for (double sign : {1.0, -1.0}) {
          const Vec2 q = pose.position + sign * j * step * out;
          if ((q - d.center).dot(out) >= radius && pointInPolygon(q, s.regions[r].polygon) &&
              clearance(q) >= radius + kApproachMargin) {
            found = q;
            break;
          }
        }
      const std::string what = "approach pose of door '" + d.name + "' for '" + name + "' at " +
                               at(pose.position) + " is " + num(before) +
                               " m from an obstacle, closer than the robot's radius " + num(radius) + " m; ";
      if (found) {
        auto nm = [](double v) { return std::round(v * 1e6) / 1e6; };
        const Vec2 q(nm(found->x()), nm(found->y()));
        notes.push_back({RepairNote::Subject::Door, d.name, where.loc,
                         what + "it moves " + num((q - pose.position).norm()) +
                             " m along the door's normal to " + at(q)});
        const Vec2 face = d.center - q;
        pose = Pose2{q, std::atan2(face.y(), face.x())};
      } else {
        notes.push_back({RepairNote::Subject::Door, d.name, where.loc,
                         what + "no clear pose lies within " + num(kApproachSearch) +
                             " m along the door's normal, so the door is kept but unreachable from '" + name +
                             "', and plans do not go through it"});
        p.door_unreachable[i].push_back({name, where});
      }
    }
  }
}

std::string connectionAfterDrop(const Parsed& p, const std::string& a, const std::string& b) {
  const WorldSpec& s = p.spec;
  const int ra = s.regionIndex(a), rb = s.regionIndex(b);
  if (ra < 0 || rb < 0) return "";
  const GridMap grid = closedRaster(s);
  std::vector<int> label;
  labelComponents(grid, label);
  // Regions joined: by sharing a room (doors closed), or by a door.
  std::vector<int> parent(s.regions.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> root = [&](int x) { return parent[x] == x ? x : parent[x] = root(parent[x]); };
  std::map<int, int> room_region;
  for (std::size_t r = 0; r < s.regions.size(); ++r)
    for (int c : cellsInPolygon(grid, s.regions[r].polygon))
      if (label[c] >= 0) {
        auto [it, fresh] = room_region.insert({label[c], static_cast<int>(r)});
        if (!fresh) parent[root(static_cast<int>(r))] = root(it->second);
      }
  for (std::size_t i = 0; i < s.doors.size(); ++i) {
    const int x = s.regionIndex(p.door_between[i][0].first), y = s.regionIndex(p.door_between[i][1].first);
    if (x >= 0 && y >= 0) parent[root(x)] = root(y);
  }
  return root(ra) == root(rb) ? "'" + a + "' and '" + b + "' stay connected by other ways"
                              : "'" + a + "' and '" + b + "' lose their connection";
}

}  // namespace tmprl::world::repair
