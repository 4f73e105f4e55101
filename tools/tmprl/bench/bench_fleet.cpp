// bench fleet: a fleet driving among people. Three robots (worlds/office-fleet.yaml) drive back
// and forth between their starts and goals of their own through office-day's building in its
// 10:52 class break, every door held open, with their lidars, their Navigators and the right of
// way (docs/fleet.md); 300 simulated seconds times --scale. The real-time factor of the whole,
// the same per robot (robot-seconds simulated per wall second), and against one robot making the
// first robot's drives in the same building and moment (office-day itself), in this run. Wall-clock
// time is read here only, never in the simulation.
#include <algorithm>
#include <map>
#include <stdexcept>

#include "bench/bench.hpp"
#include "tmprl/planning/fleet_navigator.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::cli {
namespace {

constexpr double kClassBreak = 10.0 * 3600 + 52.0 * 60;  // 10:52, two minutes into the break
constexpr double kDriveSeconds = 300.0;

struct FleetFigures {
  double sim_s = 0.0, wall_s = 0.0;
  int goals = 0, reached = 0, gave_way = 0, most_people = 0;
  double giving_way_s = 0.0;
  std::map<std::string, int> outcomes;
  int touches = 0, moving_touches = 0;
  sim::PersonContacts person_contacts;
};

// Robot r's goals: its start and the landmark or door approach named for it, in turn.
world::Pose2 goalOf(const world::WorldSpec& spec, int robot, int leg) {
  static const char* far_ends[] = {"door_top", "door_bottom", "kitchen"};
  if (leg % 2 == 1) return spec.robotStart(robot);
  const std::string name = far_ends[robot % 3];
  if (const int d = spec.doorIndex(name); d >= 0) return spec.doors[d].approach[0];
  if (const int l = spec.landmarkIndex(name); l >= 0) return spec.landmarks[l].pose;
  return spec.robotStart(robot);
}

FleetFigures drive(const world::WorldSpec& spec, planning::MotionPlanner& planner, double budget,
                   std::uint64_t seed) {
  sim::WorldConfig cfg;
  cfg.time_of_day = kClassBreak;
  sim::World world(spec, seed, cfg);
  for (int d = 0; d < static_cast<int>(spec.doors.size()); ++d) world.propOpen(d);
  planning::FleetNavigator fleet(world, planner);
  std::vector<int> legs(world.robotCount(), 0);
  FleetFigures f;
  const auto t0 = BenchClock::now();
  for (int r = 0; r < world.robotCount(); ++r)
    fleet.start(r, {goalOf(spec, r, legs[r]++), false, std::nullopt});
  while (world.time() < budget) {
    for (auto& [robot, result] : fleet.step()) {
      ++f.goals;
      f.reached += result.outcome == planning::NavOutcome::Reached;
      ++f.outcomes[planning::toString(result.outcome)];
      f.gave_way += result.gave_way;
      f.giving_way_s += result.giving_way_time;
      fleet.start(robot, {goalOf(spec, robot, legs[robot]++), false, std::nullopt});
    }
    f.most_people = std::max(f.most_people, world.peoplePresent());
  }
  f.wall_s = msSince(t0) / 1e3;
  f.sim_s = world.time();
  for (const auto& t : world.robotTouches()) {
    ++f.touches;
    f.moving_touches += t.a_moving || t.b_moving ? 1 : 0;
  }
  f.person_contacts = world.personContacts();
  return f;
}

nlohmann::json figuresOf(const FleetFigures& f, int robots) {
  return {{"robots", robots},
          {"sim_s", f.sim_s},
          {"wall_s", f.wall_s},
          {"goals", f.goals},
          {"reached", f.reached},
          {"outcomes", f.outcomes},
          {"gave_way", f.gave_way},
          {"giving_way_s", f.giving_way_s},
          {"people", f.most_people},
          {"robot_touches", f.touches},
          {"robot_touches_by_a_moving_robot", f.moving_touches},
          {"person_contacts", f.person_contacts.total()},
          {"person_contacts_robot_moving", f.person_contacts.robot_moving}};
}

}  // namespace

nlohmann::json benchFleet(const BenchOptions& options) {
  const world::WorldSpec spec =
      world::loadWorld(world::resolveWorldPath(options.world.empty() ? "office-fleet" : options.world));
  if (spec.robotCount() < 2) throw std::runtime_error("bench fleet: world '" + spec.name + "' has one robot");
  // The same building with robot 0 alone: the baseline, driving robot 0's goals.
  world::WorldSpec alone = spec;
  alone.robots.clear();
  planning::MotionPlanner planner(spec, options.seed);
  const double budget = kDriveSeconds * options.scale;
  // Interleaved, three of each (the same seed: the same work); the rtfs are medians.
  std::vector<double> fleet_rtfs, alone_rtfs;
  FleetFigures fleet, single;
  for (int run = 0; run < 3; ++run) {
    fleet = drive(spec, planner, budget, options.seed);
    fleet_rtfs.push_back(fleet.sim_s / std::max(fleet.wall_s, 1e-9));
    single = drive(alone, planner, budget, options.seed);
    alone_rtfs.push_back(single.sim_s / std::max(single.wall_s, 1e-9));
  }
  const int n = spec.robotCount();
  const double rtf = median(fleet_rtfs), rtf_alone = median(alone_rtfs);
  nlohmann::json f;
  f["world"] = spec.name;
  f["time_of_day"] = world::formatTimeOfDay(kClassBreak);
  f["rtf"] = rtf;
  f["rtf_runs"] = fleet_rtfs;
  f["rtf_per_robot"] = rtf * n;  // robot-seconds simulated per wall second
  f["rtf_one_robot"] = rtf_alone;
  f["rtf_one_robot_runs"] = alone_rtfs;
  f["per_robot_over_one_robot"] = rtf * n / std::max(rtf_alone, 1e-9);
  f["rtf_target"] = 600.0;
  f["rtf_vs_target"] = rtf / 600.0;
  f["fleet"] = figuresOf(fleet, n);
  f["one_robot"] = figuresOf(single, 1);
  return f;
}

}  // namespace tmprl::cli
