// Fleet deployments (docs/fleet.md, "Fleet deployments"): each task goes to the robot free first;
// a shared learner is one set of values for every robot; a fleet of one is the deployment of one
// robot; doors found opened for another robot and no touch by a moving robot; the same files on
// one or two threads, after a kill and a resume, and from merged shards; the config's errors.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "fleet_days.hpp"
#include "fleet_summary.hpp"
#include "learning/helpers.hpp"
#include "tmprl/learning/experiment.hpp"
#include "tmprl/learning/merge.hpp"
#include "tmprl/learning/recording.hpp"
#include "tmprl/planning/motion_planner.hpp"
#include "tmprl/planning/task_planner.hpp"
#include "tmprl/seeds.hpp"
#include "tmprl/world/trajectory.hpp"
#include "tmprl/world/world_loader.hpp"

using namespace tmprl;
using namespace tmprl::learning;
using namespace tmprl::test;
namespace fs = std::filesystem;

namespace {

// The slow-door world with two robots, one at each end of the corridor.
fs::path fleetWorld() {
  static const fs::path file = [] {
    const fs::path dir = scratch("fleet-world");
    const fs::path f = dir / "slow_door_fleet.yaml";
    std::ofstream(f) << "extends: " << TMPRL_SOURCE_DATA_DIR << "/worlds/slow_door.yaml\n"
                     << "name: slow_door_fleet\nrobots:\n  - {name: ann, start: {landmark: west_end}}\n"
                     << "  - {name: bob, start: {landmark: east_end}}\n";
    return f;
  }();
  return file;
}

// Ten minutes of two robots on one stream of two tasks, 30 s between a robot's tasks.
std::string fleetText(const std::string& fleet = "  robots: 2\n  fleet_learning: [independent, shared]\n",
                      const std::string& world = fleetWorld().string()) {
  return "world: " + world + "\nagents: [tmp-rl]\nruns: 2\nseed: 3\ndeployment:\n" + fleet +
         "  closes_after: 5\n  days: 1\n  day: {from: \"08:00\", to: \"08:10\"}\n  gap: 30\n"
         "  tasks:\n    - {name: into_room_b, from: west_end, to: room_b, weight: 4}\n"
         "    - {name: back, from: desk_b, to: corridor}\n";
}

std::vector<FleetEpisodeRow> readFleet(const fs::path& dir) {
  std::ifstream in(dir / "fleet.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, fleetCsvHeader());
  std::vector<FleetEpisodeRow> rows;
  while (std::getline(in, line))
    if (!line.empty()) rows.push_back(parseFleetCsv(line));
  return rows;
}

// The fleet's files of one run of the fleet config, once.
const fs::path& fleetRun() {
  static const fs::path out = [] {
    const fs::path o = scratch("fleet-run");
    runExperiment(parseExperimentConfig(fleetText(), "fleet.yaml"), quiet(o));
    return o;
  }();
  return out;
}

}  // namespace

TEST(FleetDeployment, TheConfigNamesEachWayOfLearningAndChecksTheFleet) {
  const auto c = parseExperimentConfig(fleetText(), "fleet.yaml");
  EXPECT_EQ(c.deployment.robots, 2);
  ASSERT_EQ(c.agents.size(), 2u);
  EXPECT_EQ(c.agentName(0), "tmp-rl");
  EXPECT_EQ(c.agentName(1), "tmp-rl-shared");
  EXPECT_EQ(experimentWorld(c).robotCount(), 2);
  EXPECT_EQ(experimentWorld(c).doors.front().swing.closes_after, 5.0);
  // A fleet of one is a world of one robot: its fleet is dropped.
  const auto one = parseExperimentConfig(fleetText(""), "one.yaml");
  EXPECT_EQ(experimentWorld(one).robotCount(), 1);
  EXPECT_TRUE(experimentWorld(one).robots.empty());
  const auto expectError = expectConfigError;
  expectError(fleetText("  robots: 3\n"),
              "bad.yaml:6:11: error: robots is 3, but world 'slow_door_fleet' has 2 robots");
  expectError(fleetText("  robots: 0\n"), "bad.yaml:6:11: error: robots must be at least 1");
  expectError(fleetText("  robots: 2\n  fleet_learning: together\n"),
              "bad.yaml:7:19: error: fleet_learning must be 'independent', 'shared' or a list of them");
  expectError(fleetText("  robots: 2\n  fleet_learning: [shared, shared]\n"), "once each");
  expectError(fleetText("  fleet_learning: shared\n"), "shared learning needs a fleet");
}

TEST(FleetDeployment, EachTaskGoesToTheRobotFreeFirst) {
  const fs::path& out = fleetRun();
  const auto episodes = readEpisodes(out);
  const auto fleet = readFleet(out);
  ASSERT_EQ(fleet.size(), episodes.size());
  ASSERT_GT(episodes.size(), 12u);
  std::map<std::tuple<std::string, int, int>, const EpisodeRow*> row;
  for (const auto& e : episodes) row[{e.agent, e.run, e.episode}] = &e;
  std::map<std::pair<std::string, int>, std::vector<const FleetEpisodeRow*>> jobs;
  for (const auto& f : fleet) jobs[{f.agent, f.run}].push_back(&f);
  std::set<std::string> robots;
  for (auto& [job, rows] : jobs) {
    std::sort(rows.begin(), rows.end(), [](auto* a, auto* b) { return a->episode < b->episode; });
    // When each robot is next free, from its own episodes: the day's start, then an episode's
    // start plus its time plus the gap; and when it ends the episode in progress.
    std::map<std::string, double> free_from, busy_until;
    for (const FleetEpisodeRow* f : rows) {
      const EpisodeRow& e = *row.at({f->agent, f->run, f->episode});
      robots.insert(f->robot);
      const double expected = free_from.count(f->robot) ? free_from[f->robot] : 8 * 3600.0;
      EXPECT_NEAR(f->free_from, expected, 0.02) << f->robot << " episode " << f->episode;
      EXPECT_GE(f->taken, f->free_from - 0.02) << "a robot took a task before it was free";
      EXPECT_LE(f->taken - f->free_from, 0.02) << "a free robot waited for its task: episode " << f->episode;
      for (const auto& [other, until] : busy_until) {
        if (other == f->robot || until > f->taken + 0.02) continue;  // busy: not free
        EXPECT_GE(free_from[other], f->free_from - 1e-6)
            << other << " was free first, yet episode " << f->episode << " went to " << f->robot;
      }
      free_from[f->robot] = f->taken + e.sim_time + 30.0;
      busy_until[f->robot] = f->taken + e.sim_time;
    }
  }
  EXPECT_EQ(robots, (std::set<std::string>{"ann", "bob"})) << "both robots work";
}

TEST(FleetDeployment, DoorsOpenedForAnotherRobotAndNoTouchByAMovingRobot) {
  const auto fleet = readFleet(fleetRun());
  int synergies = 0, driven = 0, waited = 0;
  double held = 0.0;
  std::set<int> learners_shared, learners_independent;
  for (const auto& f : fleet) {
    synergies += f.synergies;
    driven += f.touches_driven;
    waited += f.start_wait > 0.0;
    held += f.held;
    EXPECT_NEAR(f.conflict(), f.start_wait + f.held + f.giving_way, 1e-9);
    (f.agent == "tmp-rl-shared" ? learners_shared : learners_independent).insert(f.learner);
  }
  EXPECT_GT(synergies, 0) << "no robot ever found a door opened for another";
  EXPECT_EQ(driven, 0);
  EXPECT_GT(waited, 0) << "no robot waited for the start landmark to clear of another";
  EXPECT_GT(held, 0.0) << "no drive was ever held up near another robot";
  const auto episodes = readEpisodes(fleetRun());
  const auto reached =
      std::count_if(episodes.begin(), episodes.end(), [](const EpisodeRow& e) { return e.success; });
  EXPECT_GE(reached, 0.85 * static_cast<double>(episodes.size())) << "robots in each other's way";
  EXPECT_EQ(learners_shared, (std::set<int>{0}));
  EXPECT_EQ(learners_independent, (std::set<int>{0, 1}));
  // Every drive has its navigation and social-navigation metrics (docs/metrics.md), as one
  // robot's drives do.
  int drives = 0;
  for (const auto& a : readActionRows(fleetRun() / "actions.csv")) {
    if (a.action.rfind("open_door", 0) == 0) continue;
    ++drives;
    ASSERT_TRUE(a.metrics.has_value()) << a.agent << " episode " << a.episode << " " << a.action;
    EXPECT_GE(a.metrics->spl, 0.0);
  }
  EXPECT_GT(drives, 0);
  const std::string summary = readFile(fleetRun() / "summary.json");
  for (const char* key :
       {"\"fleet\"", "\"makespan_s\"", "\"conflict_s\"", "\"synergies\"", "\"touches_driven_total\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key;
}

TEST(FleetDeployment, RecordingsFollowTheRobotThatDidTheTask) {
  const fs::path& out = fleetRun();
  std::map<std::tuple<std::string, int, int>, std::string> robot_of;
  for (const auto& f : readFleet(out)) robot_of[{f.agent, f.run, f.episode}] = f.robot;
  const auto episodes = readEpisodes(out);
  int recordings = 0;
  for (const auto& e : episodes) {
    const fs::path file = recordingFile(parseExperimentConfig(fleetText(), "fleet.yaml"), out.string(),
                                        e.agent, e.run, e.episode);
    if (!fs::exists(file)) continue;
    EXPECT_EQ(e.run, 0) << "with record: drawn only run 0's are kept";
    const Recording r = readRecording(file);
    const std::string robot = robot_of.at({e.agent, e.run, e.episode});
    ASSERT_EQ(r.header.fleet.size(), 2u);
    EXPECT_EQ(r.header.fleet.front().name, robot) << "the recorded robot comes first";
    ASSERT_FALSE(r.frames.empty());
    EXPECT_EQ(r.frames.front().others.size(), 1u);
    // It starts where the task starts: the robot was put onto the task's start landmark.
    const world::Vec2 start = e.task == "into_room_b" ? world::Vec2(1, 1) : world::Vec2(30, 6);
    EXPECT_LT((r.frames.front().pose.position - start).norm(), 0.05) << file;
    ++recordings;
  }
  EXPECT_GE(recordings, 4) << "each plan's first execution and the last episode of run 0's jobs";
}

// As one robot's jobs do, each plan's first execution in a job is drawn, and its last episode:
// the drive in trajectories/, from the task's start, with the people beside it.
TEST(FleetDeployment, EachPlansFirstExecutionIsDrawn) {
  const fs::path& out = fleetRun();
  const auto config = parseExperimentConfig(fleetText(), "fleet.yaml");
  std::map<std::pair<std::string, int>, std::vector<EpisodeRow>> jobs;
  for (const auto& e : readEpisodes(out)) jobs[{e.agent, e.run}].push_back(e);
  for (const auto& [job, rows] : jobs) {
    const int agent = job.first == "tmp-rl" ? 0 : 1;
    const std::string name = config.jobName(agent * config.runs + job.second);
    std::set<std::string> plans;
    int drawn = 0;
    for (const auto& e : rows) {
      plans.insert(e.plan);
      const fs::path file = out / "trajectories" / fmt::format("{}-ep{:04d}.csv", name, e.episode);
      if (!fs::exists(file)) continue;
      ++drawn;
      EXPECT_TRUE(fs::exists(peopleFile(file.string())) ||
                  !world::loadWorld(fleetWorld().string()).hasPeople());
      const world::Trajectory t = world::readTrajectoryCsv(file.string());
      ASSERT_GE(t.size(), 2u) << file;
      const world::Vec2 start = e.task == "into_room_b" ? world::Vec2(1, 1) : world::Vec2(30, 6);
      EXPECT_LT((t.front().pose.position - start).norm(), 0.05) << file;
      EXPECT_LE(t.back().t - t.front().t, e.sim_time + 0.011) << file;
    }
    EXPECT_GE(drawn, static_cast<int>(plans.size())) << name << ": a plan's first execution was not drawn";
    EXPECT_LE(drawn, static_cast<int>(plans.size()) + 1) << name;
  }
}

TEST(FleetDeployment, ASharedLearnerIsOneSetOfValuesForEveryRobot) {
  const world::WorldSpec spec = world::loadWorld(fleetWorld().string());
  const planning::SymbolicDomain domain(spec);
  auto planner = planning::makeNativePlanner(domain);
  auto make = [&](int k) {
    return std::make_unique<Agent>(AgentKind::TpRl, domain, *planner, nullptr, AgentParams{}, Rng(k + 1));
  };
  const planning::SymbolicState s = domain.initialState(spec.landmarkIndex("west_end"));
  const auto door_b = spec.doorIndex("door_b");
  const planning::Action approach{planning::ActionType::Approach, door_b};
  const auto next = domain.apply(s, approach);
  ASSERT_TRUE(next.has_value());
  for (bool shared : {true, false}) {
    FleetLearners learners(2, shared, make);
    const double before = learners.of(0).value(s.key(), approach);
    for (int k = 0; k < 5; ++k)
      learners.of(1).observe(s.key(), approach, -200.0, next->key(), Successor::Continues);
    EXPECT_NE(learners.of(1).value(s.key(), approach), before) << "robot 1 learned nothing";
    if (shared)
      EXPECT_EQ(learners.of(0).value(s.key(), approach), learners.of(1).value(s.key(), approach))
          << "robot 0 does not plan with what robot 1 learned";
    else
      EXPECT_EQ(learners.of(0).value(s.key(), approach), before)
          << "robot 1's executions changed robot 0's values";
  }
}

TEST(FleetDeployment, ARobotLeavesTheFloorWhenItsTaskEnds) {
  const auto c = parseExperimentConfig(fleetText(), "park.yaml");
  const JobContext ctx(c);
  sim::World world(ctx.spec, 1, {});
  auto planner = planning::makeNativePlanner(ctx.domain);
  planning::MotionPlanner motion(ctx.spec, seeds::motion(c.seed));
  std::set<std::string> worked;
  // A job given no trajectories/ draws nothing (it once drew into the working directory).
  const fs::path cwd = fs::current_path(), here = scratch("fleet-park-cwd");
  fs::current_path(here);
  const FleetJob job{ctx,
                     *planner,
                     motion,
                     AgentKind::TmpRl,
                     c.agent,
                     "tmp-rl",
                     0,
                     false,
                     [&](const EpisodeRow&, const FleetEpisodeRow& f) { worked.insert(f.robot); },
                     [](const ActionRow&) {}};
  const bool ran = runFleetDays(job, world, [] { return false; });
  fs::current_path(cwd);
  ASSERT_TRUE(ran);
  ASSERT_EQ(worked.size(), 2u);
  EXPECT_TRUE(fs::is_empty(here)) << "a job without trajectories/ wrote files where it ran";
  // Off the floor, far outside the building, where no lidar, person or door sees it.
  for (int r = 0; r < world.robotCount(); ++r)
    EXPECT_LT(world.robotPose(r).position.x(), -500.0) << world.robotName(r) << " stayed on the floor";
}

TEST(FleetDeployment, AFleetOfOneIsTheDeploymentOfOneRobot) {
  const fs::path fleet_of_one = scratch("fleet-one"), plain = scratch("fleet-plain");
  runExperiment(parseExperimentConfig(fleetText(""), "one.yaml"), quiet(fleet_of_one));
  runExperiment(
      parseExperimentConfig(fleetText("", std::string(TMPRL_SOURCE_DATA_DIR) + "/worlds/slow_door.yaml"),
                            "plain.yaml"),
      quiet(plain));
  EXPECT_EQ(readFile(fleet_of_one / "episodes.csv"), readFile(plain / "episodes.csv"));
  EXPECT_EQ(readFile(fleet_of_one / "actions.csv"), readFile(plain / "actions.csv"));
  EXPECT_FALSE(fs::exists(plain / "fleet.csv"));
}

TEST(FleetDeployment, SameFilesOnTwoThreadsAfterAKillAndFromMergedShards) {
  const auto config = parseExperimentConfig(fleetText(), "same.yaml");
  const fs::path& one = fleetRun();
  const fs::path two = scratch("f2"), cut = scratch("fcut"), s0 = scratch("fs0"), s1 = scratch("fs1"),
                 merged = scratch("fmerged");
  runOnTwoThreads(config, two);
  runKilledAndResumed(config, cut, 30);  // in the second job
  runInTwoShardsAndMerge(config, s0, s1, merged);
  for (const fs::path& d : {two, cut, merged})
    for (const char* file : {"episodes.csv", "actions.csv", "fleet.csv"})
      EXPECT_EQ(readFile(d / file), readFile(one / file)) << d / file;
}
