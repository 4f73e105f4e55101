// Every saved fuzz input (the seed corpora and every input that ever crashed a fuzzer, in
// test/data/fuzz/TARGET/) replayed through the same target bodies as the libFuzzer programs:
// each must end in a clear LoadError or success, never in another exception or a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include "targets.hpp"

namespace fs = std::filesystem;

namespace {

int replay(const std::string& target, const std::function<void(const std::uint8_t*, std::size_t)>& body) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(TMPRL_TEST_DATA_DIR) / "fuzz" / target)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(body(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
    ++n;
  }
  return n;
}

}  // namespace

TEST(FuzzRegressions, WorldInputs) {
  EXPECT_GT(replay("world", tmprl::fuzz::world), 20);
}
TEST(FuzzRegressions, ConfigInputs) {
  EXPECT_GT(replay("config", tmprl::fuzz::config), 3);
}
TEST(FuzzRegressions, OccupancyMapInputs) {
  EXPECT_GE(replay("occupancy_map", tmprl::fuzz::occupancyMap), 3);
}
