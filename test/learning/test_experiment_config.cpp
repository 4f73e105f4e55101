// Experiment configs: what they say, and bad ones refused at their line and column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "learning/helpers.hpp"
#include "tmprl/learning/experiment.hpp"
#include "tmprl/world/diagnostics.hpp"

using namespace tmprl;
using namespace tmprl::learning;
using namespace tmprl::test;
namespace fs = std::filesystem;

TEST(Experiment, BadConfigsGetFileLineColumnErrors) {
  const auto expectError = expectConfigError;
  expectError(configText("slow_door", 1, 1, 1, "[tmp, dqn]"), "bad.yaml:2:15: error: unknown agent 'dqn'");
  expectError("world: slow_door\ntasks:\n  - {from: nowhere, to: room_b}\n",
              "bad.yaml:3:5: error: task 'nowhere->room_b': unknown landmark 'nowhere'");
  expectError("world: slow_door\ntasks:\n  - {from: west_end, to: attic}\n", "unknown region 'attic'");
  expectError(configText("slow_door", 1, 1, 1) + "learning: {epsilon: 2}\n", "epsilon must be in [0, 1]");
  expectError(configText("slow_door", 1, 1, 1) + "colour: blue\n",
              "bad.yaml:8:1: error: unknown key 'colour'");
  expectError(configText("slow_door", 0, 1, 1), "runs must be at least 1");
  expectError(
      "world: slow_door\ntasks: [{from: west_end, to: room_b}]\nschedule:\n  - {task: other, episodes: 2}\n",
      "unknown task 'other'");
  expectError("world: slow_door\ntasks:\n  - {name: \"a,b\", from: west_end, to: room_b}\n",
              "bad.yaml:3:5: error: task name 'a,b' holds a comma or a line break");
  expectError("world: slow_door\nquiet_jumps: maybe\ntasks: [{from: west_end, to: room_b}]\n",
              "bad.yaml:2:14: error: expected true or false (quiet_jumps)");
  expectError("world: slow_door\ntime_of_day: \"10:75\"\ntasks: [{from: west_end, to: room_b}]\n",
              "bad.yaml:2:14: error: expected a time of day HH:MM or HH:MM:SS (00:00 to 24:00), not '10:75'");
}

TEST(ExperimentConfig, EpisodesStartAtTheConfiguredTimeOfDay) {
  const std::string tasks = "tasks: [{from: west_end, to: room_b}]\n";
  EXPECT_DOUBLE_EQ(parseExperimentConfig("world: slow_door\n" + tasks, "a.yaml").time_of_day, 9 * 3600.0);
  EXPECT_DOUBLE_EQ(
      parseExperimentConfig("world: slow_door\ntime_of_day: \"10:52:30\"\n" + tasks, "b.yaml").time_of_day,
      10 * 3600.0 + 52 * 60 + 30);
}

TEST(ExperimentConfig, DefaultsAndTheScheduleItRuns) {
  const auto c =
      parseExperimentConfig("world: slow_door\ntasks: [{from: west_end, to: room_b}]\n", "min.yaml");
  ASSERT_EQ(c.agents.size(), 3u);
  EXPECT_EQ(c.runs, 1);
  EXPECT_EQ(c.seed, 1u);
  EXPECT_EQ(c.tasks[0].name, "west_end->room_b");
  const auto schedule = c.effectiveSchedule();
  ASSERT_EQ(schedule.size(), 1u);
  EXPECT_EQ(schedule[0].task, "west_end->room_b");
  EXPECT_EQ(schedule[0].episodes, 10);
  EXPECT_EQ(c.episodesPerRun(), 10);
  EXPECT_EQ(c.jobs(), 3);
  EXPECT_EQ(c.jobName(2), "job0002-tmp-rl-run000");
  EXPECT_EQ(c.source_text, "world: slow_door\ntasks: [{from: west_end, to: room_b}]\n");
  EXPECT_TRUE(c.quiet_jumps);
  EXPECT_FALSE(parseExperimentConfig(
                   "world: slow_door\nquiet_jumps: false\ntasks: [{from: west_end, to: room_b}]\n", "q.yaml")
                   .quiet_jumps);
}
