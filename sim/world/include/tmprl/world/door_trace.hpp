#pragma once
// Door-state traces (docs/deployment.md, "Door-state traces"): a door driven by a record of
// whether someone answers it, minute by minute for weeks, as public long-term datasets record
// real office doors. A trace file is text, one sample per line: unix time (seconds, UTC) and
// state (1: someone answers, 0: nobody), separated by spaces or a tab, at one regular period.
// `#` starts a comment; blank lines are skipped.
//
//   auto trace = readDoorTrace("traces/office-1.txt", diagnostics);   // file:line:col errors
//   if (trace) trace->stateAt(unix_time);

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tmprl/world/clock.hpp"
#include "tmprl/world/diagnostics.hpp"

namespace tmprl::world {

struct DoorTrace {
  std::string file;                 ///< the file it was read from, as resolved
  std::vector<std::int64_t> times;  ///< unix seconds, increasing by `period`
  std::vector<std::uint8_t> states;
  std::int64_t period = 60;

  /// Midnight (UTC) at or before the first sample: where a world's calendar starts by default.
  std::int64_t firstMidnight() const;
  /// Seconds the trace covers: from its first sample to one period after its last.
  std::int64_t span() const { return times.back() + period - times.front(); }
  /// How far a time outside the trace is moved to fall in it: the whole weeks it covers, or its
  /// whole days when it covers less than a week.
  std::int64_t wrapLength() const;
  /// `unix_time` moved by whole wrap lengths into the trace's span.
  double wrapped(double unix_time) const;
  /// The state at `unix_time` (the sample at or before it, after wrapping).
  int stateAt(double unix_time) const;
  /// The first time at or after `unix_time` when the state is 1 (wrapping as needed); +inf if never.
  double nextAnswered(double unix_time) const;
};

/// Reads a trace. Returns null and appends diagnostics (file:line:col) when the file is
/// unreadable, a line does not parse, a time does not increase by the trace's period, a state
/// is neither 0 nor 1, or the trace covers less than one day.
std::shared_ptr<const DoorTrace> readDoorTrace(const std::filesystem::path& file,
                                               std::vector<Diagnostic>& out);

}  // namespace tmprl::world
