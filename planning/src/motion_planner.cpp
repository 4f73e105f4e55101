#include "tmprl/planning/motion_planner.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/ValidStateSampler.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/config.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>

#include "open_list.hpp"
#include "path_tightening.hpp"
#include "roadmap.hpp"
#include "tmprl/check.hpp"
#include "tmprl/seeds.hpp"

namespace tmprl::planning {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kBisections = 30;  // halvings of a blocked motion to find its last free point

Vec2 toVec(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1]};
}

// Exact straight-line motion checks against the field, instead of OMPL's sampling along the
// motion at a resolution that would have to be finer than a wall.
class ExactMotionValidator : public ob::MotionValidator {
 public:
  ExactMotionValidator(const ob::SpaceInformationPtr& si, const ObstacleField& field, double radius,
                       DoorSet open)
      : ob::MotionValidator(si), field_(field), radius_(radius), open_(std::move(open)) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = field_.segmentFree(toVec(s1), toVec(s2), radius_, open_);
    if (ok)
      ++valid_;
    else
      ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    // Bisect for the last free fraction of the motion.
    const Vec2 a = toVec(s1), b = toVec(s2);
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < kBisections; ++i) {
      const double mid = 0.5 * (lo + hi);
      (field_.segmentFree(a, a + mid * (b - a), radius_, open_) ? lo : hi) = mid;
    }
    last_valid.second = lo;
    if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, lo, last_valid.first);
    return false;
  }

 private:
  const ObstacleField& field_;
  double radius_;
  DoorSet open_;
};

// The roadmap's samples: the given seed points first, then a Halton sequence in bases 2 and 3
// shifted by a random offset (a Cranley-Patterson rotation), which covers the plane more evenly
// than independent draws. Deterministic for a seed; OMPL's own random streams are not used.
class SeededSampler : public ob::ValidStateSampler {
 public:
  SeededSampler(const ob::SpaceInformation* si, std::vector<Vec2> seeds, Vec2 lo, Vec2 hi, std::uint64_t seed)
      : ob::ValidStateSampler(si), seeds_(std::move(seeds)), lo_(lo), hi_(hi) {
    Rng rng(seed);
    shift_ = Vec2(rng.uniform(), rng.uniform());
    name_ = "seeded_halton";
  }
  bool sample(ob::State* state) override {
    auto* r = state->as<ob::RealVectorStateSpace::StateType>();
    while (next_seed_ < seeds_.size()) {
      const Vec2 p = seeds_[next_seed_++];
      r->values[0] = p.x();
      r->values[1] = p.y();
      if (si_->isValid(state)) return true;
    }
    for (unsigned attempt = 0; attempt < attempts_; ++attempt) {
      const Vec2 p = haltonPoint(index_++);
      r->values[0] = p.x();
      r->values[1] = p.y();
      if (si_->isValid(state)) return true;
    }
    return false;
  }
  bool sampleNear(ob::State* state, const ob::State* near, double distance) override {
    // PRM* only calls sample(); a nearby sample is a Halton point scaled into the square.
    const Vec2 c = toVec(near);
    auto* r = state->as<ob::RealVectorStateSpace::StateType>();
    for (unsigned attempt = 0; attempt < attempts_; ++attempt) {
      const Vec2 u = unitHalton(index_++);
      r->values[0] = c.x() + (2.0 * u.x() - 1.0) * distance;
      r->values[1] = c.y() + (2.0 * u.y() - 1.0) * distance;
      if (si_->satisfiesBounds(state) && si_->isValid(state)) return true;
    }
    return false;
  }
  std::uint64_t drawn() const { return index_; }

 private:
  static double radicalInverse(std::uint64_t i, unsigned base) {
    double f = 1.0, r = 0.0;
    while (i > 0) {
      f /= base;
      r += f * static_cast<double>(i % base);
      i /= base;
    }
    return r;
  }
  Vec2 unitHalton(std::uint64_t i) const {
    Vec2 u(radicalInverse(i + 1, 2) + shift_.x(), radicalInverse(i + 1, 3) + shift_.y());
    return {u.x() - std::floor(u.x()), u.y() - std::floor(u.y())};
  }
  Vec2 haltonPoint(std::uint64_t i) const { return lo_ + unitHalton(i).cwiseProduct(hi_ - lo_); }

