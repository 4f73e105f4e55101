#include "tmprl/learning/summary.hpp"

#include "tmprl/learning/build_info.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace tmprl::learning {
namespace {

EpisodeStats episodeStats(int episode, const std::vector<const EpisodeRow*>& list) {
  EpisodeStats st;
  st.episode = episode;
  st.task = list.front()->task;
  st.runs = list.size();
  double mean = 0.0, time = 0.0;
  int successes = 0;
  for (const auto* r : list) {
    mean += r->reward;
    time += r->sim_time;
    successes += r->success;
    ++st.plans[r->plan];
  }
  mean /= list.size();
  double var = 0.0;
  for (const auto* r : list) var += (r->reward - mean) * (r->reward - mean);
  st.reward_mean = mean;
  st.reward_sd = list.size() > 1 ? std::sqrt(var / (list.size() - 1)) : 0.0;
  st.sim_time_mean = time / list.size();
  st.success_rate = static_cast<double>(successes) / list.size();
  return st;
}

SegmentStats segmentStats(const ScheduleItem& item, int first,
                          const std::map<int, std::vector<const EpisodeRow*>>& by_run) {
  SegmentStats seg;
  seg.task = item.task;
  seg.first_episode = first;
  seg.episodes = item.episodes;
  std::vector<double> conv;
  for (const auto& [run, list] : by_run) {
    std::vector<std::string> plans;
    for (const auto* r : list)
      if (r->episode >= first && r->episode < first + item.episodes) plans.push_back(r->plan);
    if (plans.empty()) continue;
    ++seg.runs;
    if (const auto e = convergence(plans, first)) {
      ++seg.runs_converged;
      conv.push_back(*e);
    }
  }
  if (conv.empty()) return seg;
  std::sort(conv.begin(), conv.end());
  double m = 0.0;
  for (double v : conv) m += v;
  seg.convergence_mean = m / conv.size();
  const std::size_t n = conv.size();
  seg.convergence_median = n % 2 ? conv[n / 2] : 0.5 * (conv[n / 2 - 1] + conv[n / 2]);
  return seg;
}

nlohmann::json buildJson() {
  nlohmann::json b = nlohmann::json::object();
  for (const auto& [name, value] : buildInfo()) b[name] = value;
  return b;
}

nlohmann::json optionalJson(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

}  // namespace

std::optional<int> convergence(const std::vector<std::string>& plans, int first_episode) {
  if (plans.empty()) return std::nullopt;
  std::size_t from = plans.size() - 1;
  while (from > 0 && plans[from - 1] == plans.back()) --from;
  const std::size_t run_length = plans.size() - from;
  if (run_length < std::min<std::size_t>(3, plans.size())) return std::nullopt;
  return first_episode + static_cast<int>(from);
}

ExperimentSummary summarize(const ExperimentConfig& c, const std::vector<EpisodeRow>& rows) {
  ExperimentSummary out;
  const auto schedule = c.effectiveSchedule();
  for (int i = 0; i < static_cast<int>(c.agents.size()); ++i) {
    AgentSummary agent;
    agent.agent = c.agentName(i);
    std::map<int, std::vector<const EpisodeRow*>> by_episode, by_run;
    for (const auto& r : rows)
      if (r.agent == agent.agent) {
        by_episode[r.episode].push_back(&r);
        by_run[r.run].push_back(&r);
      }
    for (const auto& [e, list] : by_episode) agent.episodes.push_back(episodeStats(e, list));
    int first = 0;
    for (const auto& item : c.deployment.enabled ? std::vector<ScheduleItem>{} : schedule) {
      agent.segments.push_back(segmentStats(item, first, by_run));
      first += item.episodes;
    }
    out.agents.push_back(std::move(agent));
  }
  return out;
}

std::string summaryJson(const ExperimentConfig& c, const ExperimentSummary& summary) {
  nlohmann::json agents = nlohmann::json::object();
  for (const auto& a : summary.agents) {
    nlohmann::json episodes = nlohmann::json::array();
    for (const auto& e : a.episodes)
      episodes.push_back({{"episode", e.episode},
                          {"task", e.task},
                          {"runs", e.runs},
                          {"reward_mean", e.reward_mean},
                          {"reward_sd", e.reward_sd},
                          {"sim_time_mean", e.sim_time_mean},
                          {"success_rate", e.success_rate},
                          {"plans", e.plans}});
    nlohmann::json segments = nlohmann::json::array();
    for (const auto& s : a.segments)
      segments.push_back({{"task", s.task},
                          {"first_episode", s.first_episode},
                          {"episodes", s.episodes},
                          {"runs", s.runs},
                          {"runs_converged", s.runs_converged},
                          {"convergence_episode_mean", optionalJson(s.convergence_mean)},
                          {"convergence_episode_median", optionalJson(s.convergence_median)}});
    agents[a.agent] = {{"episodes", episodes}, {"segments", segments}};
  }
  const nlohmann::json j = {{"world", c.world},
                            {"runs", c.runs},
                            {"episodes_per_run", c.episodesPerRun()},
                            {"seed", c.seed},
                            {"motion_units", toString(c.agent.motion_units)},
                            {"alpha", c.agent.learning.alpha},
                            {"beta", c.agent.learning.beta},
                            {"epsilon", c.agent.epsilon},
                            {"convergence",
                             "first episode from which a run's executed plan never changes again within the "
                             "task segment, provided it "
                             "holds for at least the segment's last min(3, length) episodes"},
                            {"agents", agents},
                            {"build", buildJson()}};
  return j.dump(2) + "\n";
}

}  // namespace tmprl::learning
