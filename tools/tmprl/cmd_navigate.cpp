// tmprl navigate WORLD --from PLACE --to PLACE --seed N [--at HH:MM]: one navigation goal,
// headless. Prints the outcome, the simulated time, the path length, the distance driven and
// touches with people (or JSON). Exit code 0 when the goal is reached, 3 for any other outcome,
// 2 for bad input.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "tmprl/learning/recording.hpp"
#include "tmprl/planning/navigator.hpp"
#include "tmprl/render/renderer.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::cli {
namespace {

struct NavigateArgs {
  std::string world;
  std::string from, to;
  std::uint64_t seed = 1;
  std::string doors = "open";
  bool json = false;
  std::string trajectory;
  std::string scans;
  double scan_period = 1.0;
  std::string at = "09:00";
  std::string people;
  std::string record;
};

// People files (world/trajectory.hpp): every walker present at each control tick.
void writePeople(std::ofstream& out, const sim::World& w, double t) {
  world::PeopleRecord now;
  w.recordPeople(t, now);
  for (const auto& p : now) out << world::peopleCsvLine(p) << '\n';
}

// A place: a landmark, or DOOR@REGION for a door's approach pose on that side.
world::Pose2 place(const world::WorldSpec& w, const std::string& name) {
  std::string error;
  if (const auto pose = w.placePose(name, &error)) return *pose;
  throw ExitError(2, error);
}

void run(const NavigateArgs& a) {
  const world::WorldSpec spec = world::loadWorld(world::resolveWorldPath(a.world));
  const world::Pose2 from = a.from.empty() ? spec.start : place(spec, a.from);
  const world::Pose2 to = place(spec, a.to);

  const auto start_of_day = world::parseTimeOfDay(a.at);
  if (!start_of_day) throw ExitError(2, "--at takes a time of day HH:MM or HH:MM:SS, not '" + a.at + "'");
  sim::WorldConfig world_config;
  world_config.start_of_day = *start_of_day;
  sim::World world(spec, a.seed, world_config);
  world.teleportRobot(from);
  planning::MotionPlanner planner(spec, a.seed);
  planning::NavigatorConfig config;
  config.record_trajectory = !a.trajectory.empty();
  std::ofstream scans;
  double last_scan = -1e9;
  if (!a.trajectory.empty()) ensureParentFolder(a.trajectory);
  std::ofstream people;
  if (!a.people.empty()) {
    ensureParentFolder(a.people);
    people.open(a.people);
    if (!people) throw ExitError(1, "cannot write " + a.people);
    people << world::peopleCsvHeader() << '\n';
  }
  if (!a.scans.empty()) {
    ensureParentFolder(a.scans);
    scans.open(a.scans);
    if (!scans) throw ExitError(1, "cannot write " + a.scans);
    scans << world::scanCsvHeader() << '\n';
    // Every scan_period seconds of simulated time, the latest scan, at the controller's ticks.
    // Times are from the start of the goal, as in the trajectory file.
  }
  learning::Recorder recording;
  const std::string action = "navigate to " + a.to;
  if (scans.is_open() || people.is_open() || !a.record.empty())
    config.on_tick = [&](sim::World& w, double elapsed) {
      recording.tick(w, action);
      if (people.is_open()) writePeople(people, w, elapsed);
      if (!scans.is_open()) return;
      world::LidarScan s = w.scan();
      s.time -= w.time() - elapsed;
      if (w.scan().ranges.empty() || s.time < last_scan + a.scan_period - 1e-9) return;
      last_scan = s.time;
      scans << world::scanCsvLine(s) << '\n';
    };
  planning::Navigator navigator(world, planner, config);
  planning::NavGoal goal;
  goal.pose = to;
  if (a.doors == "open")
    goal.open = planning::DoorSet::allOpen(spec.doors.size());
  else if (a.doors == "closed")
    goal.open = planning::DoorSet::allClosed(spec.doors.size());
  // "open" also opens them in the world, waiting for the last; "assume-open" plans through
  // doors that stay shut.
  if (a.doors == "assume-open") goal.open = planning::DoorSet::allOpen(spec.doors.size());
  if (a.doors == "open") world.stepFor(world.requestAllOpen() - world.time() + world.dt());
  const double t_start = world.time();
  const std::string time_of_day = world::formatTimeOfDay(world.timeOfDay());
  if (!a.record.empty()) {
    recording.begin(world, spec.name + ": " + action);
    recording.tick(world, action);
  }
  const planning::NavResult r = navigator.navigate(goal);
  if (recording.active()) {
    recording.end(world, toString(r.outcome));
    recording.path(t_start, r.path);  // the first plan, made at the start
    recording.write(a.record);
  }

  if (!a.trajectory.empty()) world::writeTrajectoryCsv(a.trajectory, r.trajectory);
  const std::string blocked = r.blocked_door >= 0 ? spec.doors[r.blocked_door].name : "";
  if (a.json) {
    nlohmann::json j = {
        {"world", spec.name},
        {"from", a.from.empty() ? "start" : a.from},
        {"to", a.to},
        {"seed", a.seed},
        {"outcome", toString(r.outcome)},
        {"plan_status", planning::toString(r.plan_status)},
        {"sim_time_s", r.sim_time},
        {"start_time_s", t_start},
        {"time_of_day", time_of_day},
        {"person_contacts",
         {{"total", r.person_contacts.total()},
          {"robot_moving", r.person_contacts.robot_moving},
          {"robot_stopped", r.person_contacts.robot_stopped}}},
        {"path_length_m", r.path_length},
        {"distance_driven_m", r.distance_driven},
        {"replans", r.replans},
        {"blocked_door", blocked},
        {"contact_time_s", r.contact_time},
        {"final_pose", {r.final_pose.position.x(), r.final_pose.position.y(), r.final_pose.yaw}}};
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << fmt::format("outcome: {}\n", toString(r.outcome));
    if (!blocked.empty()) std::cout << fmt::format("blocked by: {}\n", blocked);
    std::cout << fmt::format(
        "time of day: {}\nsim time: {:.2f} s\npath length: {:.3f} m\ndistance driven: {:.3f} m\nreplans: {}\n"
        "contact: {:.2f} s\n",
        time_of_day, r.sim_time, r.path_length, r.distance_driven, r.replans, r.contact_time);
    if (spec.hasPeople())
      std::cout << fmt::format("person contacts: {} (robot moving {}, robot stopped {})\n",
                               r.person_contacts.total(), r.person_contacts.robot_moving,
                               r.person_contacts.robot_stopped);
  }
  if (r.outcome != planning::NavOutcome::Reached) throw ExitError(3, "");  // ran, did not reach the goal
}

}  // namespace

