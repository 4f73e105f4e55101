#pragma once
// Times of day. A simulation starts at a time of day and its simulated seconds advance it;
// windows of the day say when a crowd walks or which open-time distribution a door follows.
// Written `HH:MM` or `HH:MM:SS` (24-hour; "24:00" is the end of the day).

#include <cstdint>
#include <optional>
#include <string>

namespace tmprl::world {

constexpr double kSecondsPerDay = 86400.0;
/// Whole seconds of a day and of a week, for unix times (dates, door-state traces).
constexpr std::int64_t kDaySeconds = 86400;
constexpr std::int64_t kWeekSeconds = 7 * kDaySeconds;
constexpr double kDefaultTimeOfDay = 9.0 * 3600.0;  ///< 09:00

/// Seconds since midnight for "HH:MM" or "HH:MM:SS" (00:00 to 24:00); nullopt when malformed.
std::optional<double> parseTimeOfDay(const std::string& text);
/// "HH:MM:SS" of a time, taken modulo a day (seconds are rounded down).
std::string formatTimeOfDay(double seconds);
/// A window's end point as written: "HH:MM" (or "HH:MM:SS" when it has seconds), "24:00" at
/// the end of the day; parseTimeOfDay reads it back exactly.
std::string formatClock(double seconds_of_day);
/// The time of day of an absolute time (seconds since the first midnight): [0, 86400).
double timeOfDay(double seconds);

/// Dates of the calendar (docs/deployment.md, "The calendar"): midnight UTC in unix seconds.
/// Unix midnight of "YYYY-MM-DD" (a real date of the proleptic Gregorian calendar); nullopt when
/// malformed or not a date.
std::optional<std::int64_t> parseDate(const std::string& text);
/// "YYYY-MM-DD" of the day that holds unix time `t`.
std::string formatDate(std::int64_t t);
/// The day of the week of unix time `t`: 0 Monday ... 6 Sunday.
int weekdayOf(std::int64_t t);
/// "mon" ... "sun" for 0 ... 6.
const char* weekdayName(int weekday);

/// A span of the day, [from, to), in seconds since midnight (0 <= from < to <= 86400).
struct TimeWindow {
  double from = 0.0;
  double to = kSecondsPerDay;
  /// Whether the window holds time of day `t` (taken modulo a day).
  bool contains(double t) const;
  bool overlaps(const TimeWindow& o) const { return from < o.to && o.from < to; }
  /// "10:50-11:10".
  std::string text() const;
};

}  // namespace tmprl::world
