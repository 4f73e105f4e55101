#pragma once
// The three agents of section 5, over one symbolic domain:
//
//   tmp     (PETLON-like) Algorithm 1 alone: task plans refined by motion-plan costs until no
//           plan beats the last one's quality; that plan is executed in every episode and
//           nothing is learned from execution.
//   tp-rl   (PEORL-like) Algorithm 2 with plain task planning at its line 4: no motion planner,
//           every default ρ is -1, values are learned from execution only.
//   tmp-rl  Algorithm 2 with Algorithm 1 at its line 4: motion costs seed the values that
//           execution then corrects.
//
// The quality bound: each episode asks for a plan whose quality (under the values learned so
// far) beats the quality of the incumbent plan, the one executed last; if none does, the
// incumbent is executed again. With probability ε a planning call instead evaluates an
// exploration plan: the best plan under the values each multiplied by a factor drawn from
// U(0.5, 1.5). docs/learning.md has the details.

#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tmprl/learning/fremen.hpp"
#include "tmprl/learning/r_learner.hpp"
#include "tmprl/planning/motion_planner.hpp"
#include "tmprl/rng.hpp"

namespace tmprl::learning {

enum class AgentKind { Tmp, TpRl, TmpRl };
const char* toString(AgentKind kind);
/// "tmp", "tp-rl" or "tmp-rl"; nullopt otherwise.
std::optional<AgentKind> parseAgent(const std::string& name);

/// How motion-plan costs become rewards: minus metres (the paper: one scale with execution
/// seconds), or minus seconds at the robot's nominal speed.
enum class MotionUnits { Metres, Seconds };
const char* toString(MotionUnits units);

struct AgentParams {
  LearningParams learning;
  double epsilon = 0.1;
  int horizon = 15;
  MotionUnits motion_units = MotionUnits::Metres;
  double nominal_speed = 1.0;             ///< m/s, for MotionUnits::Seconds
  double motion_failure_reward = -1.0e4;  ///< stands in for the paper's -inf of a failed motion plan
  int max_tmp_iterations = 100;
  /// Slices of the day the values are kept by (docs/deployment.md): each bucket has its own
  /// learner and incumbents, and an episode plans and learns in the bucket it starts in. 1 is
  /// the paper's agent.
  int time_buckets = 1;
  /// tmp-rl-fremen (docs/deployment.md, "A learner that knows time repeats"): the order n of a
  /// FreMEn model per door of whether someone answers it, from which open_door's value comes at
  /// the moment of planning; 0: open_door's learned value, as every other agent.
  int door_model_order = 0;
  /// s: an open_door that opened this soon counts as answered in the door's model.
  double answered_within = 30.0;
};

/// The motion length of one navigation action as Algorithm 1 evaluates it: approach(D) with
/// every door closed (it stays within connected regions), go_through(D) with D open; from f(s)
/// to f(s'). +inf when the motion planner finds no path.
double navigationMotionLength(const planning::SymbolicDomain& domain, planning::MotionPlanner& motion,
                              const StateKey& from, const Action& action, const StateKey& to);

/// The motion length of a plan from `start`: navigationMotionLength summed over its navigation
/// actions, in order, up to the first action that does not apply.
double planMotionLength(const planning::SymbolicDomain& domain, planning::MotionPlanner& motion,
                        const planning::Plan& plan, const planning::SymbolicState& start);

struct Task {
  std::string name;
  int from_landmark = -1;
  int goal_region = -1;
};

struct EpisodePlan {
  planning::Plan plan;     ///< empty when no plan reaches the goal
  bool explored = false;   ///< an exploration plan
  int tmp_iterations = 0;  ///< Algorithm 1 iterations this episode
  std::string status;      ///< what planning ended with
};

class Agent {
 public:
  /// `motion` may be null for tp-rl; tmp and tmp-rl need it.
  Agent(AgentKind kind, const planning::SymbolicDomain& domain, planning::TaskPlanner& planner,
        planning::MotionPlanner* motion, AgentParams params, Rng explore);

  AgentKind kind() const { return kind_; }
  /// Line 4 of Algorithm 2 (or, for tmp, the plan of its single Algorithm 1 run).
  EpisodePlan plan(const Task& task);
  /// One executed transition (the outer loop's learning; tmp learns nothing from execution).
  void observe(const StateKey& s, const Action& a, double reward, const StateKey& next, Successor kind);
  /// A task switch without keeping values: everything learned is forgotten.
  void resetValues();

  /// The bucket of the day that the next episodes plan and learn in (0 <= b < time_buckets).
  void setBucket(int bucket);
  int bucket() const { return bucket_; }
  /// The values of the current bucket.
  const RLearner& learner() const { return learners_[bucket_]; }
  /// The quality of a plan under the current values.
  double quality(const planning::Plan& plan) const;
  /// The value the planner gets for (s, a): the learned fact, or for open_door with a door model
  /// that has samples, the expected reward with the answer probability p drawn for the plan
  /// (setClock):  p r̄_answered + (1 − p) r̄_unanswered,  each the mean reward observed in that
  /// case (until it has been: the planner's default for open_door, and the learned fact).
  double value(const StateKey& s, const Action& a) const;

  /// Door models (door_model_order > 0): the unix time that the next plan is made for. Each door's
  /// answer probability for that plan is drawn from Beta(1 + n p(t), 1 + n (1 − p(t))), with p(t)
  /// its FreMEn prediction and n its samples (Thompson sampling: a door the robot knows little
  /// about is tried now and then, one it knows well is planned by its prediction).
  void setClock(double unix_time);
  /// An executed open_door: asked at `unix_time`, waited `wait` s, opened or not, its reward.
  /// Answered when it opened within answered_within. Nothing without door models.
  void observeDoor(int door, double unix_time, double wait, bool opened, double reward);
  /// The door's model, or null without door models.
  const FremenModel* doorModel(int door) const;

 private:
  /// Which values a search plans with: the learned ones, or each times a random factor.
  enum class Values { Learned, Perturbed };
  planning::PlanResult search(const Task& task, double bound, Values values);
  EpisodePlan taskMotionPlan(const Task& task, double bound);  // Algorithm 1
  void evaluateWithMotion(const planning::Plan& plan, const Task& task);

  AgentKind kind_;
  const planning::SymbolicDomain& domain_;
  planning::TaskPlanner& planner_;
  planning::MotionPlanner* motion_;
  AgentParams params_;
  Rng explore_;
  RLearner& current() { return learners_[bucket_]; }
  const RLearner& current() const { return learners_[bucket_]; }
  std::vector<RLearner> learners_;  // per bucket
  int bucket_ = 0;
  std::map<std::pair<std::string, int>, planning::Plan> incumbent_;  // per task and bucket
  // Door models (tmp-rl-fremen): per door, its FreMEn model and the rewards of open_door when it
  // was answered ([1]) and when not ([0]).
  struct DoorModel {
    FremenModel answers;
    double reward_sum[2] = {0.0, 0.0};
    int count[2] = {0, 0};
    double drawn = 0.5;  // the answer probability that the current plan is made with
  };
  std::vector<DoorModel> door_models_;
};

}  // namespace tmprl::learning
