// The motion planner and the geometry under it: exact clearance checks, the exact
// tangent-graph reference, path tightening, and the OMPL roadmap planner measured against the
// reference.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "path_tightening.hpp"
#include "reference/exact_paths.hpp"
#include "support/test_helpers.hpp"
#include "tmprl/check.hpp"
#include "tmprl/planning/motion_planner.hpp"
#include "tmprl/rng.hpp"

using namespace tmprl;
using namespace tmprl::planning;
using reference::ExactPath;
using reference::TangentGraph;
using world::Vec2;

namespace {

Core rect(Vec2 c, double angle, double hl, double hw) {
  Core k;
  k.centre = c;
  k.axis = Vec2(std::cos(angle), std::sin(angle));
  k.half_length = hl;
  k.half_width = hw;
  return k;
}

Core disc(Vec2 c, double r) {
  Core k;
  k.kind = Core::Kind::Disc;
  k.centre = c;
  k.radius = r;
  return k;
}

// Distance of a segment to a core by dense sampling: the brute-force reference.
double sampledDistance(const Core& c, const Vec2& a, const Vec2& b) {
  double best = 1e9;
  for (int i = 0; i <= 2000; ++i) best = std::min(best, c.distance(a + (b - a) * (i / 2000.0)));
  return best;
}

// Every segment of the path keeps `radius` (less a tolerance) from every present core.
void expectClear(const ObstacleField& field, const std::vector<Vec2>& path, double radius,
                 const DoorSet& open) {
  for (std::size_t i = 1; i < path.size(); ++i)
    EXPECT_TRUE(field.segmentFree(path[i - 1], path[i], radius - 1e-6, open))
        << "segment " << i << " (" << path[i - 1].transpose() << ") -> (" << path[i].transpose() << ")";
}

world::WorldSpec smallWorld() {
  return world::loadWorld(tmprl::test::worldPath("small"));
}

std::vector<Vec2> queryPoints(const world::WorldSpec& w) {
  std::vector<Vec2> pts;
  for (const auto& l : w.landmarks) pts.push_back(l.pose.position);
  for (const auto& d : w.doors)
    for (const auto& a : d.approach) pts.push_back(a.position);
  return pts;
}

}  // namespace

TEST(Core, SegmentDistanceMatchesSampling) {
  Rng rng(3);
  const std::vector<Core> cores = {rect({0, 0}, 0.3, 1.0, 0.2), rect({1, 2}, -1.1, 0.05, 2.0),
                                   disc({-1, 1}, 0.4)};
  for (int trial = 0; trial < 300; ++trial) {
    const Vec2 a(rng.uniform(-3, 3), rng.uniform(-3, 3)), b(rng.uniform(-3, 3), rng.uniform(-3, 3));
    for (const Core& c : cores) {
      const double exact = c.distance(a, b);
      EXPECT_NEAR(exact, sampledDistance(c, a, b), 5e-3) << "trial " << trial;
      EXPECT_LE(exact, sampledDistance(c, a, b) + 1e-12);  // never farther than any sampled point
    }
  }
}

// The cheap bound the field's queries skip cores with: whenever it says "beyond r", the exact
// distance is at least r, and it says so for most far cores (or it would save nothing).
TEST(Core, ClearlyBeyondNeverSkipsACoreWithinReach) {
  Rng rng(8);
  const std::vector<Core> cores = {rect({0, 0}, 0.3, 1.0, 0.2), rect({1, 2}, -1.1, 0.05, 2.0),
                                   rect({-2, 0.5}, 0.0, 0.6, 0.6)};
  int beyond = 0, far = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const Vec2 a(rng.uniform(-4, 4), rng.uniform(-4, 4));
    // Segments, points (a = b, as clearance and pushOut ask) and segments grazing at r.
    const Vec2 b = trial % 3 == 0 ? a : Vec2(a + Vec2(rng.uniform(-2, 2), rng.uniform(-2, 2)));
    for (const Core& c : cores) {
      const double exact = c.distance(a, b);
      // At the distance exactly, and a hair beyond it, too.
      const double r = trial % 5 == 0 ? exact : trial % 5 == 1 ? exact + 5e-10 : rng.uniform(0.0, 1.5);
      if (c.clearlyBeyond(a, b, r)) {
        ++beyond;
        ASSERT_GE(exact, r) << "trial " << trial;
      }
      far += exact > r + 0.5;
    }
  }
  EXPECT_GT(beyond, far / 2);
  EXPECT_FALSE(disc({0, 0}, 0.1).clearlyBeyond({5, 5}, {6, 6}, 0.1));  // discs: never claimed
}

