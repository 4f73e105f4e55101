// The agents and the experiment runner, with physics in the loop, on the slow-door world
// (worlds/slow_door.yaml): everything here runs in simulated time.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "tmprl/learning/evaluation.hpp"
#include "tmprl/learning/experiment.hpp"
#include "tmprl/world/world_loader.hpp"

using namespace tmprl;
using namespace tmprl::learning;
namespace fs = std::filesystem;

namespace {

const char* kRoomA = "approach(door_a) open_door(door_a) go_through(door_a) approach(door_ab) open_door(door_ab) go_through(door_ab)";
const char* kDoorB = "approach(door_b) open_door(door_b) go_through(door_b)";

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fresh folder under the system's temporary one, removed when the test program ends.
fs::path scratch(const std::string& name) {
  static const fs::path root = [] {
    const fs::path r = fs::temp_directory_path() / ("tmprl-test-learning-" + std::to_string(::getpid()));
    std::atexit([] { std::error_code ec; fs::remove_all(fs::temp_directory_path() / ("tmprl-test-learning-" + std::to_string(::getpid())), ec); });
    return r;
  }();
  const fs::path p = root / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string configText(const std::string& world, int runs, int episodes, std::uint64_t seed,
                       const std::string& agents = "[tmp, tp-rl, tmp-rl]", const std::string& extra = "") {
  std::ostringstream s;
  s << "world: " << world << "\nagents: " << agents << "\nruns: " << runs << "\nepisodes: " << episodes
    << "\nseed: " << seed << "\ntasks:\n  - {name: into_room_b, from: west_end, to: room_b}\n" << extra;
  return s.str();
}

struct Row {
  std::string agent, plan;
  int run, episode;
  double reward;
  bool success;
};

std::vector<Row> readEpisodes(const fs::path& dir) {
  std::vector<Row> rows;
  std::ifstream in(dir / "episodes.csv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    rows.push_back({f[0], f[8], std::stoi(f[1]), std::stoi(f[2]), std::stod(f[5]), f[7] == "1"});
  }
  return rows;
}

RunOptions quiet(const fs::path& out) {
  RunOptions o;
  o.out_dir = out.string();
  o.progress = false;
  return o;
}

// The first episode from which a run executes `plan` every time to the end, or -1.
int settledOn(const std::vector<Row>& rows, const std::string& agent, int run, const std::string& plan) {
  int from = -1;
  for (const Row& r : rows)
    if (r.agent == agent && r.run == run) {
      if (r.plan != plan) from = -1;
      else if (from < 0) from = r.episode;
    }
  return from;
}

}  // namespace

TEST(Agents, TmpKeepsTheShortDriveAndTmpRlLearnsTheFastWayBeforeTpRl) {
  const fs::path out = scratch("agents");
  const int runs = 6, episodes = 10;
  const auto config = parseExperimentConfig(configText("slow_door", runs, episodes, 3), "agents.yaml");
  runExperiment(config, quiet(out));
  const auto rows = readEpisodes(out);
  ASSERT_EQ(rows.size(), 3u * runs * episodes);
  int tmp_rl_settled = 0;
  double tmp_rl_first = 0.0, tp_rl_first = 0.0, tmp_rl_reward = 0.0, tp_rl_reward = 0.0, tmp_reward = 0.0;
  for (int run = 0; run < runs; ++run) {
    // tmp: the shortest-motion plan through the slow door, every episode.
    EXPECT_EQ(settledOn(rows, "tmp", run, kDoorB), 0) << "run " << run;
    const int a = settledOn(rows, "tmp-rl", run, kRoomA), b = settledOn(rows, "tp-rl", run, kRoomA);
    if (a >= 0 && a < episodes) ++tmp_rl_settled;
    tmp_rl_first += a < 0 ? episodes : a;
    tp_rl_first += b < 0 ? episodes : b;
  }
  for (const Row& r : rows) {
    EXPECT_TRUE(r.success);
    (r.agent == "tmp" ? tmp_reward : r.agent == "tp-rl" ? tp_rl_reward : tmp_rl_reward) += r.reward;
  }
  // tmp-rl switches within 10 episodes on most seeds; tp-rl gets there later; both beat tmp.
  EXPECT_GE(tmp_rl_settled, runs - 1);
  EXPECT_LT(tmp_rl_first, tp_rl_first);
  EXPECT_GT(tmp_rl_reward, tp_rl_reward);
  EXPECT_GT(tp_rl_reward, tmp_reward);
}

TEST(Agents, ADoorThatNeverOpensFailsAndIsAvoided) {
  // slow_door with door_b never opening, written next to the model it names.
  const fs::path dir = scratch("never");
  std::string text = readFile(std::string(TMPRL_SOURCE_DATA_DIR) + "/worlds/slow_door.yaml");
  text = std::regex_replace(text, std::regex("center: \\[7, 2\\], yaw: 0, width: 1.0, open_time: \\{mean: 60, stddev: 5\\}"),
                            "center: [7, 2], yaw: 0, width: 1.0, open_time: never");
  text = std::regex_replace(text, std::regex("robot: \\.\\./models/segbot.yaml"),
                            "robot: " + std::string(TMPRL_SOURCE_DATA_DIR) + "/models/segbot.yaml");
  ASSERT_NE(text.find("open_time: never"), std::string::npos);
  std::ofstream(dir / "never.yaml") << text;
  const std::string extra = "learning: {door_timeout: 20, failure_reward: -300}\n";
  const auto config = parseExperimentConfig(configText((dir / "never.yaml").string(), 2, 8, 5, "[tmp, tp-rl, tmp-rl]", extra),
                                            "never.yaml");
  runExperiment(config, quiet(dir / "out"));
  const auto rows = readEpisodes(dir / "out");
  std::ifstream actions(dir / "out" / "actions.csv");
  int timeouts = 0;
  for (std::string line; std::getline(actions, line);)
    if (line.find("open_door(door_b),door_timeout,0,-300") != std::string::npos) ++timeouts;
  EXPECT_GT(timeouts, 0);
  for (const Row& r : rows) {
    const bool via_b = r.plan.find("open_door(door_b)") != std::string::npos;
    if (r.agent == "tmp") {
      EXPECT_TRUE(via_b);  // it never learns
      EXPECT_FALSE(r.success);
    } else if (r.episode >= 4) {
      EXPECT_FALSE(via_b) << r.agent << " run " << r.run << " episode " << r.episode;
    }
  }
}

TEST(Experiment, SameFilesForOneThreadTwoThreadsAndMergedShards) {
  const auto config = parseExperimentConfig(configText("slow_door", 2, 4, 11), "threads.yaml");
  const fs::path one = scratch("t1"), two = scratch("t2"), s0 = scratch("s0"), s1 = scratch("s1"), merged = scratch("merged");
  runExperiment(config, quiet(one));
  RunOptions o2 = quiet(two);
  o2.threads = 2;
  runExperiment(config, o2);
  RunOptions a = quiet(s0), b = quiet(s1);
  a.shards = b.shards = 2;
  b.shard = 1;
  runExperiment(config, a);
  runExperiment(config, b);
  mergeShards({s0.string(), s1.string()}, merged.string());
  const std::string episodes = readFile(one / "episodes.csv");
  ASSERT_FALSE(episodes.empty());
  EXPECT_EQ(std::count(episodes.begin(), episodes.end(), '\n'), 1 + 3 * 2 * 4);
  for (const fs::path& d : {two, merged}) {
    EXPECT_EQ(readFile(d / "episodes.csv"), episodes) << d;
    EXPECT_EQ(readFile(d / "actions.csv"), readFile(one / "actions.csv")) << d;
    EXPECT_EQ(readFile(d / "summary.json"), readFile(one / "summary.json")) << d;
  }
  // A shard alone holds only its own jobs.
  EXPECT_LT(readFile(s0 / "episodes.csv").size(), episodes.size());
  EXPECT_EQ(readFile(one / "config.yaml"), config.source_text);
  EXPECT_TRUE(fs::exists(one / "timing.json"));
}

TEST(Experiment, AKilledRunResumedEqualsAnUninterruptedOne) {
  const auto config = parseExperimentConfig(configText("slow_door", 2, 4, 13), "resume.yaml");
  const fs::path whole = scratch("whole"), cut = scratch("cut");
  runExperiment(config, quiet(whole));
  RunOptions killed = quiet(cut);
  killed.stop_after_episodes = 10;  // dies in the middle of the third job
  const ExperimentReport partial = runExperiment(config, killed);
  EXPECT_TRUE(partial.interrupted);
  // What it had is kept: the finished jobs, in order, and the part file of the one it was in.
  EXPECT_EQ(readEpisodes(cut).size(), 8u);
  EXPECT_TRUE(fs::exists(cut / "parts" / "job0002-tp-rl-run000.episodes.csv"));
  RunOptions resume = quiet(cut);
  resume.resume = true;
  const ExperimentReport rest = runExperiment(config, resume);
  EXPECT_EQ(rest.jobs_skipped, 2);
  EXPECT_FALSE(rest.interrupted);
  EXPECT_EQ(readFile(cut / "episodes.csv"), readFile(whole / "episodes.csv"));
  EXPECT_EQ(readFile(cut / "actions.csv"), readFile(whole / "actions.csv"));
}

TEST(Experiment, ScheduleSwitchesTasksAndCanForget) {
  const std::string extra =
      "schedule:\n  - {task: into_room_b, episodes: 3}\n  - {task: back, episodes: 2, keep_values: false}\n";
  std::string text = configText("slow_door", 1, 1, 2, "[tmp-rl]", extra);
  text = std::regex_replace(text, std::regex("tasks:\n"), "tasks:\n  - {name: back, from: desk_a, to: corridor}\n");
  const auto config = parseExperimentConfig(text, "schedule.yaml");
  EXPECT_EQ(config.episodesPerRun(), 5);
  const fs::path out = scratch("schedule");
  runExperiment(config, quiet(out));
  const auto rows = readEpisodes(out);
  ASSERT_EQ(rows.size(), 5u);
  const std::string summary = readFile(out / "summary.json");
  EXPECT_NE(summary.find("\"task\": \"back\""), std::string::npos);
  for (const Row& r : rows) EXPECT_TRUE(r.success) << r.episode;
}

TEST(Experiment, BadConfigsGetFileLineColumnErrors) {
  auto expectError = [](const std::string& text, const std::string& what) {
    try {
      parseExperimentConfig(text, "bad.yaml");
      ADD_FAILURE() << "no error for: " << what;
    } catch (const world::LoadError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expectError(configText("slow_door", 1, 1, 1, "[tmp, dqn]"), "bad.yaml:2:15: error: unknown agent 'dqn'");
  expectError("world: slow_door\ntasks:\n  - {from: nowhere, to: room_b}\n", "bad.yaml:3:5: error: task 'nowhere->room_b': unknown landmark 'nowhere'");
  expectError("world: slow_door\ntasks:\n  - {from: west_end, to: attic}\n", "unknown region 'attic'");
  expectError(configText("slow_door", 1, 1, 1) + "learning: {epsilon: 2}\n", "epsilon must be in [0, 1]");
  expectError(configText("slow_door", 1, 1, 1) + "colour: blue\n", "bad.yaml:8:1: error: unknown key 'colour'");
  expectError(configText("slow_door", 0, 1, 1), "runs must be at least 1");
  expectError("world: slow_door\ntasks: [{from: west_end, to: room_b}]\nschedule:\n  - {task: other, episodes: 2}\n",
              "unknown task 'other'");
}

TEST(PaperOffice, HasTheLayoutAndTheMotionLengthsOfTable2) {
  const world::WorldSpec w = world::loadWorld(world::resolveWorldPath("office"));
  EXPECT_EQ(w.regions.size(), 30u);
  EXPECT_EQ(w.doors.size(), 12u);
  EXPECT_EQ(w.doors[w.doorIndex("door_bottom")].open_time.mean, 60.0);
  for (const auto& d : w.doors) {
    if (d.name != "door_bottom") {
      EXPECT_EQ(d.open_time.mean, 20.0) << d.name;
    }
  }
  // The motion lengths of the three competitive plans, as our motion planner measures them,
  // within 5% of the paper's Table 2 (one execution each, to check they run).
  auto through = [](std::vector<std::string> doors) {
    std::vector<std::string> a;
    for (const auto& d : doors)
      for (const char* verb : {"approach", "open_door", "go_through"}) a.push_back(std::string(verb) + "(" + d + ")");
    return a;
  };
  const std::vector<std::pair<std::vector<std::string>, double>> plans = {
      {through({"door_top"}), 60.8}, {through({"door_1", "door_2", "door_3"}), 45.5}, {through({"door_bottom"}), 53.1}};
  for (const auto& [actions, paper] : plans) {
    const PlanMeasurement m = measurePlan(w, actions, "start_area", 1, 3);
    EXPECT_NEAR(m.motion_length, paper, 0.05 * paper) << m.plan;
    EXPECT_EQ(m.successes, 1) << m.plan;
    EXPECT_FALSE(m.first_drive.empty());
  }
  EXPECT_THROW(measurePlan(w, {"go_through(door_top)"}, "start_area", 1, 3), std::invalid_argument);
}
