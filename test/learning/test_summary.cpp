// Summary statistics from hand-written episode rows: convergence, means, deviations, success
// rates, plans per episode, segments of a schedule, and summary.json. No physics.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tmprl/learning/summary.hpp"

using namespace tmprl::learning;

namespace {

EpisodeRow row(const std::string& agent, int run, int episode, double reward, bool success,
               const std::string& plan, const std::string& task = "a") {
  EpisodeRow r;
  r.agent = agent;
  r.run = run;
  r.episode = episode;
  r.reward = reward;
  r.sim_time = -reward;
  r.success = success;
  r.plan = plan;
  r.task = task;
  return r;
}

ExperimentConfig twoAgentsTwoTasks() {
  ExperimentConfig c;
  c.world = "w.yaml";
  c.agents = {AgentKind::Tmp, AgentKind::TmpRl};
  c.runs = 2;
  c.tasks = {{"a", "l", "r", {}}, {"b", "l", "s", {}}};
  c.schedule = {{"a", 4, true, {}}, {"b", 3, false, {}}};
  return c;
}

}  // namespace

TEST(Convergence, IsTheFirstEpisodeOfTheFinalUnchangedStretch) {
  EXPECT_EQ(convergence({"x", "x", "x"}, 0), 0);
  EXPECT_EQ(convergence({"x", "y", "y", "y"}, 0), 1);
  EXPECT_EQ(convergence({"x", "y", "y", "y", "y"}, 10), 11);  // counted from the segment's start
  EXPECT_EQ(convergence({"y", "x", "y", "y", "y"}, 0), 2);    // an earlier visit does not count
}

TEST(Convergence, NeedsTheLastThreeEpisodesOrTheWholeShortSegment) {
  EXPECT_FALSE(convergence({}, 0).has_value());
  EXPECT_FALSE(convergence({"x", "y", "y"}, 0).has_value());  // 2 < min(3, 3)
  EXPECT_FALSE(convergence({"x", "y"}, 0).has_value());       // 1 < min(3, 2)
  EXPECT_EQ(convergence({"y"}, 5), 5);                        // 1 >= min(3, 1)
  EXPECT_EQ(convergence({"y", "y"}, 5), 5);
}

TEST(Summary, MeansDeviationsAndPlansPerEpisodeOverRuns) {
  const ExperimentConfig c = twoAgentsTwoTasks();
  std::vector<EpisodeRow> rows;
  // tmp-rl, episode 0: rewards -10 and -20 over the two runs; one fails.
  rows.push_back(row("tmp-rl", 0, 0, -10, true, "p"));
  rows.push_back(row("tmp-rl", 1, 0, -20, false, "q"));
  rows.push_back(row("tmp-rl", 0, 1, -5, true, "p"));
  rows.push_back(row("tmp", 0, 0, -7, true, "p"));
  rows.push_back(row("other", 0, 0, -1, true, "p"));  // an agent the config does not run: ignored
  const ExperimentSummary s = summarize(c, rows);
  ASSERT_EQ(s.agents.size(), 2u);
  EXPECT_EQ(s.agents[0].agent, "tmp");
  const AgentSummary& rl = s.agents[1];
  EXPECT_EQ(rl.agent, "tmp-rl");
  ASSERT_EQ(rl.episodes.size(), 2u);
  const EpisodeStats& e0 = rl.episodes[0];
  EXPECT_EQ(e0.runs, 2u);
  EXPECT_DOUBLE_EQ(e0.reward_mean, -15.0);
  EXPECT_DOUBLE_EQ(e0.reward_sd, std::sqrt(50.0));  // the sample deviation: (25 + 25) / (2 - 1)
  EXPECT_DOUBLE_EQ(e0.sim_time_mean, 15.0);
  EXPECT_DOUBLE_EQ(e0.success_rate, 0.5);
  EXPECT_EQ(e0.plans.at("p"), 1);
  EXPECT_EQ(e0.plans.at("q"), 1);
  EXPECT_EQ(rl.episodes[1].runs, 1u);
  EXPECT_DOUBLE_EQ(rl.episodes[1].reward_sd, 0.0);  // one run: no spread
}

TEST(Summary, SegmentsFollowTheScheduleAndCountConvergedRuns) {
  const ExperimentConfig c = twoAgentsTwoTasks();
  std::vector<EpisodeRow> rows;
  // Run 0 settles on "p" at episode 1 of task a; run 1 at episode 0. In task b (episodes 4-6)
  // run 0 settles at 4, run 1 changes at the very end and has not converged.
  const std::vector<std::vector<std::string>> plans = {{"q", "p", "p", "p", "r", "r", "r"},
                                                       {"p", "p", "p", "p", "r", "r", "s"}};
  for (int run = 0; run < 2; ++run)
    for (int e = 0; e < 7; ++e)
      rows.push_back(row("tmp", run, e, -1, true, plans[run][e], e < 4 ? "a" : "b"));
  const ExperimentSummary s = summarize(c, rows);
  const auto& seg = s.agents[0].segments;
  ASSERT_EQ(seg.size(), 2u);
  EXPECT_EQ(seg[0].task, "a");
  EXPECT_EQ(seg[0].first_episode, 0);
  EXPECT_EQ(seg[0].episodes, 4);
  EXPECT_EQ(seg[0].runs, 2);
  EXPECT_EQ(seg[0].runs_converged, 2);
  EXPECT_DOUBLE_EQ(*seg[0].convergence_mean, 0.5);
  EXPECT_DOUBLE_EQ(*seg[0].convergence_median, 0.5);
  EXPECT_EQ(seg[1].first_episode, 4);
  EXPECT_EQ(seg[1].runs_converged, 1);
  EXPECT_DOUBLE_EQ(*seg[1].convergence_median, 4.0);
  // tmp-rl has no rows: its segments count no runs and no convergence.
  EXPECT_EQ(s.agents[1].segments[0].runs, 0);
  EXPECT_FALSE(s.agents[1].segments[0].convergence_mean.has_value());
}

TEST(Summary, JsonHasTheConfigTheStatisticsAndNullForNoConvergence) {
  const ExperimentConfig c = twoAgentsTwoTasks();
  const std::vector<EpisodeRow> rows = {row("tmp", 0, 0, -3, true, "p")};
  const std::string json = summaryJson(c, summarize(c, rows));
  EXPECT_NE(json.find("\"world\": \"w.yaml\""), std::string::npos);
  EXPECT_NE(json.find("\"episodes_per_run\": 7"), std::string::npos);
  EXPECT_NE(json.find("\"reward_mean\": -3.0"), std::string::npos);
  EXPECT_NE(json.find("\"convergence_episode_mean\": null"), std::string::npos);
  EXPECT_NE(json.find("\"tmp-rl\""), std::string::npos);
  EXPECT_EQ(json.back(), '\n');
}
