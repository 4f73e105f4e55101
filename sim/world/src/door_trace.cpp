#include "tmprl/world/door_trace.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace tmprl::world {
namespace {

std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
  return a / b - ((a % b != 0) && ((a < 0) != (b < 0)));
}

}  // namespace

std::int64_t DoorTrace::firstMidnight() const {
  return floorDiv(times.front(), kDaySeconds) * kDaySeconds;
}

std::int64_t DoorTrace::wrapLength() const {
  const std::int64_t weeks = span() / kWeekSeconds;
  return weeks > 0 ? weeks * kWeekSeconds : (span() / kDaySeconds) * kDaySeconds;
}

double DoorTrace::wrapped(double unix_time) const {
  const double start = static_cast<double>(times.front()), length = static_cast<double>(wrapLength());
  return start + (unix_time - start) - length * std::floor((unix_time - start) / length);
}

int DoorTrace::stateAt(double unix_time) const {
  const double u = wrapped(unix_time);
  auto k = static_cast<std::size_t>(
      std::floor((u - static_cast<double>(times.front())) / static_cast<double>(period)));
  return states[std::min(k, states.size() - 1)];
}

double DoorTrace::nextAnswered(double unix_time) const {
  const double start = static_cast<double>(times.front()), step = static_cast<double>(period);
  const double u = wrapped(unix_time), length = static_cast<double>(wrapLength());
  const std::size_t n = std::min(states.size(), static_cast<std::size_t>(wrapLength() / period));
  const std::size_t k = std::min(n - 1, static_cast<std::size_t>(std::floor((u - start) / step)));
  if (states[k]) return unix_time;
  for (std::size_t j = k + 1; j < k + n; ++j) {
    const bool next_wrap = j >= n;  // the samples before k, one wrap later
    const std::size_t at = next_wrap ? j - n : j;
    if (states[at])
      return unix_time + (start + (next_wrap ? length : 0.0) + static_cast<double>(at) * step - u);
  }
  return std::numeric_limits<double>::infinity();
}

std::shared_ptr<const DoorTrace> readDoorTrace(const std::filesystem::path& file,
                                               std::vector<Diagnostic>& out) {
  const std::string name = file.string();
  auto fail = [&](int line, int col, const std::string& message) {
    out.push_back({{name, line, col}, message, ""});
    return nullptr;
  };
  std::string text;
  if (const std::string why = readInputFile(file, "door trace '" + name + "'", text); !why.empty())
    return fail(0, 0, why);
  auto trace = std::make_shared<DoorTrace>();
  trace->file = name;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto hash = line.find('#');
    const std::string body = line.substr(0, hash);
    const auto first = body.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    std::istringstream fields(body);
    long long t = 0;
    std::string state, extra;
    if (!(fields >> t >> state) || (fields >> extra))
      return fail(n, static_cast<int>(first) + 1, "expected 'unix_time state', two fields");
    if (state != "0" && state != "1") {
      const auto col = body.find(state, body.find_first_of(" \t", first));
      return fail(n, static_cast<int>(col) + 1,
                  "a state is 0 (nobody answers) or 1 (someone does), not '" + state + "'");
    }
    if (!trace->times.empty()) {
      const std::int64_t step = t - trace->times.back();
      if (step <= 0)
        return fail(n, static_cast<int>(first) + 1,
                    "time " + std::to_string(t) + " does not come after the line before");
      if (trace->times.size() == 1)
        trace->period = step;
      else if (step != trace->period)
        return fail(n, static_cast<int>(first) + 1,
                    "samples come every " + std::to_string(trace->period) + " s, but this one " +
                        std::to_string(step) + " s after the last");
    }
    trace->times.push_back(t);
    trace->states.push_back(state == "1" ? 1 : 0);
  }
  if (trace->times.size() < 2 || trace->span() < kDaySeconds)
    return fail(n > 0 ? n : 1, 1, "a trace must cover at least one day");
  return trace;
}

}  // namespace tmprl::world
