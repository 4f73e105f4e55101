// R-learning (equation (1) of the paper) as RLearner reads it: updates against values worked
// out by hand, and the learned quality of a plan approaching its mean return.
#include <gtest/gtest.h>

#include <cmath>

#include "tmprl/check.hpp"
#include "tmprl/learning/r_learner.hpp"
#include "tmprl/rng.hpp"
#include "tmprl/world/world_loader.hpp"

using namespace tmprl;
using namespace tmprl::learning;

namespace {

struct Fixture {
  Fixture()
      : world(world::loadWorld(std::string(TMPRL_SOURCE_DATA_DIR) + "/worlds/small.yaml")), domain(world) {}
  world::WorldSpec world;
  planning::SymbolicDomain domain;
  Action act(const std::string& name) const { return *domain.parseAction(name); }
  StateKey key(const std::string& name) const { return *domain.parseKey(name); }
};

planning::RhoDefaults tpDefaults() {
  planning::RhoDefaults d;
  d.motion_distance = false;  // every default -1
  return d;
}

}  // namespace

TEST(RLearner, OneUpdateMatchesTheHandComputation) {
  Fixture f;
  RLearner l(f.domain, tpDefaults(), {0.1, 0.5});
  const StateKey s = f.key("near(west_end),in(corridor)"), s2 = f.key("near(door_a),in(corridor)");
  const Action a = f.act("approach(door_a)");
  EXPECT_DOUBLE_EQ(l.fact(s, a), -1.0);  // the default before any update
  EXPECT_FALSE(l.learned(s, a));

  // From R = 0, ρ = -1, with r = -4 into a state with nothing learned (M(s') = 0):
  //   R <- 0.9 * 0 + 0.1 * (-4 - (-1) + 0)   = -0.3
  //   ρ <- 0.5 * -1 + 0.5 * (-4 + 0 - 0)     = -2.5
  //   z  = ρ + R - M(s')                     = -2.8
  l.update(s, a, -4.0, s2, Successor::Continues, RLearner::Source::Execution);
  EXPECT_DOUBLE_EQ(l.R(s, a), -0.3);
  EXPECT_DOUBLE_EQ(l.gain(s, a), -2.5);
  EXPECT_DOUBLE_EQ(l.fact(s, a), -2.8);
  EXPECT_DOUBLE_EQ(*l.facts().find(s, a), -2.8);
  EXPECT_TRUE(l.executed(s, a));
  EXPECT_EQ(l.updates(s, a), 1);

  // A second transition, from s2, with r = -2, terminal:
  //   R2 <- 0.1 * (-2 + 1)  = -0.1,  ρ2 <- 0.5 * -1 + 0.5 * (-2 - 0) = -1.5,  z2 = -1.6
  const Action b = f.act("open_door(door_a)");
  l.update(s2, b, -2.0, s2, Successor::Terminal, RLearner::Source::Motion);
  EXPECT_DOUBLE_EQ(l.R(s2, b), -0.1);
  EXPECT_DOUBLE_EQ(l.gain(s2, b), -1.5);
  EXPECT_DOUBLE_EQ(l.fact(s2, b), -1.6);
  EXPECT_FALSE(l.executed(s2, b));
  // M(s2) = max(0, -0.1) = 0: the first fact is unchanged.
  EXPECT_DOUBLE_EQ(l.fact(s, a), -2.8);

  // Again from s with r = -4: M(s') = 0 still, and the ρ line uses R(s, a) = -0.3.
  //   R <- 0.9 * -0.3 + 0.1 * (-4 + 2.5) = -0.42,  ρ <- 0.5 * -2.5 + 0.5 * (-4 + 0.3) = -3.1
  l.update(s, a, -4.0, s2, Successor::Continues, RLearner::Source::Execution);
  EXPECT_NEAR(l.R(s, a), -0.42, 1e-12);
  EXPECT_NEAR(l.gain(s, a), -3.1, 1e-12);
  EXPECT_NEAR(l.fact(s, a), -3.52, 1e-12);
}

TEST(RLearner, AnUpdateIntoAStateWithValueUsesMOfTheSuccessorInAllThreeLines) {
  // Equation (1) with M(s') != 0: a rewarding action out of s' gives it a positive value first.
  Fixture f;
  RLearner l(f.domain, tpDefaults(), {0.1, 0.5});
  const StateKey s = f.key("near(west_end),in(corridor)"), s2 = f.key("near(door_a),in(corridor)");
  const Action a = f.act("approach(door_a)"), c = f.act("open_door(door_a)");
  // (s2, c), r = +10, terminal: R2 = 0.1 (10 + 1) = 1.1, ρ2 = 0.5 (-1) + 0.5 (10) = 4.5.
  l.update(s2, c, 10.0, s2, Successor::Terminal, RLearner::Source::Execution);
  ASSERT_DOUBLE_EQ(l.maxR(s2), 1.1);
  // (s, a), r = -4, into s2 with M(s2) = 1.1:
  //   R <- 0.9 * 0 + 0.1 * (-4 - (-1) + 1.1)   = -0.19
  //   ρ <- 0.5 * -1 + 0.5 * (-4 + 1.1 - 0)     = -1.95
  //   z  = ρ + R - M(s2)                       = -3.24
  l.update(s, a, -4.0, s2, Successor::Continues, RLearner::Source::Execution);
  EXPECT_NEAR(l.R(s, a), -0.19, 1e-12);
  EXPECT_NEAR(l.gain(s, a), -1.95, 1e-12);
  EXPECT_NEAR(l.fact(s, a), -3.24, 1e-12);
  // Learning more about s2 moves the fact of what leads into it: (s2, c) again with r = +10:
  //   R2 <- 0.9 * 1.1 + 0.1 * (10 - 4.5) = 1.54, so z(s, a) = -1.95 - 0.19 - 1.54 = -3.68.
  l.update(s2, c, 10.0, s2, Successor::Terminal, RLearner::Source::Execution);
  EXPECT_NEAR(l.maxR(s2), 1.54, 1e-12);
  EXPECT_NEAR(l.fact(s, a), -3.68, 1e-12);
  EXPECT_NEAR(*l.facts().find(s, a), -3.68, 1e-12) << "the planner's copy follows";
}