TEST(ObstacleField, AgreesWithBruteForceOnRandomSegments) {
  const world::WorldSpec w = smallWorld();
  const ObstacleField field(w, 1.0, 0.7);
  Rng rng(5);
  int free_count = 0;
  // With every door closed, the shut leaves are there; with every door open, the open leaves of
  // the hinged doors are.
  ASSERT_TRUE(
      std::any_of(field.cores().begin(), field.cores().end(), [](const Core& c) { return c.when_open; }));
  for (const bool open : {false, true}) {
    const DoorSet doors = open ? DoorSet::allOpen(w.doors.size()) : DoorSet::allClosed(w.doors.size());
    auto present = [&](const Core& c) { return c.door < 0 || c.when_open == open; };
    for (int trial = 0; trial < 2000; ++trial) {
      const Vec2 a(rng.uniform(-1, 13), rng.uniform(-1, 8));
      const Vec2 b = a + Vec2(rng.uniform(-4, 4), rng.uniform(-4, 4));
      const double r = rng.uniform(0.05, 0.6);
      double nearest = 1e9;
      for (const Core& c : field.cores())
        if (present(c)) nearest = std::min(nearest, c.distance(a, b));
      EXPECT_EQ(field.segmentFree(a, b, r, doors), nearest >= r) << "trial " << trial;
      // A point is free when every obstacle core is at least r from it (a core's distance to the
      // zero-length segment a-a, computed apart from the field's own point query).
      double nearest_point = 1e9;
      for (const Core& c : field.cores())
        if (present(c)) nearest_point = std::min(nearest_point, c.distance(a, a));
      EXPECT_EQ(field.pointFree(a, r, doors), nearest_point >= r) << "trial " << trial;
      free_count += nearest >= r;
    }
  }
  EXPECT_GT(free_count, 200);  // the test saw both answers
  EXPECT_LT(free_count, 1800);
}

TEST(ObstacleField, OpenDoorsAreAbsent) {
  const world::WorldSpec w = smallWorld();
  const ObstacleField field(w, 1.0);
  const int door = w.doorIndex("door_a");
  const Vec2 south(3, 1.2), north(3, 2.8);  // straight through door_a
  DoorSet open = DoorSet::allClosed(w.doors.size());
  EXPECT_FALSE(field.segmentFree(south, north, 0.3, open));
  open.set(door, true);
  EXPECT_TRUE(field.segmentFree(south, north, 0.3, open));
  std::vector<int> near;
  field.doorsNear(south, north, 0.3, near);
  EXPECT_EQ(near, std::vector<int>{door});
}

// Around a 2 x 2 square grown by 0.5 from (-3, 0) to (3, 0): two tangents, two arcs and the
// top edge, by hand.
TEST(TangentGraph, ShortestPathAroundASquareIsAnalytic) {
  const ObstacleField field({rect({0, 0}, 0.0, 1.0, 1.0)}, 1.0);
  const TangentGraph graph(field, 0.5, DoorSet());
  const ExactPath p = graph.shortest({-3, 0}, {3, 0});
  ASSERT_TRUE(p.found);
  const double d = std::sqrt(5.0), tangent = std::sqrt(d * d - 0.25);
  const double arc = std::atan2(1.0, 2.0) + std::asin(0.5 / d);
  EXPECT_NEAR(p.length, 2 * tangent + 2 * 0.5 * arc + 2.0, 1e-6);
  // A straight shot when nothing is in the way.
  EXPECT_NEAR(graph.shortest({-3, 2}, {3, 2}).length, 6.0, 1e-9);
  // Points in collision have no path.
  EXPECT_FALSE(graph.shortest({0, 1.2}, {3, 0}).found);
}

