// Room segmentation (tmprl/world/segmentation.hpp): each rule on a floor drawn to need it, the
// distance transform against brute force, the scores against a hand-worked case, and the import
// of a map alone and of annotations that do not fit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include "tmprl/world/ros_map.hpp"
#include "tmprl/world/segmentation.hpp"
#include "tmprl/world/segmentation_score.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::world {
namespace {

namespace fs = std::filesystem;

// A floor drawn in its own frame (metres), turned by `angle` degrees about the origin, and
// rasterised at 5 cm by cell centres: solid wall everywhere, then the drawn rectangles in order.
class Floor {
 public:
  Floor(double width, double height, double angle_deg = 0.0)
      : w_(width), h_(height), a_(degToRad(angle_deg)) {}
  Floor& carve(double x0, double y0, double x1, double y1) { return op(x0, y0, x1, y1, OccupancyMap::Free); }
  Floor& block(double x0, double y0, double x1, double y1) {
    return op(x0, y0, x1, y1, OccupancyMap::Occupied);
  }
  Floor& unknown(double x0, double y0, double x1, double y1) {
    return op(x0, y0, x1, y1, OccupancyMap::Unknown);
  }

  OccupancyMap map() const {
    const double c = std::cos(a_), s = std::sin(a_);
    Vec2 lo(1e9, 1e9), hi(-1e9, -1e9);
    for (double x : {0.0, w_})
      for (double y : {0.0, h_}) {
        const Vec2 p(c * x - s * y, s * x + c * y);
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    OccupancyMap m;
    m.source_file = "floor.yaml";
    m.resolution = 0.05;
    m.origin = Vec2(std::floor(lo.x() / 0.05) * 0.05 - 0.5, std::floor(lo.y() / 0.05) * 0.05 - 0.5);
    m.width = static_cast<int>(std::ceil((hi.x() - m.origin.x() + 0.5) / 0.05));
    m.height = static_cast<int>(std::ceil((hi.y() - m.origin.y() + 0.5) / 0.05));
    m.cells.assign(static_cast<std::size_t>(m.width) * m.height, OccupancyMap::Occupied);
    for (int row = 0; row < m.height; ++row)
      for (int col = 0; col < m.width; ++col) {
        const Vec2 p = m.cellCenter(col, row);
        const Vec2 q(c * p.x() + s * p.y(), -s * p.x() + c * p.y());  // into the floor's frame
        for (const auto& o : ops_)
          if (q.x() >= o.x0 && q.x() <= o.x1 && q.y() >= o.y0 && q.y() <= o.y1)
            m.cells[static_cast<std::size_t>(row) * m.width + col] = o.value;
      }
    return m;
  }
  /// A point of the floor's frame in the map's.
  Vec2 at(double x, double y) const {
    return {std::cos(a_) * x - std::sin(a_) * y, std::sin(a_) * x + std::cos(a_) * y};
  }

 private:
  struct Op {
    double x0, y0, x1, y1;
    std::uint8_t value;
  };
  Floor& op(double x0, double y0, double x1, double y1, std::uint8_t v) {
    ops_.push_back({x0, y0, x1, y1, v});
    return *this;
  }
  double w_, h_, a_;
  std::vector<Op> ops_;
};

// A corridor along the south (y 0..2) and two rooms north of it (x 0..5 and 5..10, y 2..7),
// walls 0.15 m thick on the shared edges, a doorway 0.9 m wide from the corridor into each room.
Floor twoRooms(double angle = 0.0) {
  Floor f(10.3, 7.3, angle);
  f.carve(0.15, 0.15, 10.15, 2.0);   // corridor
  f.carve(0.15, 2.15, 5.0, 7.15);    // room west
  f.carve(5.15, 2.15, 10.15, 7.15);  // room east
  f.carve(2.0, 1.9, 2.9, 2.25);      // doorway west, centre (2.45, 2.075)
  f.carve(7.0, 1.9, 7.9, 2.25);      // doorway east, centre (7.45, 2.075)
  return f;
}

const SegmentedDoor* doorNear(const Segmentation& s, const Vec2& p, double within = 0.3) {
  for (const auto& d : s.doors)
    if ((d.center() - p).norm() < within) return &d;
  return nullptr;
}

TEST(Segmentation, TwoRoomsAndACorridorThroughTheirDoorways) {
  const Floor f = twoRooms();
  const Segmentation s = segmentMap(f.map());
  ASSERT_EQ(s.regions.size(), 3u);
  ASSERT_EQ(s.doors.size(), 2u);
  for (const Vec2& c : {f.at(2.45, 2.075), f.at(7.45, 2.075)}) {
    const SegmentedDoor* d = doorNear(s, c, 0.15);
    ASSERT_NE(d, nullptr) << c.transpose();
    EXPECT_NEAR(d->width, 0.9, 0.1);
  }
  // Names in reading order (north to south, west to east), kinds from shape; the start is the
  // corridor's.
  std::vector<std::string> names;
  for (const auto& r : s.regions) names.push_back(r.name + ":" + r.kind);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"corridor_1:corridor", "room_1:room", "room_2:room"}));
  for (const auto& r : s.regions) {
    if (r.name == "room_1") {
      EXPECT_LT(r.open_point.x(), 5.0) << "room_1 is the western room";
    }
    if (r.name == "room_2") {
      EXPECT_GT(r.open_point.x(), 5.0);
    }
  }
  ASSERT_GE(s.start_region, 0);
  EXPECT_EQ(s.regions[s.start_region].name, "corridor_1");
  EXPECT_EQ(s.doors[0].name.rfind("door_", 0), 0u);
}