void addNavigateCommand(CLI::App& app) {
  auto args = std::make_shared<NavigateArgs>();
  auto* cmd = app.add_subcommand("navigate", "Drive one navigation goal through the physics, headless");
  cmd->add_option("world", args->world, "World name or file")->required();
  cmd->add_option("--from", args->from, "Start landmark, or DOOR@REGION (default: the world's start)");
  cmd->add_option("--to", args->to, "Goal landmark, or DOOR@REGION for a door's approach pose")->required();
  cmd->add_option("--seed", args->seed, "Seed of the run");
  cmd->add_option("--doors", args->doors,
                  "open: open every door first; closed: plan around closed doors; assume-open: plan "
                  "through doors that stay closed")
      ->check(CLI::IsMember({"open", "closed", "assume-open"}));
  cmd->add_flag("--json", args->json, "Print the result as JSON");
  cmd->add_option("--trajectory", args->trajectory, "Write the trajectory (t,x,y,yaw) to this CSV file");
  cmd->add_option("--scans", args->scans, "Write lidar scans to this CSV file (see --scan-period)");
  cmd->add_option("--scan-period", args->scan_period, "Simulated seconds between recorded scans")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--at", args->at, "Time of day the simulation starts, HH:MM[:SS] (default 09:00)");
  cmd->add_option("--record", args->record,
                  "Record the drive for `tmprl replay` (poses, scans, doors, the path; docs/rendering.md)");
  cmd->add_option("--people", args->people,
                  "Write the people's positions (t,name,x,y,radius) at every control step");
  cmd->callback([args] { run(*args); });
}

}  // namespace tmprl::cli