TEST(RLearner, AFactDependsOnTheSuccessorsRelativeValue) {
  Fixture f;
  RLearner l(f.domain, tpDefaults());
  const StateKey s = f.key("near(west_end),in(corridor)"), s2 = f.key("near(door_a),in(corridor)");
  const Action a = f.act("approach(door_a)"), b = f.act("open_door(door_a)");
  l.update(s, a, -4.0, s2, Successor::Continues, RLearner::Source::Execution);
  // A positive R at s2 raises M(s2), which lowers z(s, a) by as much.
  l.update(s2, b, 20.0, s2, Successor::Terminal, RLearner::Source::Execution);
  const double m = l.maxR(s2);
  EXPECT_GT(m, 0.0);
  EXPECT_NEAR(l.fact(s, a), l.gain(s, a) + l.R(s, a) - m, 1e-12);
  EXPECT_NEAR(*l.facts().find(s, a), l.fact(s, a), 1e-12);
}

TEST(RLearner, LearnedQualityApproachesAPlansMeanReturn) {
  Fixture f;
  // The three steps of corridor -> room_a through door_a, each with a noisy reward.
  const StateKey k0 = f.key("near(west_end),in(corridor)"), k1 = f.key("near(door_a),in(corridor)"),
                 k2 = f.key("near(door_a),in(room_a)");
  const Action a0 = f.act("approach(door_a)"), a1 = f.act("open_door(door_a)"),
               a2 = f.act("go_through(door_a)");
  const double means[3] = {-6.0, -20.0, -3.0};
  for (const bool motion_defaults : {true, false}) {
    planning::RhoDefaults d;
    d.motion_distance = motion_defaults;
    RLearner l(f.domain, d);
    Rng rng(11);
    double sum = 0.0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
      const double r0 = rng.normal(means[0], 1.0), r1 = rng.normal(means[1], 5.0),
                   r2 = rng.normal(means[2], 0.5);
      l.update(k0, a0, r0, k1, Successor::Continues, RLearner::Source::Execution);
      l.update(k1, a1, r1, k1, Successor::Continues, RLearner::Source::Execution);
      l.update(k1, a2, r2, k2, Successor::Terminal, RLearner::Source::Execution);
      if (i >= n / 2) sum += l.fact(k0, a0) + l.fact(k1, a1) + l.fact(k1, a2);
    }
    // Averaged over the second half the learned quality sits at the mean return, -29.
    EXPECT_NEAR(sum / (n / 2), means[0] + means[1] + means[2], 0.3) << "motion defaults " << motion_defaults;
  }
}

TEST(RLearner, DeterministicRewardsConvergeGeometrically) {
  Fixture f;
  RLearner l(f.domain, tpDefaults());
  const StateKey s = f.key("near(west_end),in(corridor)"), s2 = f.key("near(door_a),in(corridor)");
  const Action a = f.act("approach(door_a)");
  // z - r shrinks by (1 - alpha - beta) = 0.4 each update.
  double previous = std::abs(l.fact(s, a) - (-7.0));
  for (int i = 0; i < 10; ++i) {
    l.update(s, a, -7.0, s2, Successor::Terminal, RLearner::Source::Motion);
    const double err = std::abs(l.fact(s, a) - (-7.0));
    EXPECT_NEAR(err, 0.4 * previous, 1e-9);
    previous = err;
  }
  l.clear();
  EXPECT_FALSE(l.learned(s, a));
  EXPECT_DOUBLE_EQ(l.fact(s, a), -1.0);
  EXPECT_EQ(l.facts().size(), 0u);
}

TEST(RLearner, AKeyOutsideItsPackedFieldsIsOurBugAndSaysSo) {
  const world::WorldSpec w = world::loadWorld(std::string(TMPRL_SOURCE_DATA_DIR) + "/worlds/small.yaml");
  const planning::SymbolicDomain d(w);
  RLearner l(d, planning::RhoDefaults{});
  const Action a{planning::ActionType::Approach, 0};
  EXPECT_THROW(l.update({1 << 20, 0}, a, -1.0, {0, 0}, Successor::Terminal, RLearner::Source::Execution),
               InternalError);
  EXPECT_THROW(l.R({0, 0}, Action{planning::ActionType::Approach, 1 << 22}), InternalError);
  EXPECT_EQ(l.R({0, 0}, a), 0.0);
}