  std::vector<Vec2> seeds_;
  Vec2 lo_, hi_, shift_;
  std::size_t next_seed_ = 0;
  std::uint64_t index_ = 0;
};

// A cached query: the exact bits of its end points and its exact door set (the hash only picks
// the bucket).
struct CacheKey {
  std::int64_t x0, y0, x1, y1;
  DoorSet doors;
  bool operator==(const CacheKey& o) const {
    return x0 == o.x0 && y0 == o.y0 && x1 == o.x1 && y1 == o.y1 && doors == o.doors;
  }
};
struct CacheKeyHash {
  std::size_t operator()(const CacheKey& k) const {
    std::uint64_t h = k.doors.hash();
    for (std::int64_t v : {k.x0, k.y0, k.x1, k.y1})
      h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

}  // namespace

std::string toString(PathStatus status) {
  switch (status) {
    case PathStatus::Exact:
      return "exact";
    case PathStatus::Approximate:
      return "approximate";
    case PathStatus::NoPath:
      return "no_path";
    case PathStatus::InvalidStart:
      return "invalid_start";
    case PathStatus::InvalidGoal:
      return "invalid_goal";
  }
  return "unknown";
}

std::string omplVersion() {
  return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
         std::to_string(OMPL_PATCH_VERSION);
}

double pathLength(const std::vector<Vec2>& points) {
  double len = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) len += (points[i] - points[i - 1]).norm();
  return len;
}

// Tuning of the roadmap and of queries (docs/navigation.md has the measurements behind them).
constexpr double kFieldReach = 0.5;          // m beyond the planning radius that field queries may ask about
constexpr double kProbeSpacing = 0.25;       // m between the probes that estimate the free area
constexpr double kMinMilestones = 16.0;      // a roadmap has at least this many milestones
constexpr unsigned long kMaxStalls = 8;      // growth rounds without a new milestone before giving up
constexpr int kSortedCandidatesFactor = 16;  // milestones ordered per query: this times connect_candidates
constexpr int kTriedCandidatesFactor = 8;    // milestones tried at most: this times connect_candidates
constexpr double kExtraBucket = 0.5;         // m: bucket size of a query's extra-obstacle field

struct MotionPlanner::Impl {
  MotionPlannerConfig config;
  double footprint;
  double radius;
  std::size_t door_count;
  ObstacleField field;
  std::shared_ptr<const Roadmap> roadmap_;  // shared by the planners share() makes
  std::unordered_map<CacheKey, MotionPath, CacheKeyHash> cache;

  Impl(const world::WorldSpec& spec, std::uint64_t seed, const MotionPlannerConfig& c)
      : config(c),
        footprint(spec.robot.footprint_radius),
        radius(spec.robot.footprint_radius + c.margin),
        door_count(spec.doors.size()),
        field(spec, std::max(1.0, spec.robot.footprint_radius + c.margin + kFieldReach)) {
    build(spec, seed);
  }
  // Another planner on the same roadmap (shared) and field (copied), with an empty cache.
  Impl(const Impl& o)
      : config(o.config),
        footprint(o.footprint),
        radius(o.radius),
        door_count(o.door_count),
        field(o.field),
        roadmap_(o.roadmap_) {}

  void build(const world::WorldSpec& spec, std::uint64_t seed);
  std::shared_ptr<ob::SpaceInformation> space(const world::WorldSpec& spec, std::uint64_t seed,
                                              const Vec2& lo, const Vec2& hi) const;
  unsigned long milestoneTarget(const Vec2& lo, const Vec2& hi) const;
  void readRoadmap(const og::PRM::Graph& graph);

  MotionPath plan(const Vec2& from, const Vec2& to, const DoorSet& open, const PlanOptions& options) const;
};

