// The carrot controller in tmprl's worlds, with physics in the loop, written with the kit.
#include <cstdlib>

#include "carrot_controller.hpp"
#include "tmprl/testing.hpp"

using namespace tmprl;
namespace kit = tmprl::testing;

class Carrot : public kit::WorldTest {
 protected:
  void SetUp() override { setenv("TMPRL_DATA_DIR", TMPRL_INSTALLED_DATA, 1); }
  planning::NavigatorConfig withCarrot() {
    planning::NavigatorConfig c;
    c.controller = std::make_shared<CarrotController>();
    return c;
  }
};

TEST_F(Carrot, DrivesFromTheCorridorIntoRoomBWithoutTouchingAWall) {
  load("small", 3);
  openAllDoors();
  clearRecording();
  const planning::NavResult r = navigate(goalAt("desk_b"), withCarrot());
  EXPECT_EQ(r.outcome, planning::NavOutcome::Reached);
  EXPECT_TRUE(kit::ReachesRegionWithin(*this, "room_b", 60.0));
  EXPECT_TRUE(kit::NeverTouchesWalls(*this));
}

TEST_F(Carrot, StopsBeforeTheClosedDoor) {
  load("small", 3);
  planning::NavGoal through = goalAt("desk_a");
  through.open = planning::DoorSet::allOpen(spec().doors.size());
  EXPECT_TRUE(kit::StopsBeforeClosedDoor(*this, navigate(through, withCarrot()), "door_a"));
}
