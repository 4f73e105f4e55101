// One job (one agent's one run) on the slow-door world, run directly: its part files hold
// exactly its episodes and actions, its drives are recorded, and a job cut short leaves no
// done marker. Physics in the loop, on simulated time.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <limits>

#include "job.hpp"
#include "learning/helpers.hpp"
#include "tmprl/learning/results.hpp"
#include "tmprl/seeds.hpp"

using namespace tmprl;
using namespace tmprl::learning;
using namespace tmprl::test;

namespace {

struct OneJob {
  ExperimentConfig config =
      parseExperimentConfig(configText("slow_door", 2, 3, 7, "[tp-rl, tmp-rl]"), "job.yaml");
  JobContext context{config};
  planning::MotionPlanner motion{context.spec, seeds::motion(config.seed)};
  fs::path parts;
  explicit OneJob(const std::string& name) : parts(scratch(name) / "parts") { fs::create_directories(parts); }
};

}  // namespace

TEST(Job, WritesItsEpisodesActionsDrivesAndDoneMarker) {
  OneJob j("job");
  std::atomic<int> budget{std::numeric_limits<int>::max()}, done{0};
  const int job = 3;  // tmp-rl, run 1
  EXPECT_EQ(j.config.jobName(job), "job0003-tmp-rl-run001");
  EXPECT_EQ(runJob(j.context, job, j.motion, j.parts, budget, done).episodes, 3);
  EXPECT_EQ(done.load(), 3);
  EXPECT_TRUE(fs::exists(j.parts / "job0003-tmp-rl-run001.done"));
  const auto rows = readEpisodeRows(j.parts / "job0003-tmp-rl-run001.episodes.csv");
  ASSERT_EQ(rows.size(), 3u);
  int actions = 0;
  for (int e = 0; e < 3; ++e) {
    EXPECT_EQ(rows[e].agent, "tmp-rl");
    EXPECT_EQ(rows[e].run, 1);
    EXPECT_EQ(rows[e].episode, e);
    EXPECT_TRUE(rows[e].success);
    EXPECT_LT(rows[e].reward, 0.0);
    EXPECT_NEAR(rows[e].reward, -rows[e].sim_time, 1e-3);  // reward is minus the simulated seconds
    actions += rows[e].n_actions;
  }
  // Every executed action has its row, and the episodes' seeds differ.
  std::ifstream in(j.parts / "job0003-tmp-rl-run001.actions.csv");
  std::string line;
  std::getline(in, line);
  const CsvDecoder<ActionRow> decode(line);
  int n = 0;
  while (std::getline(in, line)) {
    const ActionRow a = decode(line);
    EXPECT_TRUE(succeeded(a.outcome)) << line;
    ++n;
  }
  EXPECT_EQ(n, actions);
  EXPECT_NE(rows[0].seed, rows[1].seed);
  // The first drive of each plan and the last episode are recorded.
  EXPECT_TRUE(fs::exists(j.parts.parent_path() / "trajectories" / "job0003-tmp-rl-run001-ep0000.csv"));
  EXPECT_TRUE(fs::exists(j.parts.parent_path() / "trajectories" / "job0003-tmp-rl-run001-ep0002.csv"));
}

TEST(Job, CutShortItKeepsWhatItRanAndLeavesNoMarker) {
  OneJob j("job-cut");
  std::atomic<int> budget{2}, done{0};
  EXPECT_EQ(runJob(j.context, 0, j.motion, j.parts, budget, done).episodes, 2);
  EXPECT_FALSE(fs::exists(j.parts / "job0000-tp-rl-run000.done"));
  EXPECT_EQ(readEpisodeRows(j.parts / "job0000-tp-rl-run000.episodes.csv").size(), 2u);
  // A stop request ends it before its first episode.
  std::atomic<bool> stop{true};
  j.context.stop = &stop;
  std::atomic<int> more{100};
  EXPECT_EQ(runJob(j.context, 1, j.motion, j.parts, more, done).episodes, 0);
}

TEST(Job, TheSameJobGivesTheSameRowsWhateverRanBeforeIt) {
  OneJob a("job-a"), b("job-b");
  std::atomic<int> budget{1000}, done{0};
  // In b, the motion planner's cache is warmed by another job first.
  runJob(b.context, 0, b.motion, b.parts, budget, done);
  runJob(a.context, 3, a.motion, a.parts, budget, done);
  runJob(b.context, 3, b.motion, b.parts, budget, done);
  EXPECT_EQ(readFile(a.parts / "job0003-tmp-rl-run001.episodes.csv"),
            readFile(b.parts / "job0003-tmp-rl-run001.episodes.csv"));
  EXPECT_EQ(readFile(a.parts / "job0003-tmp-rl-run001.actions.csv"),
            readFile(b.parts / "job0003-tmp-rl-run001.actions.csv"));
}