// The plane with the field's exact checks (every door open) and the seeded sampler.
std::shared_ptr<ob::SpaceInformation> MotionPlanner::Impl::space(const world::WorldSpec& spec,
                                                                 std::uint64_t seed, const Vec2& lo,
                                                                 const Vec2& hi) const {
  auto plane = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, lo.x());
  bounds.setLow(1, lo.y());
  bounds.setHigh(0, hi.x());
  bounds.setHigh(1, hi.y());
  plane->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(plane);
  const DoorSet all_open = DoorSet::allOpen(door_count);
  si->setStateValidityChecker(
      [this, all_open](const ob::State* s) { return field.pointFree(toVec(s), radius, all_open); });
  si->setMotionValidator(std::make_shared<ExactMotionValidator>(si, field, radius, all_open));
  // Seed milestones: the points queries start and end at, and each doorway's centre so that
  // every open door is crossed by the roadmap however narrow its gap.
  std::vector<Vec2> seeds;
  for (const auto& l : spec.landmarks) seeds.push_back(l.pose.position);
  for (const auto& d : spec.doors) {
    seeds.push_back(d.center);
    for (const auto& a : d.approach) seeds.push_back(a.position);
  }
  const std::uint64_t sampler_seed = seeds::roadmap(seed);
  si->setValidStateSamplerAllocator([seeds, lo, hi, sampler_seed](const ob::SpaceInformation* info) {
    return std::make_shared<SeededSampler>(info, seeds, lo, hi, sampler_seed);
  });
  si->setup();
  return si;
}

// How many milestones: the free area over the spacing squared, the free fraction estimated on
// a grid of probes.
unsigned long MotionPlanner::Impl::milestoneTarget(const Vec2& lo, const Vec2& hi) const {
  const DoorSet all_open = DoorSet::allOpen(door_count);
  int probes = 0, free_probes = 0;
  for (double x = lo.x() + 0.5 * kProbeSpacing; x < hi.x(); x += kProbeSpacing)
    for (double y = lo.y() + 0.5 * kProbeSpacing; y < hi.y(); y += kProbeSpacing) {
      ++probes;
      if (field.pointFree({x, y}, radius, all_open)) ++free_probes;
    }
  const double free_area = (hi - lo).prod() * free_probes / std::max(1, probes);
  return static_cast<unsigned long>(
      std::clamp(free_area / (config.milestone_spacing * config.milestone_spacing), kMinMilestones,
                 static_cast<double>(config.max_milestones)));
}

// The roadmap straight from PRM's graph (vertex descriptors are indices), each edge tagged
// with the doors it passes.
void MotionPlanner::Impl::readRoadmap(const og::PRM::Graph& graph) {
  const auto n = static_cast<unsigned>(boost::num_vertices(graph));
  const auto state = boost::get(og::PRM::vertex_state_t(), graph);
  auto built = std::make_shared<Roadmap>();
  Roadmap& roadmap = *built;
  roadmap.points.resize(n);
  for (unsigned i = 0; i < n; ++i) roadmap.points[i] = toVec(state[i]);
  roadmap.start.assign(n + 1, 0);
  // Room for every edge at once (an upper bound: parallel edges are dropped below), so that
  // the arrays grow without a doubling copy beside PRM's graph at the build's peak.
  std::size_t degrees = 0;
  for (unsigned i = 0; i < n; ++i) degrees += boost::out_degree(i, graph);
  roadmap.to.reserve(degrees);
  roadmap.length.reserve(degrees);
  roadmap.doors_from.reserve(degrees + 1);
  std::vector<int> near;
  std::vector<unsigned> out;
  for (unsigned i = 0; i < n; ++i) {
    out.clear();
    for (auto [it, end] = boost::adjacent_vertices(i, graph); it != end; ++it)
      out.push_back(static_cast<unsigned>(*it));
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    for (unsigned j : out) {
      const Vec2 a = roadmap.points[i], b = roadmap.points[j];
      field.doorsNear(a, b, radius, near);
      roadmap.doors_from.push_back(static_cast<int>(roadmap.doors.size()));
      roadmap.doors.insert(roadmap.doors.end(), near.begin(), near.end());
      roadmap.to.push_back(static_cast<int>(j));
      roadmap.length.push_back((b - a).norm());
    }
    roadmap.start[i + 1] = static_cast<int>(roadmap.to.size());
  }
  roadmap.doors_from.push_back(static_cast<int>(roadmap.doors.size()));
  roadmap.point_doors.resize(n);
  for (unsigned i = 0; i < n; ++i)
    field.doorsNear(roadmap.points[i], roadmap.points[i], radius, roadmap.point_doors[i]);
  roadmap.gated.resize(roadmap.to.size());
  for (std::size_t k = 0; k < roadmap.to.size(); ++k)
    roadmap.gated[k] = roadmap.doors_from[k] < roadmap.doors_from[k + 1] ||
                       !roadmap.point_doors[static_cast<std::size_t>(roadmap.to[k])].empty();
  roadmap_ = std::move(built);
}

