#include "tmprl/learning/evaluation.hpp"

#include <cmath>
#include <stdexcept>

#include "tmprl/learning/agent.hpp"
#include "tmprl/seeds.hpp"
#include "tmprl/sim/world.hpp"

namespace tmprl::learning {

PlanMeasurement measurePlan(const world::WorldSpec& world, const std::vector<std::string>& names,
                            const std::string& from_landmark, int executions, std::uint64_t seed,
                            const ExecutionParams& params, double time_of_day) {
  MeasureClock clock;
  clock.time_of_day = time_of_day;
  return measurePlan(world, names, from_landmark, executions, seed, params, clock);
}

PlanMeasurement measurePlan(const world::WorldSpec& world, const std::vector<std::string>& names,
                            const std::string& from_landmark, int executions, std::uint64_t seed,
                            const ExecutionParams& params, const MeasureClock& clock) {
  return measurePlanAt(world, names, from_landmark, executions, seed, params, {clock}, {seed}).front();
}

std::vector<PlanMeasurement> measurePlanAt(const world::WorldSpec& world,
                                           const std::vector<std::string>& names,
                                           const std::string& from_landmark, int executions,
                                           std::uint64_t seed, const ExecutionParams& params,
                                           const std::vector<MeasureClock>& clocks,
                                           const std::vector<std::uint64_t>& clock_seeds) {
  if (clocks.empty() || clock_seeds.size() != clocks.size())
    throw std::invalid_argument("measurePlanAt needs one seed per clock");
  const planning::SymbolicDomain domain(world);
  const int landmark = world.landmarkIndex(from_landmark);
  if (landmark < 0) throw std::invalid_argument("unknown landmark '" + from_landmark + "'");
  planning::Plan plan;
  for (const auto& n : names) {
    const auto a = domain.parseAction(n);
    if (!a) throw std::invalid_argument("unknown action '" + n + "'");
    plan.steps.push_back({{}, *a, 0.0});
  }
  planning::SymbolicState s = domain.initialState(landmark);
  for (const auto& step : plan.steps) {
    const auto next = domain.apply(s, step.action);
    if (!next)
      throw std::invalid_argument("action '" + domain.actionName(step.action) + "' cannot be executed there");
    s = *next;
  }
  planning::MotionPlanner motion(world, seeds::motion(seed));
  PlanMeasurement blank;
  blank.actions = static_cast<int>(plan.size());
  blank.plan = planning::planText(domain, plan);
  // Motion length, as Algorithm 1 evaluates the plan.
  blank.motion_length = planMotionLength(domain, motion, plan, domain.initialState(landmark));
  sim::WorldConfig config;
  config.date = clocks.front().date;  // one calendar for every clock
  sim::World w(world, seed, config);
  Executor executor(w, motion, domain, params);
  std::vector<PlanMeasurement> out;
  for (std::size_t k = 0; k < clocks.size(); ++k) {
    const MeasureClock& clock = clocks[k];
    PlanMeasurement m = blank;
    w.setDay(clock.day);
    std::vector<double> times;
    for (int e = 0; e < executions; ++e) {
      const double start = clock.time_of_day + clock.spread * ((e + 0.5) / executions - 0.5);
      w.reset(seeds::table2(clock_seeds[k], e), start);
      w.teleportRobot(world.landmarks[landmark].pose);
      world::Trajectory drive{{0.0, w.robotPose()}};
      executor.record(&drive);
      planning::SymbolicState st = domain.initialState(landmark);
      bool ok = true;
      for (const auto& step : plan.steps) {
        const ActionOutcome o = executor.execute(st, step.action);
        m.cost_mean -= o.reward / executions;
        ok = o.success();
        if (!ok) break;
        st = *domain.apply(st, step.action);
      }
      executor.record(nullptr);
      ++m.executions;
      if (e == 0) m.first_drive = drive;
      if (!ok) continue;
      ++m.successes;
      times.push_back(w.time());
    }
    for (double t : times) m.time_mean += t / times.size();
    for (double t : times) m.time_sd += (t - m.time_mean) * (t - m.time_mean);
    m.time_sd = times.size() > 1 ? std::sqrt(m.time_sd / (times.size() - 1)) : 0.0;
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace tmprl::learning