TEST(Segmentation, ApproachPosesStandClearOnBothSidesFacingTheDoor) {
  Floor f = twoRooms();
  f.block(2.2, 3.1, 2.7, 3.6);  // a cabinet in the west room, where its approach pose would stand
  const OccupancyMap m = f.map();
  const Segmentation s = segmentMap(m);
  for (const auto& d : s.doors)
    for (int k = 0; k < 2; ++k) {
      ASSERT_TRUE(d.approach[k]) << d.name;
      const Pose2& a = *d.approach[k];
      int col, row;
      ASSERT_TRUE(m.cellOf(a.position, col, row));
      EXPECT_EQ(s.label[row * m.width + col], d.regions[k]) << d.name << " side " << k;
      EXPECT_TRUE(pointInPolygon(a.position, s.regions[d.regions[k]].polygon));
      // Clear of every blocked cell by the radius and the margin.
      for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x)
          if (m.blocked(x, y)) {
            ASSERT_GT((m.cellCenter(x, y) - a.position).norm() - 0.05, 0.25 + 0.1 - 0.04);
          }
      const Vec2 to_door = d.center() - a.position;
      EXPECT_NEAR(wrapAngle(std::atan2(to_door.y(), to_door.x()) - a.yaw), 0.0, 1e-9);
    }
}

TEST(Segmentation, TheSameMapGivesTheSameRegionsDoorsAndNames) {
  const OccupancyMap m = twoRooms().map();
  const Segmentation a = segmentMap(m), b = segmentMap(m);
  ASSERT_EQ(a.regions.size(), b.regions.size());
  for (std::size_t i = 0; i < a.regions.size(); ++i) {
    EXPECT_EQ(a.regions[i].name, b.regions[i].name);
    EXPECT_EQ(a.regions[i].polygon, b.regions[i].polygon);
  }
  ASSERT_EQ(a.doors.size(), b.doors.size());
  for (std::size_t i = 0; i < a.doors.size(); ++i) EXPECT_EQ(a.doors[i].name, b.doors[i].name);
  EXPECT_EQ(a.label, b.label);
}

TEST(Segmentation, ATurnedFloorSegmentsAsTheStraightOne) {
  for (double angle : {17.0, 30.0, -41.0}) {
    const Floor f = twoRooms(angle);
    const Segmentation s = segmentMap(f.map());
    EXPECT_EQ(s.regions.size(), 3u) << angle;
    EXPECT_EQ(s.doors.size(), 2u) << angle;
    EXPECT_NE(doorNear(s, f.at(2.45, 2.075), 0.2), nullptr) << angle;
    EXPECT_NE(doorNear(s, f.at(7.45, 2.075), 0.2), nullptr) << angle;
  }
}

// A room (x 0..7, y 2..7) over a corridor, its doorway at x 1..1.9; an alcove on its north side
// (x 2..5, y 7..9.5), 3 m wide and 2.5 m deep, whose mouth something partly blocks.
Floor roomWithAlcove() {
  Floor f(8.0, 10.0);
  f.carve(0.15, 0.15, 7.15, 2.0);
  f.carve(0.15, 2.15, 7.15, 7.15);
  f.carve(1.0, 1.9, 1.9, 2.25);
  f.carve(2.0, 7.0, 5.0, 9.5);
  return f;
}

