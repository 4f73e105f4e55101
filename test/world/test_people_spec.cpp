// The parts of a world that change over the day, as loaded: door windows, people, crowds and
// their exits, and the world writer's round trip of them.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "support/test_helpers.hpp"
#include "tmprl/world/world_loader.hpp"
#include "tmprl/world/world_writer.hpp"

using namespace tmprl::world;
namespace fs = std::filesystem;

namespace {
double at(const char* hhmm) {
  return *parseTimeOfDay(hhmm);
}
}  // namespace

TEST(DayWorld, DoorsFollowTheWindowThatHoldsTheRequest) {
  const WorldSpec w = loadWorld(tmprl::test::worldPath("office-day"));
  const DoorSpec& top = w.doors[w.doorIndex("door_top")];
  EXPECT_EQ(top.openTimeAt(at("09:00"), 0).mean, 20.0);
  EXPECT_EQ(top.openTimeAt(at("12:00"), 0).mean, 90.0);  // the window holds its start
  EXPECT_EQ(top.openTimeAt(at("12:59"), 0).stddev, 30.0);
  EXPECT_EQ(top.openTimeAt(at("13:00"), 0).mean, 20.0);  // and not its end
  const DoorSpec& bottom = w.doors[w.doorIndex("door_bottom")];
  EXPECT_FALSE(bottom.openTimeAt(at("17:29"), 0).never);
  EXPECT_TRUE(bottom.openTimeAt(at("17:30"), 0).never);
  EXPECT_TRUE(bottom.openTimeAt(at("23:59"), 0).never);
  EXPECT_TRUE(w.doors[w.doorIndex("door_1")].open_windows.empty());
}

TEST(DayWorld, PeopleAndCrowdsAreReadWithTheirWindowsAndExits) {
  const WorldSpec w = loadWorld(tmprl::test::worldPath("office-day"));
  ASSERT_EQ(w.people.size(), 2u);
  EXPECT_EQ(w.people[0].name, "courier");
  EXPECT_FALSE(w.people[0].loop);
  EXPECT_EQ(w.people[0].route.size(), 2u);
  EXPECT_TRUE(w.people[0].active.empty());  // all day
  EXPECT_EQ(w.people[1].active.at(0).text(), "08:30-12:00");
  ASSERT_EQ(w.crowds.size(), 1u);
  const CrowdSpec& c = w.crowds[0];
  EXPECT_EQ(c.count, 30);
  EXPECT_EQ(c.regions.size(), 8u);
  ASSERT_EQ(c.active.size(), 3u);
  EXPECT_EQ(c.active[1].text(), "12:50-13:10");
  EXPECT_EQ(c.speed_min, 0.8);
  EXPECT_EQ(c.body.radius, 0.25);
  // The north corridor opens onto the lobby at its west end only (x = 14, y from 24 to 28): its
  // offices' doors are closed doors, and its other sides walls.
  ASSERT_EQ(c.exits.size(), 1u);
  EXPECT_NEAR(c.exits[0].x(), 14.0, 0.3);
  EXPECT_NEAR(c.exits[0].y(), 26.0, 0.3);
  EXPECT_TRUE(w.hasPeople());
  EXPECT_FALSE(loadWorld(tmprl::test::worldPath("office")).hasPeople());
}

TEST(DayWorld, TheWriterKeepsWindowsPeopleAndCrowds) {
  const WorldSpec w = loadWorld(tmprl::test::worldPath("office-day"));
  const fs::path dir = fs::temp_directory_path() / ("tmprl-day-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "day.yaml";
  std::ofstream(file) << worldToYaml(w, std::string(TMPRL_SOURCE_DATA_DIR) + "/models/segbot.yaml");
  const WorldSpec back = loadWorld(file);
  fs::remove_all(dir);
  ASSERT_EQ(back.doors.size(), w.doors.size());
  for (std::size_t d = 0; d < w.doors.size(); ++d) {
    ASSERT_EQ(back.doors[d].open_windows.size(), w.doors[d].open_windows.size()) << w.doors[d].name;
    for (std::size_t k = 0; k < w.doors[d].open_windows.size(); ++k) {
      EXPECT_EQ(back.doors[d].open_windows[k].window.text(), w.doors[d].open_windows[k].window.text());
      EXPECT_EQ(back.doors[d].open_windows[k].open_time.never, w.doors[d].open_windows[k].open_time.never);
      EXPECT_EQ(back.doors[d].open_windows[k].open_time.mean, w.doors[d].open_windows[k].open_time.mean);
    }
  }
  ASSERT_EQ(back.people.size(), 2u);
  EXPECT_EQ(back.people[1].route, w.people[1].route);
  EXPECT_EQ(back.people[1].active.at(0).text(), "08:30-12:00");
  ASSERT_EQ(back.crowds.size(), 1u);
  EXPECT_EQ(back.crowds[0].regions, w.crowds[0].regions);
  EXPECT_EQ(back.crowds[0].exits.size(), 1u);
  EXPECT_EQ(back.crowds[0].speed_max, w.crowds[0].speed_max);
}
