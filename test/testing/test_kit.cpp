// The testing kit's self-tests: a passing physics-in-the-loop test written with it, and a
// deliberately failing assertion that must draw its PNG and name it.
#include <filesystem>
#include <regex>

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

TEST_F(Kit, AFailingAssertionDrawsTheDriveAndNamesThePicture) {
  load("small", 3);
  stepFor(1.0);  // standing still in the corridor
  const ::testing::AssertionResult r = kit::ReachesRegionWithin(*this, "room_b", 5.0);
  ASSERT_FALSE(r);
  const std::string message = r.message();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(message, m, std::regex("drawn in (\\S+\\.png)"))) << message;
  EXPECT_TRUE(std::filesystem::exists(m[1].str())) << m[1];
  EXPECT_GT(std::filesystem::file_size(m[1].str()), 1000u);
  std::filesystem::remove(m[1].str());
}
