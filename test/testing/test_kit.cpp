// The testing kit's self-tests: a passing physics-in-the-loop test written with it, and a
// deliberately failing assertion that must draw its PNG and name it.
#include <filesystem>
#include <regex>
#include <set>

#include "tmprl/testing.hpp"

using namespace tmprl;
namespace kit = tmprl::testing;

class Kit : public kit::WorldTest {};

TEST_F(Kit, NavigatesIntoARoomWithinTimeAndTouchesNothing) {
  load("small", 3);
  openAllDoors();
  clearRecording();
  const planning::NavResult r = navigate(goalAt("desk_b"));
  EXPECT_EQ(r.outcome, planning::NavOutcome::Reached);
  EXPECT_TRUE(kit::ReachesRegionWithin(*this, "room_b", 30.0));
  EXPECT_TRUE(kit::NeverTouchesWalls(*this));
  EXPECT_TRUE(kit::NeverInContact(*this));
}

TEST_F(Kit, StopsBeforeAClosedDoorAndExecutesPlans) {
  load("small", 3);
  planning::NavGoal through = goalAt("desk_a");
  through.open = planning::DoorSet::allOpen(spec().doors.size());  // plan as if door_a were open
  EXPECT_TRUE(kit::StopsBeforeClosedDoor(*this, navigate(through), "door_a"));
  load("small", 3);
  const double reward =
      executePlan({"approach(door_a)", "open_door(door_a)", "go_through(door_a)"}, "west_end");
  EXPECT_TRUE(kit::RewardAbove(*this, reward, -60.0));
  EXPECT_TRUE(kit::ReachesRegionWithin(*this, "room_a", 60.0));
}

namespace {
// A failed assertion's message names its picture, which exists and shows something.
void expectPictureNamed(const ::testing::AssertionResult& r) {
  ASSERT_FALSE(r);
  const std::string message = r.message();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(message, m, std::regex("drawn in (\\S+\\.png)"))) << message;
  EXPECT_TRUE(std::filesystem::exists(m[1].str())) << m[1];
  EXPECT_GT(std::filesystem::file_size(m[1].str()), 1000u);
  std::filesystem::remove(m[1].str());
}
}  // namespace

TEST_F(Kit, AFailingAssertionDrawsTheDriveAndNamesThePicture) {
  load("small", 3);
  stepFor(1.0);  // standing still in the corridor
  expectPictureNamed(kit::ReachesRegionWithin(*this, "room_b", 5.0));
}

TEST_F(Kit, EveryAssertionFailsWhenItsBehaviourIsBroken) {
  // Driving straight into the corridor's south wall for two seconds.
  load("small", 3);
  world().teleportRobot({{3.0, 1.0}, -1.5708});
  world().command(0.6, 0.0);
  stepFor(2.0);
  world().command(0.0, 0.0);
  expectPictureNamed(kit::NeverInContact(*this));
  expectPictureNamed(kit::NeverTouchesWalls(*this));
  // A goal reached through an open door is not one stopped before a closed door.
  load("small", 3);
  openAllDoors();
  const planning::NavResult reached = navigate(goalAt("desk_a"));
  ASSERT_EQ(reached.outcome, planning::NavOutcome::Reached);
  expectPictureNamed(kit::StopsBeforeClosedDoor(*this, reached, "door_a"));
  // door_b opens in N(60 s, 10 s): its plan's reward is well below -60.
  load("small", 3);
  const double reward =
      executePlan({"approach(door_b)", "open_door(door_b)", "go_through(door_b)"}, "west_end");
  expectPictureNamed(kit::RewardAbove(*this, reward, -40.0));
}

TEST_F(Kit, ContactsAreRecordedAtEveryPhysicsStep) {
  // A brush against the corridor's south wall (its face at y = 0.05), driven twice: by the kit,
  // and in a twin world checked at every step. The kit's recording holds every step in contact.
  auto drive = [](auto&& steps, sim::World& w) {
    w.teleportRobot({{3.0, 0.05 + 0.25 + 0.004}, -1.5708});  // 4 mm from the wall
    w.command(0.3, 0.0);
    steps(7);
    w.command(-0.5, 0.0);
    steps(30);
  };
  load("small", 3);
  clearRecording();
  drive([this](int n) { stepFor((n - 0.5) * world().dt()); }, world());
  std::set<double> recorded;
  for (const auto& [t, what] : recording().contacts) recorded.insert(t);

  const world::WorldSpec spec = world::loadWorld(world::resolveWorldPath("small"));
  sim::World twin(spec, 3);
  std::set<double> truth;
  drive(
      [&](int n) {
        for (int k = 0; k < n; ++k) {
          twin.step();
          if (twin.robotInContact()) truth.insert(twin.time());
        }
      },
      twin);
  ASSERT_FALSE(truth.empty()) << "the scenario must touch the wall";
  EXPECT_EQ(recorded, truth);
}
