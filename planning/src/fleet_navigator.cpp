#include "tmprl/planning/fleet_navigator.hpp"

#include <algorithm>
#include <stdexcept>

#include "navigation_run.hpp"
#include "traffic.hpp"

namespace tmprl::planning {

// A robot's goal in progress: the goal (the run keeps a reference to it), its run, and the steps
// until the run acts again; or its result, once it ended, until step() reports it.
struct FleetNavigator::Goal {
  NavGoal goal;
  std::unique_ptr<detail::NavigationRun> run;
  int wait = 0;
  std::optional<NavResult> result;
};

FleetNavigator::FleetNavigator(sim::World& world, MotionPlanner& planner, NavigatorConfig config)
    : world_(world), planner_(planner), traffic_(std::make_unique<detail::Traffic>()) {
  const int n = world.robotCount();
  for (int r = 0; r < n; ++r) {
    const world::RobotModel& model = world.spec().robotModel(r);
    NavigatorConfig c = config;
    c.pursuit.footprint_radius = model.footprint_radius;
    c.pursuit.desired_speed = std::min(c.pursuit.desired_speed, model.maxLinearSpeed());
    configs_.push_back(std::move(c));
  }
  traffic_->lanes.resize(n);
  goals_.resize(n);
}

FleetNavigator::~FleetNavigator() = default;

void FleetNavigator::start(int robot, const NavGoal& goal) {
  if (robot < 0 || robot >= world_.robotCount()) throw std::out_of_range("FleetNavigator: no such robot");
  if (goals_[robot])
    throw std::logic_error("FleetNavigator: robot " + world_.robotName(robot) + " is driving");
  auto g = std::make_unique<Goal>();
  g->goal = goal;
  g->run = std::make_unique<detail::NavigationRun>(world_, planner_, configs_[robot], g->goal,
                                                   goal.open ? *goal.open : openDoorsNow(world_), robot,
                                                   traffic_.get());
  g->result = g->run->begin();
  g->wait = g->run->stepsToWait();
  goals_[robot] = std::move(g);
}

bool FleetNavigator::driving(int robot) const {
  return goals_.at(robot) != nullptr;
}

bool FleetNavigator::driving() const {
  return std::any_of(goals_.begin(), goals_.end(), [](const auto& g) { return g != nullptr; });
}

std::vector<std::pair<int, NavResult>> FleetNavigator::step() {
  std::vector<std::pair<int, NavResult>> ended;
  for (std::size_t r = 0; r < goals_.size(); ++r) {
    Goal* g = goals_[r].get();
    if (!g || g->result || g->wait > 0) continue;
    g->result = g->run->act();
    g->wait = g->run->stepsToWait();
  }
  for (std::size_t r = 0; r < goals_.size(); ++r)
    if (goals_[r] && goals_[r]->result) {
      ended.emplace_back(static_cast<int>(r), *goals_[r]->result);
      goals_[r].reset();
    }
  world_.step();
  for (auto& g : goals_)
    if (g) {
      g->run->stepped();
      --g->wait;
    }
  return ended;
}

std::vector<std::optional<NavResult>> FleetNavigator::navigate(
    const std::vector<std::optional<NavGoal>>& goals) {
  std::vector<std::optional<NavResult>> results(goals_.size());
  for (std::size_t r = 0; r < goals.size() && r < goals_.size(); ++r)
    if (goals[r]) start(static_cast<int>(r), *goals[r]);
  while (driving())
    for (auto& [robot, result] : step()) results[robot] = std::move(result);
  return results;
}

}  // namespace tmprl::planning
