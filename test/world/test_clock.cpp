// Times of day: written HH:MM[:SS], read back exactly, and windows of the day.
#include <gtest/gtest.h>

#include "tmprl/world/clock.hpp"

using namespace tmprl::world;

TEST(Clock, ReadsHoursMinutesAndSeconds) {
  EXPECT_EQ(parseTimeOfDay("09:00"), 9 * 3600.0);
  EXPECT_EQ(parseTimeOfDay("10:50:30"), 10 * 3600.0 + 50 * 60 + 30);
  EXPECT_EQ(parseTimeOfDay("00:00"), 0.0);
  EXPECT_EQ(parseTimeOfDay("24:00"), kSecondsPerDay);
  for (const char* bad :
       {"", "9", "25:00", "24:01", "12:60", "12:30:61", "12:30:", "12-30", "12:30 ", "ab:cd", "-1:00"})
    EXPECT_FALSE(parseTimeOfDay(bad).has_value()) << bad;
}

TEST(Clock, WritesTimesOfDayAndRunsPastMidnight) {
  EXPECT_EQ(formatTimeOfDay(9 * 3600.0), "09:00:00");
  EXPECT_EQ(formatTimeOfDay(10 * 3600.0 + 50 * 60 + 59.9), "10:50:59");  // seconds are rounded down
  EXPECT_EQ(formatTimeOfDay(kSecondsPerDay + 3600.0), "01:00:00");       // the next day
  EXPECT_DOUBLE_EQ(timeOfDay(2 * kSecondsPerDay + 5.0), 5.0);
  EXPECT_EQ(formatClock(kSecondsPerDay), "24:00");
  EXPECT_EQ(formatClock(12 * 3600.0), "12:00");
  EXPECT_EQ(formatClock(12 * 3600.0 + 7), "12:00:07");
  for (const double t : {0.0, 3600.0 * 17.5, 3600.0 * 17.5 + 9, kSecondsPerDay})
    EXPECT_EQ(parseTimeOfDay(formatClock(t)), t) << t;
}

TEST(Clock, WindowsHoldTheirStartButNotTheirEnd) {
  const TimeWindow w{10 * 3600.0 + 50 * 60, 11 * 3600.0 + 10 * 60};
  EXPECT_TRUE(w.contains(w.from));
  EXPECT_TRUE(w.contains(w.to - 1));
  EXPECT_FALSE(w.contains(w.to));
  EXPECT_FALSE(w.contains(w.from - 1));
  EXPECT_TRUE(w.contains(w.from + kSecondsPerDay));  // and on every day
  EXPECT_EQ(w.text(), "10:50-11:10");
  EXPECT_TRUE(w.overlaps({11 * 3600.0, 12 * 3600.0}));
  EXPECT_FALSE(w.overlaps({w.to, 12 * 3600.0}));  // touching is not overlapping
}