TEST(Segmentation, AChairInAnAlcovesMouthIsNoJamb) {
  Floor f = roomWithAlcove();
  f.block(3.3, 7.0, 3.7, 7.4);  // a chair, 0.4 m (0.16 m^2): gaps of 1.3 m beside it
  const Segmentation s = segmentMap(f.map());
  EXPECT_EQ(s.regions.size(), 2u) << "the alcove is the room's";
  EXPECT_EQ(s.doors.size(), 1u);
}

TEST(Segmentation, ADeskInAnAlcovesMouthIsNoWall) {
  Floor f = roomWithAlcove();
  f.block(2.8, 7.0, 4.2, 7.7);  // a desk 1.4 x 0.7 m in its mouth: gaps of 0.8 m beside it
  const Segmentation s = segmentMap(f.map());
  EXPECT_EQ(s.regions.size(), 2u) << "the alcove is the room's";
  EXPECT_EQ(s.doors.size(), 1u);
}

TEST(Segmentation, ATableWithRoomAroundItIsNoDoor) {
  Floor f(7.0, 8.0);
  f.carve(0.15, 0.15, 6.15, 2.0);
  f.carve(0.15, 2.15, 6.15, 7.15);
  f.carve(1.0, 1.9, 1.9, 2.25);
  f.block(2.0, 3.5, 4.3, 5.8);  // a big table, 0.9 to 1.85 m from the walls all round
  const Segmentation s = segmentMap(f.map());
  EXPECT_EQ(s.regions.size(), 2u);
  EXPECT_EQ(s.doors.size(), 1u);
}

TEST(Segmentation, TwoDoorwaysBesideAPartitionThatEndsBetweenThem) {
  // One opening of 2 m in the corridor's north wall, and the partition between the two rooms
  // ending in its middle (as on 3NE): a doorway on each side of the partition's end.
  Floor f(10.3, 7.3);
  f.carve(0.15, 0.15, 10.15, 2.0);
  f.carve(0.15, 2.15, 5.0, 7.15);
  f.carve(5.15, 2.15, 10.15, 7.15);
  f.carve(4.1, 1.9, 6.1, 2.15);  // the opening; the partition (x 5..5.15) stops at y 2.15
  const Segmentation s = segmentMap(f.map());
  EXPECT_EQ(s.regions.size(), 3u);
  EXPECT_EQ(s.doors.size(), 2u);
  EXPECT_NE(doorNear(s, Vec2(4.55, 2.05), 0.25), nullptr);
  EXPECT_NE(doorNear(s, Vec2(5.6, 2.05), 0.25), nullptr);
}

TEST(Segmentation, ANarrowingThatDoesNotOpenUpIsNoDoor) {
  Floor f(20.3, 2.0);
  f.carve(0.15, 0.15, 20.15, 1.75);  // a corridor 1.6 m wide...
  f.block(10.0, 1.45, 10.3, 1.75);   // ...with a bump that narrows it to 1.3 m
  const Segmentation s = segmentMap(f.map());
  EXPECT_EQ(s.regions.size(), 1u);
  EXPECT_EQ(s.doors.size(), 0u);
}

TEST(Segmentation, ADoorwayAsWideAsTheNarrowCorridorItOpensInto) {
  Floor f(12.3, 6.0);
  f.carve(0.15, 0.15, 12.15, 1.45);  // a corridor 1.3 m wide
  f.carve(3.0, 1.6, 8.0, 5.6);       // a room north of it
  f.carve(5.0, 1.4, 6.2, 1.65);      // through a doorway of 1.2 m
  const Segmentation s = segmentMap(f.map());
  EXPECT_EQ(s.regions.size(), 2u);
  ASSERT_EQ(s.doors.size(), 1u);
  EXPECT_NEAR(s.doors[0].center().x(), 5.6, 0.1);
}

TEST(Segmentation, ASmallRoomJoinsItsNeighbourAcrossItsDoor) {
  Floor f(8.0, 5.0);
  f.carve(0.15, 0.15, 7.15, 2.0);
  f.carve(2.0, 2.15, 3.8, 4.0);  // a closet of 1.8 x 1.85 m = 3.3 m^2
  f.carve(2.5, 1.9, 3.3, 2.25);  // its doorway, 0.8 m
  SegmentationParams p;
  EXPECT_EQ(segmentMap(f.map(), p).regions.size(), 2u) << "a room of its own at the default";
  p.min_region_area = 4.0;
  const Segmentation s = segmentMap(f.map(), p);
  EXPECT_EQ(s.regions.size(), 1u);
  EXPECT_EQ(s.doors.size(), 0u);
}

