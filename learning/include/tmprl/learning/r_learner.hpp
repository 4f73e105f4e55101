#pragma once
// RLearner: R-learning over the symbolic domain's state keys, equation (1) of the paper.
//
// For a transition (s, a, r, s'), with M(x) = max_a' R(x, a') (unseen entries count as 0, and
// M(s') = 0 when s' ends the plan):
//
//   R(s, a)  <-α-  r - ρ(s, a) + M(s')                    (α = 0.1)
//   ρ(s, a)  <-β-  r + M(s') - R(s, a)                    (β = 0.5)
//
// where x <-λ- y is x = (1 - λ) x + λ y. ρ is kept per state and action (the ρ^a(s) of
// Algorithms 1 and 2), starting at the planner's default for (s, a), and R at 0. The update
// uses the values from before the transition for both lines. R-learning moves its gain only on
// greedy steps, where the paper's max_a R(s, a) is the taken action's own R(s, a); with one
// gain per action every step is greedy for its own gain, so the ρ line reads R(s, a).
//
// The fact the task planner receives for (s, a) is the one-step reward these values imply,
//
//   z(s, a) = ρ(s, a) + R(s, a) - M(s'),
//
// (the Bellman relation R = r - ρ + M(s') solved for r). Both lines of (1) leave
// ρ + R - r - M(s') shrinking by a factor (1 - α - β) per update, so z(s, a) converges to the
// mean reward of a in s and the quality Σ z over a plan to the plan's mean return, whatever the
// defaults ρ started from. Before any update z is the default. docs/learning.md has the
// derivation. Each entry also remembers whether it was learned from execution, so that motion
// costs never overwrite what the robot has experienced.

#include <unordered_map>

#include "tmprl/planning/task_planner.hpp"

namespace tmprl::learning {

using planning::Action;
using planning::StateKey;

struct LearningParams {
  double alpha = 0.1;
  double beta = 0.5;
};

/// Whether s' of a transition ends the plan (the goal, a failure, the plan's last action); then
/// M(s') counts as 0.
enum class Successor { Continues, Terminal };
inline Successor successor(bool terminal) {
  return terminal ? Successor::Terminal : Successor::Continues;
}

class RLearner {
 public:
  RLearner(const planning::SymbolicDomain& domain, planning::RhoDefaults defaults,
           LearningParams params = {});

  enum class Source { Motion, Execution };
  /// One transition (s, a, reward, s').
  void update(const StateKey& s, const Action& a, double reward, const StateKey& next, Successor kind,
              Source source);

  double R(const StateKey& s, const Action& a) const;
  /// ρ^a(s): the learned gain, or the default before any update.
  double gain(const StateKey& s, const Action& a) const;
  /// max over actions of R(s, ·), unseen entries counting as 0.
  double maxR(const StateKey& s) const;
  /// The fact z(s, a) sent to the planner (the default before any update).
  double fact(const StateKey& s, const Action& a) const;
  bool learned(const StateKey& s, const Action& a) const;
  bool executed(const StateKey& s, const Action& a) const;
  int updates(const StateKey& s, const Action& a) const;

  /// Every learned fact, for PlanRequest::rho.
  const planning::RhoTable& facts() const { return facts_; }
  const planning::RhoDefaults& defaults() const { return defaults_; }
  const LearningParams& params() const { return params_; }
  /// Forgets everything (the values return to the defaults).
  void clear();

 private:
  struct Entry {
    StateKey key;
    Action action;
    double R = 0.0;
    double rho = 0.0;
    StateKey next;
    bool terminal = true;
    bool executed = false;
    int updates = 0;
  };
  static std::uint64_t pack(const StateKey& s, const Action& a);
  static std::uint64_t packKey(const StateKey& s);
  void refreshFact(const Entry& e);

  const planning::SymbolicDomain* domain_;
  planning::RhoDefaults defaults_;
  LearningParams params_;
  std::unordered_map<std::uint64_t, Entry> entries_;
  std::unordered_map<std::uint64_t, std::vector<std::uint64_t>> by_state_;  // key of s -> its entries
  std::unordered_map<std::uint64_t, std::vector<std::uint64_t>> by_next_;   // key of s' -> entries into it
  planning::RhoTable facts_;
};

}  // namespace tmprl::learning