TEST(TangentGraph, AroundADiscIsAnalytic) {
  const ObstacleField field({disc({0, 0}, 0.5)}, 1.0);
  const TangentGraph graph(field, 0.5, DoorSet());
  const ExactPath p = graph.shortest({-2, 0}, {2, 0});
  ASSERT_TRUE(p.found);
  // Grown radius 1: tangents of length sqrt(3) and an arc of pi/3 on each side.
  EXPECT_NEAR(p.length, 2 * std::sqrt(3.0) + 2 * world::kPi / 6, 1e-6);
}

TEST(PathTightener, PullsAZigZagTautAroundACorner) {
  const ObstacleField field({rect({0, 0}, 0.0, 1.0, 1.0)}, 1.0);
  const auto free = [&](const Vec2& a, const Vec2& b, double r) {
    return field.segmentFree(a, b, r, DoorSet());
  };
  std::vector<Vec2> path = {{-3, 0}, {-3, 2.5}, {-1, 3}, {0, 2.2}, {1, 3}, {3, 2.5}, {3, 0}};
  std::vector<double> radii(path.size(), 0.5);
  for (std::size_t i = 1; i < path.size(); ++i) ASSERT_TRUE(free(path[i - 1], path[i], 0.5));
  const auto approach = [&](const Vec2& a, const Vec2& b, double cap) {
    return field.closestApproach(a, b, DoorSet(), cap);
  };
  const auto push = [&](const Vec2& p, double r) { return field.pushOut(p, r, DoorSet()); };
  PathTightener(free, approach, push).tighten(path, radii);
  expectClear(field, path, 0.5, DoorSet());
  const double optimum = TangentGraph(field, 0.5, DoorSet()).shortest({-3, 0}, {3, 0}).length;
  EXPECT_LT(pathLength(path), optimum * 1.002);
  EXPECT_GE(pathLength(path), optimum - 1e-6);
}

TEST(MotionPlanner, PathsAreCollisionFreeAndWithinTwoPercentOfTheOptimum) {
  const world::WorldSpec w = smallWorld();
  MotionPlanner planner(w, 1);
  const DoorSet open = DoorSet::allOpen(w.doors.size());
  const TangentGraph exact(planner.field(), planner.radius(), open);
  const std::vector<Vec2> pts = queryPoints(w);
  double worst = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = 0; j < pts.size(); ++j) {
      if (i == j) continue;
      const MotionPath p = planner.plan(pts[i], pts[j], open);
      ASSERT_EQ(p.status, PathStatus::Exact) << i << " -> " << j;
      EXPECT_EQ(p.points.front(), pts[i]);
      EXPECT_EQ(p.points.back(), pts[j]);
      EXPECT_NEAR(p.length, pathLength(p.points), 1e-9);
      // Start and goal may sit within the margin; the rest keeps the full radius.
      expectClear(planner.field(), p.points, planner.footprintRadius(), open);
      const ExactPath best = exact.shortest(pts[i], pts[j]);
      ASSERT_TRUE(best.found);
      EXPECT_GE(p.length, best.length - 1e-6);
      EXPECT_LE(p.length, 1.02 * best.length) << i << " -> " << j;
      worst = std::max(worst, p.length / best.length);
    }
  RecordProperty("worst_ratio", std::to_string(worst));
}

TEST(MotionPlanner, ClosedDoorsRouteAroundOrLeaveNoPath) {
  const world::WorldSpec w = smallWorld();
  MotionPlanner planner(w, 2);
  const Vec2 desk_a = w.landmarks[w.landmarkIndex("desk_a")].pose.position;
  const Vec2 west_end = w.landmarks[w.landmarkIndex("west_end")].pose.position;
  DoorSet doors = DoorSet::allClosed(w.doors.size());
  EXPECT_EQ(planner.plan(desk_a, west_end, doors).status, PathStatus::NoPath);
  EXPECT_TRUE(std::isinf(planner.cost(desk_a, west_end, doors)));

  // Through door_b and door_ab only: the long way round, through room_b.
  doors.set(w.doorIndex("door_b"), true);
  doors.set(w.doorIndex("door_ab"), true);
  const MotionPath around = planner.plan(desk_a, west_end, doors);
  ASSERT_EQ(around.status, PathStatus::Exact);
  expectClear(planner.field(), around.points, planner.footprintRadius(), doors);
  bool via_room_b = false;
  for (const Vec2& p : around.points) via_room_b |= p.x() > 6.5;
  EXPECT_TRUE(via_room_b);

  doors.set(w.doorIndex("door_a"), true);
  const MotionPath direct = planner.plan(desk_a, west_end, doors);
  ASSERT_EQ(direct.status, PathStatus::Exact);
  EXPECT_LT(direct.length, around.length - 3.0);

  // Approximate: the reachable point nearest the goal, inside room_a.
  PlanOptions approx;
  approx.allow_approximate = true;
  const MotionPath part = planner.plan(desk_a, west_end, DoorSet::allClosed(w.doors.size()), approx);
  ASSERT_EQ(part.status, PathStatus::Approximate);
  EXPECT_EQ(w.regionAt(part.points.back()), w.regionIndex("room_a"));
}

