// The executor of symbolic actions, in physics: an action that does not apply in the state it
// is given is our own bug, refused before the world moves.
#include <gtest/gtest.h>

#include "tmprl/check.hpp"
#include "tmprl/learning/executor.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/world_loader.hpp"

using namespace tmprl;
using namespace tmprl::learning;

TEST(Executor, AnActionThatDoesNotApplyIsOurBugAndMovesNothing) {
  const world::WorldSpec w = world::loadWorld(std::string(TMPRL_SOURCE_DATA_DIR) + "/worlds/small.yaml");
  const planning::SymbolicDomain domain(w);
  sim::World world(w, 1);
  planning::MotionPlanner motion(w, 1);
  Executor exec(world, motion, domain);
  const planning::SymbolicState start = domain.initialState(w.landmarkIndex("west_end"));
  const auto through = domain.parseAction("go_through(door_a)");
  ASSERT_TRUE(through.has_value());
  ASSERT_FALSE(domain.apply(start, *through).has_value());  // not facing door_a, and it is closed
  try {
    exec.execute(start, *through);
    ADD_FAILURE() << "an inapplicable action was executed";
  } catch (const InternalError& e) {
    EXPECT_NE(std::string(e.what()).find("go_through(door_a) does not apply"), std::string::npos) << e.what();
  }
  EXPECT_EQ(world.steps(), 0);
  // The same action where it applies runs.
  const auto approach = domain.parseAction("approach(door_a)");
  const ActionOutcome o = exec.execute(start, *approach);
  EXPECT_TRUE(o.success());
  EXPECT_EQ(o.status, ActionStatus::Reached);
  EXPECT_GT(world.steps(), 0);
}
