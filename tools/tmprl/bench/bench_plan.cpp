// bench plan: time per task-planner call for the native search and for clingo on the same
// problems (random seeded ρ tables and bounds on the office world), and their ratio. Both
// must give the same best quality; the figure `quality_mismatches` counts where they do not.
#include <chrono>
#include <cmath>

#include "bench/bench.hpp"
#include "tmprl/planning/task_planner.hpp"
#include "tmprl/seeds.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::cli {

nlohmann::json benchPlan(const BenchOptions& options) {
  using Clock = std::chrono::steady_clock;
  const world::WorldSpec world =
      world::loadWorld(world::resolveWorldPath(options.world.empty() ? "office" : options.world));
  const planning::SymbolicDomain domain(world);
  auto native = planning::makeNativePlanner(domain);
  auto clingo = planning::makeClingoPlanner(domain);
  Rng rng = seeds::bench(options.seed, "plan");

  // Problems: every landmark to a random room, with a random learned table.
  struct Problem {
    planning::PlanRequest request;
    planning::RhoTable table;
  };
  const int n = std::max(3, static_cast<int>(std::lround(12 * options.scale)));
  std::vector<Problem> problems(n);
  for (int i = 0; i < n; ++i) {
    Problem& p = problems[i];
    for (const auto& k : domain.allKeys())
      for (const auto& a : domain.actions())
        if (rng.uniform() < 0.2) p.table.set(k, a, -rng.uniform(0.5, 30.0));
    // Goals are regions a door opens onto: a region with neither door nor landmark can never
    // hold in(R) symbolically, since only approach and go_through change in(R).
    const int landmark = static_cast<int>(rng.below(world.landmarks.size()));
    int goal;
    do {
      const auto& door = world.doors[rng.below(world.doors.size())];
      goal = door.regions[rng.below(2)];
    } while (goal == world.landmarks[landmark].region);
    p.request.initial = domain.initialState(landmark);
    p.request.goal_region = goal;
    p.request.horizon = 12;
  }
  for (auto& p : problems) p.request.rho = &p.table;

  std::vector<double> native_q(n), clingo_q(n);
  std::vector<planning::PlanStatus> native_status(n);
  const int native_repeats = 200;
  auto t0 = Clock::now();
  for (int r = 0; r < native_repeats; ++r)
    for (int i = 0; i < n; ++i) {
      const auto r = native->plan(problems[i].request);
      native_q[i] = r.plan.quality;
      native_status[i] = r.status;
    }
  const double native_us =
      1e6 * std::chrono::duration<double>(Clock::now() - t0).count() / (native_repeats * n);

  int failures = 0;
  t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    const auto r = clingo->plan(problems[i].request);
    if (!r.found()) ++failures;
    if (r.status != native_status[i]) ++failures;
    clingo_q[i] = r.plan.quality;
  }
  const double clingo_us = 1e6 * std::chrono::duration<double>(Clock::now() - t0).count() / n;
  int mismatches = 0;
  for (int i = 0; i < n; ++i)
    if (std::abs(native_q[i] - clingo_q[i]) > 0.02) ++mismatches;
  return {{"world", world.name},
          {"problems", n},
          {"horizon", 12},
          {"native_us", native_us},
          {"clingo_us", clingo_us},
          {"speedup", clingo_us / native_us},
          {"speedup_target", 1000.0},
          {"quality_mismatches", mismatches},
          {"clingo_failures", failures}};
}

}  // namespace tmprl::cli