TEST(MotionPlanner, InvalidStartAndGoal) {
  const world::WorldSpec w = smallWorld();
  MotionPlanner planner(w, 1);
  const DoorSet open = DoorSet::allOpen(w.doors.size());
  EXPECT_EQ(planner.plan({4, 2.05}, {1, 1}, open).status, PathStatus::InvalidStart);  // in a wall
  EXPECT_EQ(planner.plan({1, 1}, {0.1, 1}, open).status, PathStatus::InvalidGoal);    // against one
  // Within the margin but clear of the footprint is a valid start (the robot stops there).
  const Vec2 in_margin(1, 0.05 + planner.footprintRadius() + 0.02);
  EXPECT_LT(planner.field().clearance(in_margin, open, 1.0), planner.radius());
  EXPECT_EQ(planner.plan(in_margin, {11, 1}, open).status, PathStatus::Exact);
}

TEST(MotionPlanner, SameSeedSamePathsAndCachedCosts) {
  const world::WorldSpec w = smallWorld();
  MotionPlanner a(w, 9), b(w, 9);
  EXPECT_EQ(a.milestones(), b.milestones());
  EXPECT_EQ(a.roadmapEdges(), b.roadmapEdges());
  const DoorSet open = DoorSet::allOpen(w.doors.size());
  const MotionPath pa = a.plan({1, 1}, {10.5, 5.5}, open), pb = b.plan({1, 1}, {10.5, 5.5}, open);
  ASSERT_EQ(pa.points.size(), pb.points.size());
  for (std::size_t i = 0; i < pa.points.size(); ++i) EXPECT_EQ(pa.points[i], pb.points[i]);

  a.clearCache();
  const double c1 = a.cost({1, 1}, {10.5, 5.5}, open);
  EXPECT_EQ(a.cacheSize(), 1u);
  EXPECT_EQ(a.cost({1, 1}, {10.5, 5.5}, open), c1);
  EXPECT_EQ(a.cacheSize(), 1u);
  a.cost({1, 1}, {10.5, 5.5}, DoorSet::allClosed(w.doors.size()));  // another door set, another entry
  EXPECT_EQ(a.cacheSize(), 2u);
  // A query a tenth of a millimetre away is its own query: it starts where it was asked to.
  const MotionPath near = a.plan({1.0001, 1}, {10.5, 5.5}, open);
  EXPECT_EQ(near.points.front(), Vec2(1.0001, 1));
  EXPECT_EQ(a.cacheSize(), 3u);
}

// A shared planner (one per experiment thread) plans to the bit as its own-roadmap twin does,
// from another thread too, and keeps its cache apart.
TEST(MotionPlanner, ASharedRoadmapPlansAsItsOwnAndCachesApart) {
  const world::WorldSpec w = smallWorld();
  MotionPlanner own(w, 9);
  std::unique_ptr<MotionPlanner> shared;
  {
    MotionPlanner original(w, 9);
    shared = original.share();
    original.cost({1, 1}, {10.5, 5.5}, DoorSet::allOpen(w.doors.size()));
    EXPECT_EQ(original.cacheSize(), 1u);
    EXPECT_EQ(shared->cacheSize(), 0u);
  }  // the roadmap outlives the planner that built it
  EXPECT_EQ(shared->milestones(), own.milestones());
  EXPECT_EQ(shared->roadmapEdges(), own.roadmapEdges());
  const std::vector<std::pair<Vec2, Vec2>> queries = {
      {{1, 1}, {10.5, 5.5}}, {{10.5, 5.5}, {1.5, 6}}, {{2, 5}, {11, 1}}};
  for (const DoorSet& doors : {DoorSet::allOpen(w.doors.size()), DoorSet::allClosed(w.doors.size())}) {
    for (const auto& [from, to] : queries) {
      MotionPath mine = own.plan(from, to, doors);
      MotionPath theirs;
      std::thread([&] { theirs = shared->plan(from, to, doors); }).join();
      ASSERT_EQ(mine.status, theirs.status);
      ASSERT_EQ(mine.points, theirs.points);
      EXPECT_EQ(mine.length, theirs.length);
    }
  }
}

