#include "tmprl/world/clock.hpp"

#include <cmath>
#include <cstdio>

namespace tmprl::world {

std::optional<double> parseTimeOfDay(const std::string& text) {
  int h = -1, m = -1, s = 0, used = 0;
  if (std::sscanf(text.c_str(), "%2d:%2d%n", &h, &m, &used) != 2) return std::nullopt;
  if (text[used] == ':') {
    int more = 0;
    if (std::sscanf(text.c_str() + used, ":%2d%n", &s, &more) != 1) return std::nullopt;
    used += more;
  }
  if (static_cast<std::size_t>(used) != text.size()) return std::nullopt;
  if (h < 0 || m < 0 || m > 59 || s < 0 || s > 59) return std::nullopt;
  const double t = h * 3600.0 + m * 60.0 + s;
  if (t > kSecondsPerDay) return std::nullopt;
  return t;
}

double timeOfDay(double seconds) {
  const double t = std::fmod(seconds, kSecondsPerDay);
  return t < 0.0 ? t + kSecondsPerDay : t;
}

std::string formatTimeOfDay(double seconds) {
  const long t = static_cast<long>(std::floor(timeOfDay(seconds)));
  char buf[48];
  std::snprintf(buf, sizeof buf, "%02ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

bool TimeWindow::contains(double t) const {
  const double d = timeOfDay(t);
  return d >= from && d < to;
}

std::string formatClock(double s) {
  if (s >= kSecondsPerDay) return "24:00";
  const std::string full = formatTimeOfDay(s);
  return full.substr(6) == "00" ? full.substr(0, 5) : full;
}

namespace {
// Whole days since 1970-01-01 of unix time t (rounded down, also before 1970).
std::int64_t daysSinceEpoch(std::int64_t t) {
  return t >= 0 ? t / kDaySeconds : -((-t + kDaySeconds - 1) / kDaySeconds);
}
bool leap(int y) {
  return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
}
int daysIn(int y, int m) {
  static const int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && leap(y) ? 29 : kDays[m - 1];
}
int daysInYear(int y) {
  return leap(y) ? 366 : 365;
}
}  // namespace

std::optional<std::int64_t> parseDate(const std::string& text) {
  int y = 0, m = 0, d = 0, used = 0;
  if (text.size() != 10 || text[4] != '-' || text[7] != '-' ||
      std::sscanf(text.c_str(), "%4d-%2d-%2d%n", &y, &m, &d, &used) != 3 || used != 10)
    return std::nullopt;
  if (y < 1970 || m < 1 || m > 12 || d < 1 || d > daysIn(y, m)) return std::nullopt;
  std::int64_t days = d - 1;
  for (int k = 1970; k < y; ++k) days += daysInYear(k);
  for (int k = 1; k < m; ++k) days += daysIn(y, k);
  return days * kDaySeconds;
}

std::string formatDate(std::int64_t t) {
  std::int64_t days = daysSinceEpoch(t);
  int y = 1970, m = 1;
  for (; days < 0; days += daysInYear(y)) --y;  // before 1970: step back whole years
  for (; days >= daysInYear(y); ++y) days -= daysInYear(y);
  for (; days >= daysIn(y, m); ++m) days -= daysIn(y, m);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02d", y, m, static_cast<int>(days) + 1);
  return buf;
}

int weekdayOf(std::int64_t t) {
  // 1970-01-01 was a Thursday (3, counting Monday as 0).
  const std::int64_t w = (daysSinceEpoch(t) + 3) % 7;
  return static_cast<int>(w < 0 ? w + 7 : w);
}

const char* weekdayName(int weekday) {
  static const char* const kNames[] = {"mon", "tue", "wed", "thu", "fri", "sat", "sun"};
  return weekday >= 0 && weekday < 7 ? kNames[weekday] : "?";
}

std::string TimeWindow::text() const {
  return formatClock(from) + "-" + formatClock(to);
}

}  // namespace tmprl::world