void MotionPlanner::Impl::build(const world::WorldSpec& spec, std::uint64_t seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  // Not a structured binding: clang 14 cannot capture those in the sampler's lambda.
  const std::pair<Vec2, Vec2> box = spec.bounds();
  const Vec2 lo = box.first, hi = box.second;
  const auto si = space(spec, seed, lo, hi);
  const unsigned long target = milestoneTarget(lo, hi);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  og::PRMstar prm(si);
  prm.setProblemDefinition(pdef);
  prm.setup();
  unsigned long stalls = 0, last = 0;
  prm.growRoadmap(ob::PlannerTerminationCondition([&] {
    const unsigned long n = prm.milestoneCount();
    stalls = n == last ? stalls + 1 : 0;  // the sampler found no free point this round
    last = n;
    return n >= target || stalls > kMaxStalls;
  }));
  readRoadmap(prm.getRoadmap());
}

namespace {

// One query's view of the obstacles: the world's, with the query's doors, plus its extra
// obstacles as a field of their own, grown like the world's.
class QueryField {
 public:
  QueryField(const ObstacleField& field, const DoorSet& open, const PlanOptions& options)
      : field_(field), open_(open) {
    if (!options.extra || options.extra->points.empty()) return;
    std::vector<Core> discs;
    for (const Vec2& p : options.extra->points) {
      Core c;
      c.kind = Core::Kind::Disc;
      c.centre = p;
      c.radius = options.extra->radius;
      discs.push_back(c);
    }
    extra_ = std::make_unique<ObstacleField>(std::move(discs), field.maxRadius(), kExtraBucket);
  }
  bool hasExtra() const { return extra_ != nullptr; }
  double clearance(const Vec2& p, double cap) const {
    double c = field_.clearance(p, open_, cap);
    if (extra_) c = std::min(c, extra_->clearance(p, none_, cap));
    return c;
  }
  double extraClearance(const Vec2& p, double cap) const { return extra_->clearance(p, none_, cap); }
  bool free(const Vec2& a, const Vec2& b, double r) const {
    return field_.segmentFree(a, b, r, open_) && (!extra_ || extra_->segmentFree(a, b, r, none_));
  }
  bool extraFree(const Vec2& a, const Vec2& b, double r) const {
    return !extra_ || extra_->segmentFree(a, b, r, none_);
  }
  std::pair<double, double> closestApproach(const Vec2& a, const Vec2& b, double cap) const {
    auto best = field_.closestApproach(a, b, open_, cap);
    if (extra_) {
      const auto e = extra_->closestApproach(a, b, none_, cap);
      if (e.first < best.first) best = e;
    }
    return best;
  }
  Vec2 pushOut(const Vec2& p, double r) const {
    const Vec2 q = field_.pushOut(p, r, open_);
    return extra_ ? extra_->pushOut(q, r, none_) : q;
  }

