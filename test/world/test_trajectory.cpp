// Trajectory files: written, read back, looked up by time; bad lines reported with their place.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/test_helpers.hpp"
#include "tmprl/world/diagnostics.hpp"
#include "tmprl/world/trajectory.hpp"

using namespace tmprl::world;
namespace fs = std::filesystem;

namespace {
fs::path tempFile(const std::string& name) {
  return tmprl::test::tempPath("world-" + name);
}
}  // namespace

TEST(Trajectory, FilesReadBackAndBadLinesAreReported) {
  const fs::path f = tempFile("traj.csv");
  std::ofstream(f) << "t,x,y,yaw\n0.0,1,1,0\n0.5,1.5,1,0.1\n1.0,2,1.2,0.2\n";
  const auto t = readTrajectoryCsv(f.string());
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(poseAt(t, 0.7).position, Vec2(1.5, 1));
  EXPECT_EQ(poseAt(t, 9.0).position, Vec2(2, 1.2));
  EXPECT_EQ(positions(t).size(), 3u);
  std::ofstream(f) << "t,x,y,yaw\n0.0,1,1,0\n0.5,oops,1,0\n";
  try {
    readTrajectoryCsv(f.string());
    ADD_FAILURE();
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find(f.string() + ":3:1: error"), std::string::npos) << e.what();
  }
  fs::remove(f);
}

TEST(People, FilesReadBackAndAMomentShowsThoseThenPresent) {
  const fs::path f = tempFile("people.csv");
  const PeopleRecord written{{0.0, "courier", {1, 2}, 0.25},
                             {0.0, "class_break.3", {3, 4}, 0.3},
                             {0.5, "courier", {1.5, 2}, 0.25},
                             {3.0, "visitor", {7, 1}, 0.25}};
  writePeopleCsv(f.string(), written);
  const PeopleRecord back = readPeopleCsv(f.string());
  ASSERT_EQ(back.size(), written.size());
  EXPECT_EQ(back[1].name, "class_break.3");
  EXPECT_EQ(back[1].position, Vec2(3, 4));
  EXPECT_DOUBLE_EQ(back[1].radius, 0.3);
  EXPECT_EQ(peopleAt(back, 0.2).size(), 2u);  // both of t = 0
  ASSERT_EQ(peopleAt(back, 0.7).size(), 1u);  // the courier alone at t = 0.5
  EXPECT_EQ(peopleAt(back, 0.7)[0].position, Vec2(1.5, 2));
  EXPECT_TRUE(peopleAt(back, 2.0).empty());  // nobody recorded for 1.5 s: nobody there
  EXPECT_EQ(peopleAt(back, 3.0)[0].name, "visitor");
  EXPECT_TRUE(peopleAt(back, -1.0).empty());

  std::ofstream(f) << "t,name,x,y,radius\n0.0,a,1,1,0.25\n0.5,b,1,zero,0.25\n";
  try {
    readPeopleCsv(f.string());
    ADD_FAILURE();
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find(f.string() + ":3:1: error"), std::string::npos) << e.what();
  }
  fs::remove(f);
}
