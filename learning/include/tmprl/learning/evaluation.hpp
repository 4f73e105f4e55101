#pragma once
// Measuring fixed plans in physics (the paper's Table 2): a plan's length in actions, its
// motion length as the motion planner measures it, and its execution time over many seeded
// executions from a start landmark.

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

/// Executes `actions` (e.g. {"approach(door_top)", "open_door(door_top)", ...}) `executions`
/// times from `from_landmark`, each in a world reset with its own seed derived from `seed`.
/// Throws std::invalid_argument for an unknown or inapplicable action.
PlanMeasurement measurePlan(const world::WorldSpec& world, const std::vector<std::string>& actions,
                            const std::string& from_landmark, int executions, std::uint64_t seed,
                            const ExecutionParams& params = {},
                            double time_of_day = world::kDefaultTimeOfDay);

}  // namespace tmprl::learning
