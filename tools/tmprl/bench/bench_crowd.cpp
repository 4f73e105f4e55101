// bench crowd: driving through a crowd. 600 simulated seconds (times --scale) of navigations
// back and forth along office-day's north corridor in its 10:50 class break, with its walkers;
// the real-time factor of the whole (physics, lidar, people, Navigator), the people present, the
// cost of the people per physics step (the same steps with the robot parked, with and without
// the walkers, in this run), and the touches between the robot and people. Wall-clock time is
// read here only, never in the simulation.
#include <algorithm>
#include <map>
#include <stdexcept>

#include "bench/bench.hpp"
#include "tmprl/planning/navigator.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::cli {
namespace {

constexpr double kClassBreak = 10.0 * 3600 + 52.0 * 60;  // 10:52, two minutes into the break
constexpr double kDriveSeconds = 600.0;
constexpr int kParkedSteps = 3000;  // per run of the per-step comparison

struct DriveFigures {
  double sim_s = 0.0, wall_s = 0.0;
  int goals = 0, reached = 0, most_present = 0, replans = 0;
  std::map<std::string, int> outcomes;
  sim::PersonContacts contacts;
};

// Navigations back and forth between west and east until `budget` simulated seconds have passed.
DriveFigures driveThrough(const world::WorldSpec& spec, planning::MotionPlanner& planner,
                          const world::Pose2& west, const world::Pose2& east, double budget,
                          std::uint64_t seed) {
  sim::WorldConfig cfg;
  cfg.time_of_day = kClassBreak;
  sim::World world(spec, seed, cfg);
  world.teleportRobot(west);
  planning::Navigator navigator(world, planner);
  DriveFigures f;
  const auto t0 = BenchClock::now();
  while (world.time() < budget) {
    planning::NavGoal goal;
    goal.pose = f.goals % 2 == 0 ? east : west;
    const planning::NavResult r = navigator.navigate(goal);
    ++f.goals;
    f.reached += r.outcome == planning::NavOutcome::Reached;
    ++f.outcomes[planning::toString(r.outcome)];
    f.replans += r.replans;
    f.most_present = std::max(f.most_present, world.peoplePresent());
  }
  f.wall_s = msSince(t0) / 1e3;
  f.sim_s = world.time();
  f.contacts = world.personContacts();
  return f;
}

// Microseconds per physics step with the robot parked.
double parkedStepUs(const world::WorldSpec& spec, std::uint64_t seed, int steps) {
  sim::WorldConfig cfg;
  cfg.time_of_day = kClassBreak;
  sim::World world(spec, seed, cfg);
  world.step();  // people take their places
  const auto t0 = BenchClock::now();
  for (int i = 0; i < steps; ++i) world.step();
  return 1e3 * msSince(t0) / steps;
}

}  // namespace

nlohmann::json benchCrowd(const BenchOptions& options) {
  const world::WorldSpec spec =
      world::loadWorld(world::resolveWorldPath(options.world.empty() ? "office-day" : options.world));
  if (!spec.hasPeople()) throw std::runtime_error("bench crowd: world '" + spec.name + "' has no people");
  const int a = spec.landmarkIndex("start_area"), top = spec.doorIndex("door_top");
  const world::Pose2 west = a >= 0 ? spec.landmarks[a].pose : spec.start;
  const world::Pose2 east = top >= 0 ? spec.doors[top].approach[0] : spec.start;

  planning::MotionPlanner planner(spec, options.seed);
  // The same drive three times (the same seed: the same work); the rtf is the median.
  std::vector<double> rtfs;
  DriveFigures d;
  for (int run = 0; run < 3; ++run) {
    d = driveThrough(spec, planner, west, east, kDriveSeconds * options.scale, options.seed);
    rtfs.push_back(d.sim_s / std::max(d.wall_s, 1e-9));
  }

  // The people's cost per physics step: the same world parked, with and without its walkers.
  world::WorldSpec empty = spec;
  empty.people.clear();
  empty.crowds.clear();
  const int steps = std::max(100, static_cast<int>(kParkedSteps * options.scale));
  const double with_us = parkedStepUs(spec, options.seed, steps),
               without_us = parkedStepUs(empty, options.seed, steps);

  nlohmann::json f;
  f["world"] = spec.name;
  f["time_of_day"] = world::formatTimeOfDay(kClassBreak);
  f["sim_s"] = d.sim_s;
  f["wall_s"] = d.wall_s;
  f["rtf"] = median(rtfs);
  f["rtf_runs"] = rtfs;
  f["people"] = d.most_present;
  f["goals"] = d.goals;
  f["reached"] = d.reached;
  f["outcomes"] = d.outcomes;
  f["replans"] = d.replans;
  f["person_contacts"] = d.contacts.total();
  f["person_contacts_robot_moving"] = d.contacts.robot_moving;
  f["person_contacts_robot_stopped"] = d.contacts.robot_stopped;
  f["step_us_with_people"] = with_us;
  f["step_us_without_people"] = without_us;
  f["person_step_us"] = std::max(0.0, with_us - without_us);
  f["targets"] = {{"rtf", 1500.0}, {"people", 30}};
  return f;
}

}  // namespace tmprl::cli