TEST(MotionPlanner, ExtraObstaclesBlockTheCorridor) {
  const world::WorldSpec w = smallWorld();
  MotionPlanner planner(w, 1);
  const DoorSet closed = DoorSet::allClosed(w.doors.size());
  ExtraObstacles wall_of_points;
  wall_of_points.radius = 0.02;
  for (double y = 0.05; y < 2.0; y += 0.05) wall_of_points.points.push_back({6, y});
  PlanOptions options;
  options.extra = &wall_of_points;
  EXPECT_EQ(planner.plan({1, 1}, {11, 1}, closed, options).status, PathStatus::NoPath);
  // With door_a, door_ab and door_b open the robot goes round through the rooms.
  const MotionPath around = planner.plan({1, 1}, {11, 1}, DoorSet::allOpen(w.doors.size()), options);
  ASSERT_EQ(around.status, PathStatus::Exact);
  std::vector<Core> discs;
  for (const Vec2& q : wall_of_points.points) discs.push_back(disc(q, wall_of_points.radius));
  expectClear(ObstacleField(discs, 1.0), around.points, planner.footprintRadius(), DoorSet());
}

// --- our own bugs fail loudly -------------------------------------------------------------------

TEST(MotionPlanner, AWrongSizeDoorSetIsOurBugAndSaysSo) {
  const world::WorldSpec w = smallWorld();
  MotionPlanner planner(w, 1);
  const Vec2 a = w.landmarks[0].pose.position, b = w.landmarks[1].pose.position;
  try {
    planner.plan(a, b, DoorSet::allOpen(w.doors.size() + 1));
    ADD_FAILURE() << "a DoorSet of the wrong size was accepted";
  } catch (const InternalError& e) {
    EXPECT_NE(std::string(e.what()).find("a DoorSet of " + std::to_string(w.doors.size() + 1) + " doors"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(planner.cost(a, b, DoorSet()), InternalError);  // the planner takes no "empty means closed"
  EXPECT_THROW(planner.field().pointFree(a, 0.3, DoorSet::allClosed(w.doors.size() - 1)), InternalError);
  EXPECT_THROW(planner.field().segmentFree(a, b, 0.3, DoorSet::allOpen(w.doors.size() + 2)), InternalError);
  EXPECT_NO_THROW(planner.field().pointFree(a, 0.3, DoorSet()));  // the field's empty set: all closed
}

TEST(MotionPlanner, CachedAnswersAreThoseOfTheExactDoorSetAsked) {
  // Every subset of the small world's doors, asked twice in a shuffled order: each cached answer
  // is what an uncached planner computes for exactly that door set.
  const world::WorldSpec w = smallWorld();
  ASSERT_LE(w.doors.size(), 6u);
  MotionPlanner cached(w, 5), fresh(w, 5);
  const Vec2 a = w.landmarks[0].pose.position, b = w.landmarks[w.landmarks.size() - 1].pose.position;
  const unsigned subsets = 1u << w.doors.size();
  tmprl::Rng rng(9);
  for (int round = 0; round < 2; ++round)
    for (unsigned k = 0; k < subsets; ++k) {
      const unsigned mask = static_cast<unsigned>(rng.below(subsets));
      DoorSet open = DoorSet::allClosed(w.doors.size());
      for (std::size_t d = 0; d < w.doors.size(); ++d) open.set(static_cast<int>(d), (mask >> d) & 1u);
      PlanOptions uncached;
      uncached.use_cache = false;
      const MotionPath want = fresh.plan(a, b, open, uncached);
      const MotionPath got = cached.plan(a, b, open);
      EXPECT_EQ(got.status, want.status) << "doors " << mask;
      EXPECT_EQ(got.points, want.points) << "doors " << mask;
    }
  EXPECT_LE(cached.cacheSize(), subsets);
}
