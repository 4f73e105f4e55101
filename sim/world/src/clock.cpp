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

std::string TimeWindow::text() const {
  return formatClock(from) + "-" + formatClock(to);
}

}  // namespace tmprl::world
