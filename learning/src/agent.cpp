#include "tmprl/learning/agent.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "tmprl/check.hpp"

namespace tmprl::learning {
namespace {
// An exploration plan is the best plan under every value times a factor from U(low, high).
constexpr double kPerturbLow = 0.5, kPerturbHigh = 1.5;
constexpr double kNoBound = -std::numeric_limits<double>::infinity();

planning::RhoDefaults defaultsFor(AgentKind kind, const AgentParams& p) {
  planning::RhoDefaults d;
  d.motion_distance = kind != AgentKind::TpRl;
  d.distance_scale = p.motion_units == MotionUnits::Seconds ? 1.0 / p.nominal_speed : 1.0;
  return d;
}
}  // namespace

const char* toString(AgentKind kind) {
  switch (kind) {
    case AgentKind::Tmp:
      return "tmp";
    case AgentKind::TpRl:
      return "tp-rl";
    case AgentKind::TmpRl:
      return "tmp-rl";
  }
  return "?";
}

std::optional<AgentKind> parseAgent(const std::string& name) {
  for (AgentKind k : {AgentKind::Tmp, AgentKind::TpRl, AgentKind::TmpRl})
    if (name == toString(k)) return k;
  return std::nullopt;
}

double navigationMotionLength(const planning::SymbolicDomain& domain, planning::MotionPlanner& motion,
                              const StateKey& from, const Action& action, const StateKey& to) {
  planning::DoorSet doors = planning::DoorSet::allClosed(domain.numDoors());
  if (action.type == planning::ActionType::GoThrough) doors.set(action.door, true);
  return motion.cost(domain.poseOf(from).position, domain.poseOf(to).position, doors);
}

double planMotionLength(const planning::SymbolicDomain& domain, planning::MotionPlanner& motion,
                        const planning::Plan& plan, const planning::SymbolicState& start) {
  double total = 0.0;
  planning::SymbolicState s = start;
  for (const auto& step : plan.steps) {
    const auto next = domain.apply(s, step.action);
    if (!next) break;
    if (step.action.isNavigation())
      total += navigationMotionLength(domain, motion, s.key(), step.action, next->key());
    s = *next;
  }
  return total;
}

const char* toString(MotionUnits units) {
  return units == MotionUnits::Metres ? "metres" : "seconds";
}

Agent::Agent(AgentKind kind, const planning::SymbolicDomain& domain, planning::TaskPlanner& planner,
             planning::MotionPlanner* motion, AgentParams params, Rng explore)
    : kind_(kind),
      domain_(domain),
      planner_(planner),
      motion_(motion),
      params_(params),
      explore_(explore),
      learners_(static_cast<std::size_t>(std::max(1, params.time_buckets)),
                RLearner(domain, defaultsFor(kind, params), params.learning)) {
  if (kind != AgentKind::TpRl && !motion)
    throw std::invalid_argument("tmp and tmp-rl agents need a motion planner");
  if (params.time_buckets < 1) throw std::invalid_argument("an agent needs at least one time bucket");
}

void Agent::setBucket(int bucket) {
  TMPRL_CHECK(bucket >= 0 && bucket < static_cast<int>(learners_.size()),
              "time bucket " + std::to_string(bucket) + " of " + std::to_string(learners_.size()));
  bucket_ = bucket;
}

double Agent::quality(const planning::Plan& plan) const {
  double q = 0.0;
  for (const auto& step : plan.steps) q += current().fact(step.key, step.action);
  return q;
}

planning::PlanResult Agent::search(const Task& task, double bound, Values values) {
  planning::PlanRequest req;
  req.initial = domain_.initialState(task.from_landmark);
  req.goal_region = task.goal_region;
  req.defaults = current().defaults();
  req.bound = bound;
  req.horizon = params_.horizon;
  planning::RhoTable perturbed;
  if (values == Values::Perturbed) {
    // Every value, learned or default, times a factor from U(low, high), in a fixed order.
    for (const StateKey& k : domain_.allKeys())
      for (const Action& a : domain_.actions())
        perturbed.set(k, a, current().fact(k, a) * explore_.uniform(kPerturbLow, kPerturbHigh));
    req.rho = &perturbed;
  } else {
    req.rho = &current().facts();
  }
  planning::PlanResult r = planner_.plan(req);
  // The plan's step values are the planner's view; report them under the real values.
  for (auto& step : r.plan.steps) step.rho = current().fact(step.key, step.action);
  r.plan.quality = quality(r.plan);
  return r;
}

void Agent::evaluateWithMotion(const planning::Plan& plan, const Task& task) {
  planning::SymbolicState s = domain_.initialState(task.from_landmark);
  const double scale = params_.motion_units == MotionUnits::Seconds ? 1.0 / params_.nominal_speed : 1.0;
  for (const auto& step : plan.steps) {
    const auto next = domain_.apply(s, step.action);
    if (!next) break;
    const StateKey from = s.key(), to = next->key();
    if (step.action.isNavigation() && !current().executed(from, step.action)) {
      const double length = navigationMotionLength(domain_, *motion_, from, step.action, to);
      const double reward = std::isfinite(length) ? -length * scale : params_.motion_failure_reward;
      current().update(from, step.action, reward, to, successor(next->in == task.goal_region),
                       RLearner::Source::Motion);
    }
    s = *next;
  }
}

EpisodePlan Agent::taskMotionPlan(const Task& task, double bound) {
  EpisodePlan out;
  double b = bound;
  for (; out.tmp_iterations < params_.max_tmp_iterations;) {
    ++out.tmp_iterations;
    // tmp explores here, in its only loop; the learners explore in the outer loop.
    const bool explore = kind_ == AgentKind::Tmp && explore_.uniform() < params_.epsilon;
    const planning::PlanResult r =
        search(task, explore ? kNoBound : b, explore ? Values::Perturbed : Values::Learned);
    if (!r.found()) {
      out.status = planning::toString(r.status);
      break;
    }
    evaluateWithMotion(r.plan, task);
    if (explore) continue;  // an exploration plan informs the values, not the bound
    out.plan = r.plan;
    b = quality(out.plan);
  }
  out.plan.quality = quality(out.plan);
  for (auto& step : out.plan.steps) step.rho = current().fact(step.key, step.action);
  return out;
}

EpisodePlan Agent::plan(const Task& task) {
  const auto slot = std::make_pair(task.name, bucket_);
  const auto inc = incumbent_.find(slot);
  if (kind_ == AgentKind::Tmp) {
    if (inc != incumbent_.end()) return {inc->second, false, 0, "fixed"};
    EpisodePlan ep = taskMotionPlan(task, kNoBound);
    incumbent_[slot] = ep.plan;
    return ep;
  }
  const bool have_incumbent = inc != incumbent_.end() && !inc->second.empty();
  const double bound = have_incumbent ? quality(inc->second) : kNoBound;
  EpisodePlan ep;
  if (explore_.uniform() < params_.epsilon) {
    const planning::PlanResult r = search(task, kNoBound, Values::Perturbed);
    ep.plan = r.plan;
    ep.explored = r.found();
    ep.status = planning::toString(r.status);
    if (ep.explored && kind_ == AgentKind::TmpRl) evaluateWithMotion(ep.plan, task);
  } else if (kind_ == AgentKind::TmpRl) {
    ep = taskMotionPlan(task, bound);
  } else {
    const planning::PlanResult r = search(task, bound, Values::Learned);
    ep.plan = r.plan;
    ep.status = planning::toString(r.status);
  }
  if (ep.plan.empty() && have_incumbent) {
    ep.plan = inc->second;  // nothing beats it: execute the incumbent again
    ep.status = "incumbent";
  }
  ep.plan.quality = quality(ep.plan);
  incumbent_[slot] = ep.plan;
  return ep;
}

void Agent::observe(const StateKey& s, const Action& a, double reward, const StateKey& next, Successor kind) {
  if (kind_ == AgentKind::Tmp) return;
  current().update(s, a, reward, next, kind, RLearner::Source::Execution);
}

void Agent::resetValues() {
  for (RLearner& l : learners_) l.clear();
  incumbent_.clear();
}

}  // namespace tmprl::learning
