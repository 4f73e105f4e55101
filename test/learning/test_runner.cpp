// The experiment runner: threads, shards, kills and resumes, schedules; and its progress report.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "learning/helpers.hpp"
#include "progress.hpp"
#include "tmprl/learning/experiment.hpp"
#include "tmprl/learning/merge.hpp"

using namespace tmprl;
using namespace tmprl::learning;
using namespace tmprl::test;
namespace fs = std::filesystem;

TEST(Experiment, SameFilesForOneThreadTwoThreadsAndMergedShards) {
  const auto config = parseExperimentConfig(configText("slow_door", 2, 4, 11), "threads.yaml");
  const fs::path one = scratch("t1"), two = scratch("t2"), s0 = scratch("s0"), s1 = scratch("s1"),
                 merged = scratch("merged");
  runExperiment(config, quiet(one));
  runOnTwoThreads(config, two);
  runInTwoShardsAndMerge(config, s0, s1, merged);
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
  text = std::regex_replace(text, std::regex("tasks:\n"),
                            "tasks:\n  - {name: back, from: desk_a, to: corridor}\n");
  const auto config = parseExperimentConfig(text, "schedule.yaml");
  EXPECT_EQ(config.episodesPerRun(), 5);
  const fs::path out = scratch("schedule");
  runExperiment(config, quiet(out));
  const auto rows = readEpisodes(out);
  ASSERT_EQ(rows.size(), 5u);
  const std::string summary = readFile(out / "summary.json");
  EXPECT_NE(summary.find("\"task\": \"back\""), std::string::npos);
  for (const EpisodeRow& r : rows) EXPECT_TRUE(r.success) << r.episode;
}

TEST(Progress, TheBarAndTheLineSayWhatIsDone) {
  EXPECT_EQ(progressBar(10, 40, 1, 4, 3.2),
            "\r[#######.......................] 10/40 episodes, 1/4 jobs, ETA 3 s ");
  EXPECT_EQ(progressBar(40, 40, 4, 4, 0.0),
            "\r[##############################] 40/40 episodes, 4/4 jobs, ETA 0 s ");
  EXPECT_EQ(progressLine(10, 40, 1, 4, 3.2), "tmprl: 1/4 jobs, 10/40 episodes, ETA 3 s\n");
  // A report with nothing to do is still a full bar, not a division by zero.
  EXPECT_EQ(progressBar(0, 0, 0, 0, 0.0).substr(0, 33), "\r[##############################]");
}

TEST(Progress, WritesALinePerFinishedJobOffATerminal) {
  std::ostringstream out;
  Progress p(8, &out, ProgressStyle::Lines);
  p.update(2, 1, 4);
  p.update(2, 1, 4);  // the same job count again: no new line
  p.update(4, 2, 4);
  p.finish();
  const std::string text = out.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2) << text;
  EXPECT_NE(text.find("tmprl: 2/4 jobs, 4/8 episodes"), std::string::npos) << text;
  Progress off(8, nullptr, ProgressStyle::Lines);
  off.update(2, 1, 4);  // reports nowhere, and does not crash
}
