// The executor of symbolic actions, in physics: an action that does not apply in the state it
// is given is our own bug, refused before the world moves.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "tmprl/check.hpp"
#include "tmprl/learning/executor.hpp"
#include "tmprl/learning/recording.hpp"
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

namespace {

// What an action left for the learner and the pictures: its outcome, the poses it recorded and
// its recording's frames and scans, as numbers to compare bit for bit.
std::vector<double> traceOf(const ActionOutcome& o, const world::Trajectory& poses, const Recording& rec) {
  std::vector<double> t{static_cast<double>(o.status), o.sim_time, o.reward, o.distance};
  for (const auto& s : poses) t.insert(t.end(), {s.t, s.pose.position.x(), s.pose.position.y(), s.pose.yaw});
  for (const auto& f : rec.frames)
    t.insert(t.end(), {f.t, f.pose.position.x(), f.pose.position.y(), f.pose.yaw});
  for (const auto& s : rec.scans) {
    t.push_back(s.t);
    t.insert(t.end(), s.ranges.begin(), s.ranges.end());
  }
  return t;
}

}  // namespace

// open_door waits in quiet time: the world jumps over it (to the recording's next frame at most),
// and the plan's outcomes, poses, frames and scans are those of the world that steps every wait.
TEST(Executor, AWaitJumpedOverIsTheWaitStepped) {
  const world::WorldSpec w = world::loadWorld(std::string(TMPRL_SOURCE_DATA_DIR) + "/worlds/small.yaml");
  const planning::SymbolicDomain domain(w);
  std::vector<double> traces[2];
  std::int64_t skipped[2] = {0, 0};
  for (int jumps = 0; jumps < 2; ++jumps) {
    for (bool recording : {false, true}) {
      sim::WorldConfig config;
      config.quiet_jumps = jumps == 1;
      sim::World world(w, 5, config);
      planning::MotionPlanner motion(w, 1);
      Executor exec(world, motion, domain);
      world::Trajectory poses;
      exec.record(&poses);
      Recorder recorder;
      if (recording) {
        exec.recordTo(&recorder);
        recorder.begin(world, "test");
      }
      planning::SymbolicState s = domain.initialState(w.landmarkIndex("west_end"));
      for (const char* name : {"approach(door_a)", "open_door(door_a)", "go_through(door_a)"}) {
        const auto a = domain.parseAction(name);
        ASSERT_TRUE(a.has_value()) << name;
        const ActionOutcome o = exec.execute(s, *a);
        ASSERT_TRUE(o.success()) << name;
        const std::vector<double> t = traceOf(o, poses, recorder.recording());
        traces[jumps].insert(traces[jumps].end(), t.begin(), t.end());
        s = *domain.apply(s, *a);
      }
      skipped[jumps] += world.stepsSkipped();
    }
  }
  EXPECT_EQ(skipped[0], 0);
  EXPECT_GT(skipped[1], 0) << "the waits were not jumped over";
  ASSERT_EQ(traces[0].size(), traces[1].size());
  EXPECT_EQ(std::memcmp(traces[0].data(), traces[1].data(), traces[0].size() * sizeof(double)), 0);
}
