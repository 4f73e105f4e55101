// Door-state traces (world/door_trace.hpp): reading them, their states and next answers,
// wrapping by whole weeks, and the file:line:col errors of bad ones, through a world that names
// them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/test_helpers.hpp"
#include "tmprl/world/door_trace.hpp"
#include "tmprl/world/world_loader.hpp"
#include "tmprl/world/world_writer.hpp"

namespace tmprl::world {
namespace {

const std::string kTraces = std::string(TMPRL_TEST_DATA_DIR) + "/traces";
constexpr std::int64_t kMonday = 1767571200;  // 2026-01-05 00:00 UTC

// The two-room world with its door driven by `trace`, resolved from the traces folder.
WorldSpec withTrace(const std::string& trace) {
  std::string text = tmprl::test::kTwoRooms;
  const std::string old = "    open_time: {mean: 2, stddev: 0.5}\n";
  text.replace(text.find(old), old.size(), "    open_time: {trace: " + trace + ", mean: 5, stddev: 0}\n");
  return parseWorld(text, "two_rooms.yaml", kTraces);
}

std::string errorOf(const std::string& trace) {
  try {
    withTrace(trace);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

TEST(DoorTrace, StatesAndNextAnswersOfAKnownWeekdayPattern) {
  const WorldSpec w = withTrace("weekday_hours.txt");
  const auto& trace = *w.doors[0].open_time.trace;
  EXPECT_EQ(trace.period, 900);
  EXPECT_EQ(trace.firstMidnight(), kMonday);
  EXPECT_EQ(trace.span(), 14 * kDaySeconds);
  EXPECT_EQ(trace.wrapLength(), 14 * kDaySeconds);
  const double monday_10 = kMonday + 10 * 3600.0, monday_20 = kMonday + 20 * 3600.0;
  EXPECT_EQ(trace.stateAt(monday_10), 1);
  EXPECT_EQ(trace.stateAt(monday_20), 0);
  EXPECT_EQ(trace.nextAnswered(monday_10), monday_10);
  EXPECT_EQ(trace.nextAnswered(monday_20), kMonday + kDaySeconds + 9 * 3600.0) << "Tuesday at 09:00";
  const double saturday_10 = kMonday + 5 * kDaySeconds + 10 * 3600.0;
  EXPECT_EQ(trace.stateAt(saturday_10), 0);
  EXPECT_EQ(trace.nextAnswered(saturday_10), kMonday + 7 * kDaySeconds + 9 * 3600.0) << "Monday at 09:00";
  // Beyond its two weeks it wraps by whole weeks: the third Monday is the first; the last
  // Sunday evening answers on the first Monday of the next wrap.
  EXPECT_EQ(trace.stateAt(monday_10 + 14 * kDaySeconds), 1);
  EXPECT_EQ(trace.stateAt(monday_20 + 14 * kDaySeconds), 0);
  const double last_sunday = kMonday + 13 * kDaySeconds + 22 * 3600.0;
  EXPECT_EQ(trace.nextAnswered(last_sunday), kMonday + 14 * kDaySeconds + 9 * 3600.0);
  EXPECT_EQ(trace.stateAt(kMonday - 7 * kDaySeconds + 10 * 3600.0), 1) << "and before it, the same way";
}

// The world writer keeps the trace, by its resolved path, so the world reads back anywhere.
TEST(DoorTrace, AWrittenWorldKeepsItsTrace) {
  const WorldSpec w = withTrace("weekday_hours.txt");
  const std::string robot = std::string(TMPRL_SOURCE_DATA_DIR) + "/models/segbot.yaml";
  const WorldSpec back = parseWorld(worldToYaml(w, robot), "elsewhere.yaml", "/");
  ASSERT_TRUE(back.doors[0].open_time.trace);
  EXPECT_EQ(back.doors[0].open_time.trace->states, w.doors[0].open_time.trace->states);
  EXPECT_EQ(back.doors[0].open_time.mean, 5.0);
}

TEST(DoorTrace, TabsAndOneDayAreEnough) {
  const WorldSpec w = withTrace("one_day_tabs.txt");
  const auto& trace = *w.doors[0].open_time.trace;
  EXPECT_EQ(trace.wrapLength(), kDaySeconds) << "less than a week: it wraps by whole days";
  EXPECT_EQ(trace.stateAt(kMonday + 3 * kDaySeconds + 12 * 3600.0), 1);
  EXPECT_EQ(trace.nextAnswered(kMonday + 18 * 3600.0), kMonday + kDaySeconds + 9 * 3600.0);
}

TEST(DoorTrace, BadTracesAreRefusedWithTheirFileLineAndColumn) {
  EXPECT_NE(errorOf("bad_state.txt").find("bad_state.txt:3:12: error: a state is 0 (nobody answers) or 1"),
            std::string::npos)
      << errorOf("bad_state.txt");
  EXPECT_NE(errorOf("backwards.txt").find("backwards.txt:4:1: error: time 1767572100 does not come after"),
            std::string::npos)
      << errorOf("backwards.txt");
  EXPECT_NE(errorOf("irregular.txt")
                .find("irregular.txt:5:1: error: samples come every 900 s, but this one 1000 s"),
            std::string::npos)
      << errorOf("irregular.txt");
  EXPECT_NE(errorOf("unparsable.txt").find("unparsable.txt:2:1: error: expected 'unix_time state'"),
            std::string::npos)
      << errorOf("unparsable.txt");
  EXPECT_NE(errorOf("short.txt").find("short.txt:48:1: error: a trace must cover at least one day"),
            std::string::npos)
      << errorOf("short.txt");
  EXPECT_NE(errorOf("missing.txt").find("two_rooms.yaml:"), std::string::npos) << "said where it is named";
  EXPECT_NE(errorOf("missing.txt").find("missing.txt"), std::string::npos);
}

}  // namespace
}  // namespace tmprl::world