 private:
  const ObstacleField& field_;
  const DoorSet& open_;
  std::unique_ptr<ObstacleField> extra_;
  const DoorSet none_;
};

// The A* search over the milestones: costs and parents, with node n standing for the goal.
struct Search {
  std::vector<double> g;
  std::vector<int> parent;  // -1 none, -2 joined to the start
};

// The milestones visible from a query point, nearest first: (milestone, distance).
std::vector<std::pair<int, double>> joinMilestones(const Roadmap& roadmap, const QueryField& q,
                                                   const DoorSet& open, const Vec2& p, double r,
                                                   double radius, int candidates) {
  std::vector<std::pair<int, double>> joined;
  const int n = static_cast<int>(roadmap.points.size());
  std::vector<std::pair<double, int>> by_distance(n);
  for (int i = 0; i < n; ++i) by_distance[i] = {(roadmap.points[i] - p).squaredNorm(), i};
  // Only the nearest few are ever looked at: order those, and the rest only if reached.
  std::size_t sorted = std::min<std::size_t>(by_distance.size(), kSortedCandidatesFactor * candidates);
  std::partial_sort(by_distance.begin(), by_distance.begin() + sorted, by_distance.end());
  int tried = 0;
  for (std::size_t k = 0; k < by_distance.size(); ++k) {
    if (k == sorted) {
      std::sort(by_distance.begin() + sorted, by_distance.end());
      sorted = by_distance.size();
    }
    const auto [d2, i] = by_distance[k];
    if (!doorsOpen(roadmap.point_doors[i], open)) continue;
    if (q.hasExtra() && q.extraClearance(roadmap.points[i], radius) < radius) continue;
    if (q.free(p, roadmap.points[i], r)) joined.emplace_back(i, std::sqrt(d2));
    if (++tried >= candidates && !joined.empty()) break;
    if (tried >= kTriedCandidatesFactor * candidates) break;
  }
  return joined;
}

// A* from the start's links to the goal over the milestones; node n is the goal itself.
Search astar(const Roadmap& roadmap, const QueryField& q, const DoorSet& open, double radius,
             const std::vector<std::pair<int, double>>& from_links,
             const std::vector<std::pair<int, double>>& to_links, const Vec2& to) {
  const int n = static_cast<int>(roadmap.points.size());
  Search s{std::vector<double>(n + 1, kInf), std::vector<int>(n + 1, -1)};
  std::vector<double> to_goal(n, kInf);
  for (const auto& [i, d] : to_links) to_goal[i] = d;
  OpenList open_list(n + 1);
  for (const auto& [i, d] : from_links) {
    s.g[i] = d;
    s.parent[i] = -2;  // joined to the start
    open_list.push(d + (roadmap.points[i] - to).norm(), i);
  }
  std::vector<char> closed(n + 1, 0);
  while (!open_list.empty()) {
    const int u = open_list.pop().second;
    closed[u] = 1;
    if (u == n) break;
    if (std::isfinite(to_goal[u]) && s.g[u] + to_goal[u] < s.g[n]) {
      s.g[n] = s.g[u] + to_goal[u];
      s.parent[n] = u;
      open_list.push(s.g[n], n);
    }
    for (int k = roadmap.start[u]; k < roadmap.start[u + 1]; ++k) {
      const int v = roadmap.to[k];
      const double ng = s.g[u] + roadmap.length[k];
      // Both tests at once (no short cut): one branch, and one that is seldom taken.
      if (closed[v] | (ng >= s.g[v])) continue;
      if (roadmap.gated[k] && !edgeDoorsOpen(roadmap, k, open)) continue;
      if (!q.extraFree(roadmap.points[u], roadmap.points[v], radius)) continue;
      s.g[v] = ng;
      s.parent[v] = u;
      open_list.push(ng + (roadmap.points[v] - to).norm(), v);
    }
  }
  return s;
}

}  // namespace