TEST(Segmentation, FreeSpaceEnclosedOnItsOwnIsARegionWhenItIsBigEnough) {
  Floor f(10.0, 4.0);
  f.carve(0.15, 0.15, 6.0, 3.0);
  f.carve(6.5, 1.0, 7.3, 1.8);  // 0.8 x 0.8 m, walled in: a piece too small to be a room
  f.carve(7.6, 0.5, 7.7, 3.5);  // 3 m x 0.1 m: free cells too thin for any piece
  f.carve(8.5, 0.5, 8.7, 0.7);  // 0.2 x 0.2 m: a speck of free space, no region
  const Segmentation s = segmentMap(f.map());
  ASSERT_EQ(s.regions.size(), 3u);
  std::vector<std::pair<double, bool>> small;  // area, standable
  for (const auto& r : s.regions)
    if (r.area < 1.0) small.push_back({r.area, r.standable});
  std::sort(small.begin(), small.end());
  ASSERT_EQ(small.size(), 2u);
  EXPECT_NEAR(small[0].first, 0.3, 0.05) << "the slot";
  EXPECT_FALSE(small[0].second) << "the robot does not fit in 0.1 m";
  EXPECT_NEAR(small[1].first, 0.64, 0.05) << "the box";
  EXPECT_TRUE(small[1].second) << "the robot (0.25 m, and 0.1 m of margin) fits in 0.8 m";
}

TEST(Segmentation, SpecksInADoorwayAreSensorNoise) {
  Floor f = twoRooms();
  f.block(2.4, 2.05, 2.45, 2.1);  // one occupied cell in the middle of the west doorway
  const Segmentation s = segmentMap(f.map());
  EXPECT_EQ(s.doors.size(), 2u);
  EXPECT_NE(doorNear(s, Vec2(2.45, 2.075), 0.2), nullptr);
}

TEST(Segmentation, AnnotatedRegionsAreKeptAndAnnotatedDoorsAreDoors) {
  const Floor f = twoRooms();
  const OccupancyMap m = f.map();
  SegmentationHints hints;
  hints.regions = {"west"};
  hints.region_of_cell.assign(m.cells.size(), -1);
  for (int row = 0; row < m.height; ++row)
    for (int col = 0; col < m.width; ++col) {
      const Vec2 p = m.cellCenter(col, row);
      if (p.x() > 0.0 && p.x() < 5.07 && p.y() > 2.075 && p.y() < 7.3)
        hints.region_of_cell[row * m.width + col] = 0;
    }
  hints.doors = {{Vec2(6.95, 2.075), Vec2(7.95, 2.075)}};  // the east doorway, annotated
  const Segmentation s = segmentMap(m, SegmentationParams{}, hints);
  ASSERT_EQ(s.regions.size(), 2u) << "the corridor and the east room; the west room is annotated";
  ASSERT_EQ(s.doors.size(), 1u) << "the west doorway only: the east one is annotated";
  const SegmentedDoor& d = s.doors[0];
  EXPECT_NEAR(d.center().x(), 2.45, 0.15);
  EXPECT_TRUE(d.regions[0] == 0 || d.regions[1] == 0) << "it joins the annotated region";
  EXPECT_NE(d.name.find("west"), std::string::npos) << d.name;
}

TEST(Segmentation, TheDistanceTransformIsExact) {
  std::mt19937 rng(7);
  const int w = 61, h = 47;
  std::vector<std::uint8_t> blocked(w * h);
  for (auto& b : blocked) b = rng() % 37 == 0;
  std::vector<std::int32_t> d2, nearest;
  distanceTransform(blocked, w, h, d2, nearest);
  for (int c = 0; c < w * h; ++c) {
    int best = std::numeric_limits<int>::max();
    for (int q = 0; q < w * h; ++q)
      if (blocked[q]) {
        const int dx = c % w - q % w, dy = c / w - q / w;
        best = std::min(best, dx * dx + dy * dy);
      }
    ASSERT_EQ(d2[c], best) << c;
    const int dx = c % w - nearest[c] % w, dy = c / w - nearest[c] / w;
    ASSERT_EQ(dx * dx + dy * dy, best) << "its nearest blocked cell is at that distance";
  }
}

