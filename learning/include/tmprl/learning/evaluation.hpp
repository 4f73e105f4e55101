#pragma once
// Measuring fixed plans in physics (the paper's Table 2): a plan's length in actions, its
// motion length as the motion planner measures it, and its execution time over many seeded
// executions from a start landmark.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tmprl/learning/executor.hpp"
#include "tmprl/world/clock.hpp"

namespace tmprl::learning {

struct PlanMeasurement {
  std::string plan;  ///< the action list, space-separated
  int actions = 0;
  double motion_length = 0.0;  ///< metres, sum over its navigation actions
  int executions = 0, successes = 0;
  double time_mean = 0.0, time_sd = 0.0;  ///< simulated seconds of the successful executions
  /// Mean over every execution of minus its reward, as an agent is rewarded: the simulated
  /// seconds, with a failed action's failure reward in place of its time.
  double cost_mean = 0.0;
  world::Trajectory first_drive;  ///< the first execution's poses
};

/// When a plan's executions start. On a calendar (doors that follow traces), execution e of E
/// starts at time_of_day + spread·((e + 1/2)/E − 1/2) on calendar day `day` (World::setDay) of a
/// calendar whose day 0 is `date` (unset: the world's own, WorldSpec::calendarOrigin).
struct MeasureClock {
  double time_of_day = world::kDefaultTimeOfDay;
  double spread = 0.0;
  std::optional<std::int64_t> date;
  int day = 0;
};

/// Executes `actions` (e.g. {"approach(door_top)", "open_door(door_top)", ...}) `executions`
/// times from `from_landmark`, each in a world reset with its own seed derived from `seed`.
/// Throws std::invalid_argument for an unknown or inapplicable action.
PlanMeasurement measurePlan(const world::WorldSpec& world, const std::vector<std::string>& actions,
                            const std::string& from_landmark, int executions, std::uint64_t seed,
                            const ExecutionParams& params = {},
                            double time_of_day = world::kDefaultTimeOfDay);
PlanMeasurement measurePlan(const world::WorldSpec& world, const std::vector<std::string>& actions,
                            const std::string& from_landmark, int executions, std::uint64_t seed,
                            const ExecutionParams& params, const MeasureClock& clock);
/// One plan at several clocks, in one world and with one motion planner built from `seed` (the
/// oracle of a calendar measures a day's windows so): clock k's executions are seeded from
/// clock_seeds[k], and every clock shares clocks.front().date. measurePlan is the case of one.
std::vector<PlanMeasurement> measurePlanAt(const world::WorldSpec& world,
                                           const std::vector<std::string>& actions,
                                           const std::string& from_landmark, int executions,
                                           std::uint64_t seed, const ExecutionParams& params,
                                           const std::vector<MeasureClock>& clocks,
                                           const std::vector<std::uint64_t>& clock_seeds);

}  // namespace tmprl::learning
