#include "tmprl/learning/deployment.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <set>
#include <thread>

#include "files.hpp"
#include "tmprl/learning/evaluation.hpp"
#include "tmprl/seeds.hpp"

namespace tmprl::learning {

std::vector<world::TimeWindow> changeWindows(const world::WorldSpec& spec, double from, double to) {
  std::set<double> cuts{from, to};
  auto add = [&](const world::TimeWindow& w) {
    for (double t : {w.from, w.to})
      if (t > from && t < to) cuts.insert(t);
  };
  for (const auto& d : spec.doors)
    for (const auto& w : d.open_windows) add(w.window);
  for (const auto& c : spec.crowds)
    for (const auto& w : c.active) add(w);
  for (const auto& p : spec.people)
    for (const auto& w : p.active) add(w);
  std::vector<world::TimeWindow> out;
  for (auto it = cuts.begin(); std::next(it) != cuts.end(); ++it) out.push_back({*it, *std::next(it)});
  return out;
}

std::vector<std::string> planThroughDoors(const std::vector<std::string>& doors) {
  std::vector<std::string> actions;
  for (const auto& d : doors)
    for (const char* a : {"approach", "open_door", "go_through"})
      actions.push_back(fmt::format("{}({})", a, d));
  return actions;
}

std::vector<OracleRow> measureOracle(const ExperimentConfig& c, const world::WorldSpec& spec, int threads) {
  const Deployment& d = c.deployment;
  const auto windows = changeWindows(spec, d.day_start, d.day_end);
  struct Cell {
    const DeploymentTask* task;
    std::size_t window, plan;
  };
  std::vector<Cell> cells;
  for (const auto& t : d.tasks)
    for (std::size_t w = 0; w < windows.size(); ++w)
      for (std::size_t p = 0; p < t.plans.size(); ++p) cells.push_back({&t, w, p});
  std::vector<OracleRow> rows(cells.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < cells.size();) {
      const Cell& cell = cells[i];
      const TaskSpec& task = c.tasks[cell.task->task];
      const world::TimeWindow& w = windows[cell.window];
      // Executions start in the middle of the window, each with its own seeded world.
      const std::uint64_t seed = seeds::oracle(c.seed, task.name, static_cast<int>(cell.window));
      const auto m = measurePlan(spec, planThroughDoors(cell.task->plans[cell.plan]), task.from,
                                 d.oracle_executions, seed, c.execution, 0.5 * (w.from + w.to));
      rows[i] = {task.name, w, m.plan, m.executions, m.successes, m.cost_mean, m.time_mean, false};
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  // The oracle plan of each task and window: the least mean cost (the first listed on a tie).
  for (std::size_t i = 0; i < rows.size();) {
    std::size_t end = i, best = i;
    while (end < rows.size() && rows[end].task == rows[i].task &&
           rows[end].window.from == rows[i].window.from) {
      if (rows[end].cost_mean < rows[best].cost_mean) best = end;
      ++end;
    }
    rows[best].best = true;
    i = end;
  }
  return rows;
}

std::string oracleCsvHeader() {
  return "task,from,to,plan,executions,successes,cost_mean,time_mean,best";
}

void writeOracleCsv(const std::string& file, const std::vector<OracleRow>& rows) {
  std::string text = oracleCsvHeader() + "\n";
  for (const auto& r : rows)
    text += fmt::format("{},{},{},{},{},{},{:.4f},{:.4f},{}\n", r.task, world::formatClock(r.window.from),
                        world::formatClock(r.window.to), r.plan, r.executions, r.successes, r.cost_mean,
                        r.time_mean, r.best ? 1 : 0);
  writeAtomically(file, text);
}

}  // namespace tmprl::learning
