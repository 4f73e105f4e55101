// The three agents on the slow-door world and the paper's office, with physics in the loop:
// everything here runs in simulated time.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "learning/helpers.hpp"
#include "support/test_helpers.hpp"
#include "tmprl/learning/evaluation.hpp"
#include "tmprl/learning/experiment.hpp"
#include "tmprl/world/world_loader.hpp"

using namespace tmprl;
using namespace tmprl::learning;
using namespace tmprl::test;
namespace fs = std::filesystem;

namespace {

// The first episode from which a run executes `plan` every time to the end, or -1.
int settledOn(const std::vector<EpisodeRow>& rows, const std::string& agent, int run,
              const std::string& plan) {
  int from = -1;
  for (const EpisodeRow& r : rows)
    if (r.agent == agent && r.run == run) {
      if (r.plan != plan)
        from = -1;
      else if (from < 0)
        from = r.episode;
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
  for (const EpisodeRow& r : rows) {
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
  text = std::regex_replace(
      text, std::regex("center: \\[7, 2\\], yaw: 0, width: 1.0, open_time: \\{mean: 60, stddev: 5\\}"),
      "center: [7, 2], yaw: 0, width: 1.0, open_time: never");
  text = std::regex_replace(text, std::regex("robot: \\.\\./models/segbot.yaml"),
                            "robot: " + std::string(TMPRL_SOURCE_DATA_DIR) + "/models/segbot.yaml");
  ASSERT_NE(text.find("open_time: never"), std::string::npos);
  std::ofstream(dir / "never.yaml") << text;
  const std::string extra = "learning: {door_timeout: 20, failure_reward: -300}\n";
  const auto config = parseExperimentConfig(
      configText((dir / "never.yaml").string(), 2, 8, 5, "[tmp, tp-rl, tmp-rl]", extra), "never.yaml");
  runExperiment(config, quiet(dir / "out"));
  const auto rows = readEpisodes(dir / "out");
  std::ifstream actions(dir / "out" / "actions.csv");
  int timeouts = 0;
  for (std::string line; std::getline(actions, line);)
    if (line.find("open_door(door_b),door_timeout,0,-300") != std::string::npos) ++timeouts;
  EXPECT_GT(timeouts, 0);
  for (const EpisodeRow& r : rows) {
    const bool via_b = r.plan.find("open_door(door_b)") != std::string::npos;
    if (r.agent == "tmp") {
      EXPECT_TRUE(via_b);  // it never learns
      EXPECT_FALSE(r.success);
    } else if (r.episode >= 4) {
      EXPECT_FALSE(via_b) << r.agent << " run " << r.run << " episode " << r.episode;
    }
  }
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
      for (const char* verb : {"approach", "open_door", "go_through"})
        a.push_back(std::string(verb) + "(" + d + ")");
    return a;
  };
  const std::vector<std::pair<std::vector<std::string>, double>> plans = {
      {through({"door_top"}), 60.8},
      {through({"door_1", "door_2", "door_3"}), 45.5},
      {through({"door_bottom"}), 53.1}};
  for (const auto& [actions, paper] : plans) {
    const PlanMeasurement m = measurePlan(w, actions, "start_area", 1, 3);
    EXPECT_NEAR(m.motion_length, paper, 0.05 * paper) << m.plan;
    EXPECT_EQ(m.successes, 1) << m.plan;
    EXPECT_FALSE(m.first_drive.empty());
  }
  EXPECT_THROW(measurePlan(w, {"go_through(door_top)"}, "start_area", 1, 3), std::invalid_argument);
}

namespace {

struct Planning {
  explicit Planning(const std::string& world = "small", std::string from = "west_end",
                    std::string to = "room_b")
      : spec(world::loadWorld(tmprl::test::worldPath(world))),
        domain(spec),
        motion(spec, 1),
        from(from),
        to(to) {
    planner = planning::makeNativePlanner(domain);
  }
  Task task() const { return {from + "->" + to, spec.landmarkIndex(from), spec.regionIndex(to)}; }
  world::WorldSpec spec;
  planning::SymbolicDomain domain;
  planning::MotionPlanner motion;
  std::string from, to;
  std::unique_ptr<planning::TaskPlanner> planner;
};

int exploredOf(Planning& p, double epsilon, int calls) {
  AgentParams params;
  params.epsilon = epsilon;
  Agent agent(AgentKind::TpRl, p.domain, *p.planner, nullptr, params, Rng(11));
  int explored = 0;
  for (int i = 0; i < calls; ++i) explored += agent.plan(p.task()).explored;
  return explored;
}

}  // namespace

TEST(Agents, EpsilonIsTheShareOfExplorationPlans) {
  Planning p;
  EXPECT_EQ(exploredOf(p, 0.0, 200), 0);
  EXPECT_EQ(exploredOf(p, 1.0, 200), 200);
  const int some = exploredOf(p, 0.25, 200);  // Binomial(200, 0.25): 50 +- 6
  EXPECT_GT(some, 30);
  EXPECT_LT(some, 70);
}

TEST(Agents, MotionCostsInSecondsAreMetresOverTheNominalSpeed) {
  // On the office, where some drives bend round walls, so that a motion cost differs from the
  // straight-line default it corrects (and the correction shows in R and in the gain).
  Planning p("office", "printer", "target");
  AgentParams metres, seconds;
  metres.epsilon = seconds.epsilon = 0.0;
  seconds.motion_units = MotionUnits::Seconds;
  seconds.nominal_speed = 0.5;
  Agent a(AgentKind::TmpRl, p.domain, *p.planner, &p.motion, metres, Rng(1));
  Agent b(AgentKind::TmpRl, p.domain, *p.planner, &p.motion, seconds, Rng(1));
  const EpisodePlan pa = a.plan(p.task()), pb = b.plan(p.task());
  ASSERT_FALSE(pa.plan.empty());
  EXPECT_EQ(planning::planText(p.domain, pa.plan), planning::planText(p.domain, pb.plan))
      << "the same choice";
  int corrected = 0;
  for (const auto& st : pa.plan.steps) {
    const double ra = a.learner().R(st.key, st.action), rb = b.learner().R(st.key, st.action);
    if (st.action.type == planning::ActionType::OpenDoor) {
      EXPECT_EQ(a.learner().fact(st.key, st.action), b.learner().fact(st.key, st.action)) << "open_door";
      continue;
    }
    // approach(D): its default (the straight line) and its motion cost are both lengths, so at
    // 0.5 m/s, where a metre costs two seconds, every value doubles. (go_through's default is a
    // unit cost, not a length.)
    if (st.action.type != planning::ActionType::Approach) continue;
    EXPECT_NEAR(rb, 2.0 * ra, 1e-9);
    EXPECT_NEAR(b.learner().gain(st.key, st.action), 2.0 * a.learner().gain(st.key, st.action), 1e-9);
    corrected += std::abs(ra) > 1e-6;
  }
  EXPECT_GT(corrected, 0) << "some drive's motion cost differed from its straight-line default";
}