TEST(SegmentationScore, RecallPrecisionAndDoorsOfAHandWorkedCase) {
  // A 4 x 1 strip of free cells: ground truth rooms {0, 1} and {2, 3} with a door between
  // cells 1 and 2; the segmentation puts cells 0..2 in one region and cell 3 in another.
  OccupancyMap m;
  m.width = 4;
  m.height = 1;
  m.resolution = 1.0;
  m.cells.assign(4, OccupancyMap::Free);
  GroundTruth gt;
  gt.room = {0, 0, 1, 1};
  gt.room_cells = {2, 2};
  gt.doors = {{Vec2(2.0, 0.0), Vec2(2.0, 1.0)}};
  Segmentation s;
  s.regions.resize(2);
  s.label = {0, 0, 0, 1};
  SegmentedDoor d;
  d.end = {Vec2(3.0, 0.0), Vec2(3.0, 1.0)};
  s.doors = {d};
  const SegmentationScore score = scoreSegmentation(s, gt, m, 0.5);
  EXPECT_DOUBLE_EQ(score.recall, (2.0 / 2 + 1.0 / 2) / 2);     // room 0 all in region 0; room 1 half
  EXPECT_DOUBLE_EQ(score.precision, (2.0 / 3 + 1.0 / 1) / 2);  // region 0: 2 of 3 in room 0
  EXPECT_DOUBLE_EQ(score.doors_found, 0.0) << "1 m from the true door";
  EXPECT_DOUBLE_EQ(score.doors_matched, 0.0);
  s.doors[0].end = {Vec2(2.3, 0.0), Vec2(2.3, 1.0)};
  EXPECT_DOUBLE_EQ(scoreSegmentation(s, gt, m, 0.5).doors_found, 1.0);
}

// The bounds, on the generated corpus (test/data/maps/, make_floors.py): mean recall and
// precision at least 0.95 without furniture and 0.90 with it, and 0.90 of the doors found.
TEST(SegmentationCorpus, TheGeneratedFloorsMeetTheirBounds) {
  const fs::path dir = fs::path(TMPRL_TEST_DATA_DIR) / "maps";
  std::map<std::string, std::vector<SegmentationScore>> groups;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().stem().string();
    if (e.path().extension() != ".yaml" || !fs::exists(dir / (name + "_gt.png")) ||
        name.rfind("real-", 0) == 0)
      continue;
    const OccupancyMap map = loadOccupancyMap(e.path());
    const GroundTruth truth = readGroundTruth(map, dir / (name + "_gt.png"), dir / (name + "_doors.yaml"));
    const SegmentationScore score = scoreSegmentation(segmentMap(map), truth, map);
    EXPECT_GE(score.doors_found, 0.9) << name;
    groups[name.substr(0, name.find('-'))].push_back(score);
  }
  ASSERT_EQ(groups["plain"].size(), 10u);
  ASSERT_EQ(groups["furnished"].size(), 10u);
  for (const auto& [group, scores] : groups) {
    double recall = 0, precision = 0, doors = 0;
    for (const auto& s : scores) {
      recall += s.recall / scores.size();
      precision += s.precision / scores.size();
      doors += s.doors_found / scores.size();
    }
    const double bound = group == "plain" ? 0.95 : 0.90;
    EXPECT_GE(recall, bound) << group;
    EXPECT_GE(precision, bound) << group;
    EXPECT_GE(doors, 0.90) << group;
  }
}

// The paper's real floor: its annotated doors are the truth. 17 of its 25 are found (the eight
// missed open onto one wide opening with a neighbour's); among them the doorways side by side
// with a partition ending between them.
TEST(SegmentationCorpus, MostOf3NEsDoorsAreFoundFromTheMapAlone) {
  const fs::path dir = fs::path(TMPRL_SOURCE_DATA_DIR) / "worlds" / "maps" / "bwi-3ne";
  const OccupancyMap map = loadOccupancyMap(dir / "3ne.yaml");
  const GroundTruth truth = readGroundTruth(
      map, fs::path(TMPRL_TEST_DATA_DIR) / "maps" / "real-bwi-3ne_gt.png", dir / "doors.yaml");
  const SegmentationScore score = scoreSegmentation(segmentMap(map), truth, map);
  EXPECT_GE(score.doors_found * score.gt_doors, 17 - 1e-9);
  EXPECT_GE(score.doors_matched, 0.85);
  EXPECT_GE(score.recall, 0.95);
  EXPECT_GE(score.precision, 0.95);
}

}  // namespace
}  // namespace tmprl::world
