#include "tmprl/learning/evaluation.hpp"

#include <cmath>
#include <stdexcept>

#include "tmprl/learning/agent.hpp"
#include "tmprl/sim/world.hpp"

namespace tmprl::learning {

PlanMeasurement measurePlan(const world::WorldSpec& world, const std::vector<std::string>& names,
                            const std::string& from_landmark, int executions, std::uint64_t seed,
                            const ExecutionParams& params) {
  const planning::SymbolicDomain domain(world);
  const int landmark = world.landmarkIndex(from_landmark);
  if (landmark < 0) throw std::invalid_argument("unknown landmark '" + from_landmark + "'");
  std::vector<planning::Action> plan;
  for (const auto& n : names) {
    const auto a = domain.parseAction(n);
    if (!a) throw std::invalid_argument("unknown action '" + n + "'");
    plan.push_back(*a);
  }
  planning::MotionPlanner motion(world, sim::deriveSeed(seed, "motion"));
  PlanMeasurement m;
  m.actions = static_cast<int>(plan.size());
  // Motion length, as Algorithm 1 evaluates the plan, and the plan's applicability.
  planning::SymbolicState s = domain.initialState(landmark);
  for (const auto& a : plan) {
    m.plan += (m.plan.empty() ? "" : " ") + domain.actionName(a);
    const auto next = domain.apply(s, a);
    if (!next) throw std::invalid_argument("action '" + domain.actionName(a) + "' cannot be executed there");
    if (a.isNavigation()) m.motion_length += navigationMotionLength(domain, motion, s.key(), a, next->key());
    s = *next;
  }
  sim::World w(world, seed);
  Executor executor(w, motion, domain, params);
  std::vector<double> times;
  for (int e = 0; e < executions; ++e) {
    w.reset(sim::deriveSeed(sim::deriveSeed(seed, "table2"), static_cast<std::uint64_t>(e)));
    w.teleportRobot(world.landmarks[landmark].pose);
    std::vector<planning::TrajectorySample> drive{{0.0, w.robotPose()}};
    executor.record(&drive);
    planning::SymbolicState st = domain.initialState(landmark);
    bool ok = true;
    for (const auto& a : plan) {
      ok = executor.execute(st, a).success;
      if (!ok) break;
      st = *domain.apply(st, a);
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
  return m;
}

}  // namespace tmprl::learning
