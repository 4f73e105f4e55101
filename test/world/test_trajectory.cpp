// Trajectory files: written, read back, looked up by time; bad lines reported with their place.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tmprl/world/diagnostics.hpp"
#include "tmprl/world/trajectory.hpp"

using namespace tmprl::world;
namespace fs = std::filesystem;

namespace {
fs::path tempFile(const std::string& name) {
  return fs::temp_directory_path() / ("tmprl-world-" + name);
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
