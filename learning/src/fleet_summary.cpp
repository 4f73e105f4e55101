#include "fleet_summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <tuple>

namespace tmprl::learning {

FleetEpisodeRow parseFleetCsv(const std::string& line) {
  const std::vector<std::string> f = splitCsvLine(line);
  if (f.size() != 15) throw std::runtime_error("malformed fleet.csv row: " + line);
  FleetEpisodeRow r;
  try {
    r.agent = f[0];
    r.run = std::stoi(f[1]);
    r.episode = std::stoi(f[2]);
    r.robot = f[3];
    r.learner = std::stoi(f[4]);
    r.free_from = std::stod(f[5]);
    r.taken = std::stod(f[6]);
    r.start_wait = std::stod(f[7]);
    r.held = std::stod(f[8]);
    r.gave_way = std::stoi(f[9]);
    r.giving_way = std::stod(f[10]);
    // f[11], the conflict, is their sum
    r.synergies = std::stoi(f[12]);
    r.touches_driven = std::stoi(f[13]);
    r.touches_taken = std::stoi(f[14]);
  } catch (const std::logic_error&) {
    throw std::runtime_error("bad number in fleet.csv row: " + line);
  }
  return r;
}

namespace {

// One (run, day) of one agent: the sums over its episodes.
struct Day {
  double first_start = 1e300, last_end = -1e300;
  double task_time = 0.0, conflict = 0.0, start_wait = 0.0, held = 0.0, giving_way = 0.0;
  int episodes = 0, synergies = 0, gave_way = 0, touches_driven = 0, touches_taken = 0;
};

}  // namespace

nlohmann::json fleetSummaryJson(const ExperimentConfig& c, const std::vector<EpisodeRow>& episodes,
                                const std::vector<FleetEpisodeRow>& fleet) {
  std::map<std::tuple<std::string, int, int>, const FleetEpisodeRow*> by_episode;
  for (const auto& f : fleet) by_episode[{f.agent, f.run, f.episode}] = &f;
  std::map<std::string, std::map<std::pair<int, int>, Day>> days;  // agent -> (run, day) -> sums
  for (const auto& e : episodes) {
    const auto it = by_episode.find({e.agent, e.run, e.episode});
    if (it == by_episode.end())
      throw std::runtime_error(
          fmt::format("fleet.csv has no row for {} run {} episode {}", e.agent, e.run, e.episode));
    const FleetEpisodeRow& f = *it->second;
    Day& d = days[e.agent][{e.run, e.day}];
    d.first_start = std::min(d.first_start, e.time_of_day);
    d.last_end = std::max(d.last_end, e.time_of_day + e.sim_time);
    d.task_time += e.sim_time;
    d.conflict += f.conflict();
    d.start_wait += f.start_wait;
    d.held += f.held;
    d.giving_way += f.giving_way;
    ++d.episodes;
    d.synergies += f.synergies;
    d.gave_way += f.gave_way;
    d.touches_driven += f.touches_driven;
    d.touches_taken += f.touches_taken;
  }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [agent, of] : days) {
    const double n = static_cast<double>(of.size());
    auto mean = [&](auto field) {
      double s = 0.0;
      for (const auto& [key, d] : of) s += static_cast<double>(field(d));
      return s / n;
    };
    int driven = 0, taken = 0;
    for (const auto& [key, d] : of) {
      driven += d.touches_driven;
      taken += d.touches_taken;
    }
    out[agent] = {{"robots", c.deployment.robots},
                  {"run_days", of.size()},
                  {"episodes_per_day", mean([](const Day& d) { return d.episodes; })},
                  {"makespan_s", mean([](const Day& d) { return d.last_end - d.first_start; })},
                  {"task_time_sum_s", mean([](const Day& d) { return d.task_time; })},
                  {"conflict_s", mean([](const Day& d) { return d.conflict; })},
                  {"start_wait_s", mean([](const Day& d) { return d.start_wait; })},
                  {"held_s", mean([](const Day& d) { return d.held; })},
                  {"giving_way_s", mean([](const Day& d) { return d.giving_way; })},
                  {"gave_way", mean([](const Day& d) { return d.gave_way; })},
                  {"synergies", mean([](const Day& d) { return d.synergies; })},
                  {"touches_driven_total", driven},
                  {"touches_taken_total", taken}};
  }
  return out;
}

}  // namespace tmprl::learning