MotionPath MotionPlanner::Impl::plan(const Vec2& from, const Vec2& to, const DoorSet& open,
                                     const PlanOptions& options) const {
  TMPRL_CHECK(open.size() == door_count, "a DoorSet of " + std::to_string(open.size()) +
                                             " doors for a world of " + std::to_string(door_count));
  MotionPath out;
  const Roadmap& roadmap = *roadmap_;
  const QueryField q(field, open, options);
  // The start and goal may stand within the margin; segments touching them keep only the
  // clearance they have.
  const double start_clear = q.clearance(from, radius), goal_clear = q.clearance(to, radius);
  if (start_clear < footprint) {
    out.status = PathStatus::InvalidStart;
    return out;
  }
  if (goal_clear < footprint) {
    out.status = PathStatus::InvalidGoal;
    return out;
  }
  const double r_start = std::min(radius, start_clear), r_goal = std::min(radius, goal_clear);

  auto finish = [&](std::vector<Vec2> pts, std::vector<double> radii, PathStatus status) {
    PathTightener tightener(
        [&](const Vec2& a, const Vec2& b, double r) { return q.free(a, b, r); },
        [&](const Vec2& a, const Vec2& b, double cap) { return q.closestApproach(a, b, cap); },
        [&](const Vec2& p, double r) { return q.pushOut(p, r); },
        options.refine_tolerance > 0.0 ? options.refine_tolerance : config.refine_tolerance);
    tightener.tighten(pts, radii);
    out.points = std::move(pts);
    out.length = pathLength(out.points);
    out.status = status;
    return out;
  };
  if (q.free(from, to, std::min(r_start, r_goal)))
    return finish({from, to}, {r_start, r_goal}, PathStatus::Exact);

  const auto from_links = joinMilestones(roadmap, q, open, from, r_start, radius, config.connect_candidates);
  const auto to_links = joinMilestones(roadmap, q, open, to, r_goal, radius, config.connect_candidates);
  const Search search = astar(roadmap, q, open, radius, from_links, to_links, to);
  const int n = static_cast<int>(roadmap.points.size());

  // The path back from `last_milestone` (or the goal) to the start, with each point's radius.
  auto chain = [&](int last_milestone, const Vec2& end, double r_end) {
    std::vector<Vec2> pts{end};
    std::vector<double> radii{r_end};
    for (int v = last_milestone; v >= 0; v = search.parent[v]) {
      pts.push_back(roadmap.points[v]);
      radii.push_back(radius);
    }
    pts.push_back(from);
    radii.push_back(r_start);
    std::reverse(pts.begin(), pts.end());
    std::reverse(radii.begin(), radii.end());
    return std::make_pair(pts, radii);
  };
  if (std::isfinite(search.g[n])) {
    auto [pts, radii] = chain(search.parent[n], to, r_goal);
    return finish(std::move(pts), std::move(radii), PathStatus::Exact);
  }
  out.status = PathStatus::NoPath;
  if (!options.allow_approximate) return out;
  // The reached milestone nearest the goal.
  int best = -1;
  double best_d = kInf;
  for (int i = 0; i < n; ++i)
    if (std::isfinite(search.g[i]) && (roadmap.points[i] - to).norm() < best_d) {
      best_d = (roadmap.points[i] - to).norm();
      best = i;
    }
  if (best < 0) return out;
  auto [pts, radii] = chain(search.parent[best], roadmap.points[best], radius);
  return finish(std::move(pts), std::move(radii), PathStatus::Approximate);
}

MotionPlanner::MotionPlanner(const world::WorldSpec& spec, std::uint64_t seed, MotionPlannerConfig config)
    : impl_(std::make_unique<Impl>(spec, seed, config)) {}
MotionPlanner::MotionPlanner(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MotionPlanner::~MotionPlanner() = default;

std::unique_ptr<MotionPlanner> MotionPlanner::share() const {
  return std::unique_ptr<MotionPlanner>(new MotionPlanner(std::make_unique<Impl>(*impl_)));
}

MotionPath MotionPlanner::plan(const Vec2& from, const Vec2& to, const DoorSet& open,
                               const PlanOptions& options) {
  const bool cacheable =
      impl_->config.cache && options.use_cache && !options.extra && !options.allow_approximate;
  if (!cacheable) return impl_->plan(from, to, open, options);
  // Exact keys: a rounded key would hand a query the path of a nearby earlier one, and make
  // results depend on the order of queries.
  auto q = [](double v) {
    std::int64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    return bits;
  };
  const CacheKey key{q(from.x()), q(from.y()), q(to.x()), q(to.y()), open};
  if (auto it = impl_->cache.find(key); it != impl_->cache.end()) return it->second;
  MotionPath p = impl_->plan(from, to, open, options);
  impl_->cache.emplace(key, p);
  return p;
}

double MotionPlanner::cost(const Vec2& from, const Vec2& to, const DoorSet& open) {
  const MotionPath p = plan(from, to, open);
  return p.ok() ? p.length : kInf;
}

double MotionPlanner::radius() const {
  return impl_->radius;
}
double MotionPlanner::footprintRadius() const {
  return impl_->footprint;
}
const ObstacleField& MotionPlanner::field() const {
  return impl_->field;
}
std::size_t MotionPlanner::milestones() const {
  return impl_->roadmap_->points.size();
}
std::size_t MotionPlanner::roadmapEdges() const {
  return impl_->roadmap_->to.size() / 2;
}
std::size_t MotionPlanner::cacheSize() const {
  return impl_->cache.size();
}
void MotionPlanner::clearCache() {
  impl_->cache.clear();
}

}  // namespace tmprl::planning
