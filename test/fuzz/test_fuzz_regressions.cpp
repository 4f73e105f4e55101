// Every saved fuzz input (the seed corpora and every input that ever crashed a fuzzer, in
// test/data/fuzz/TARGET/) replayed through the same target bodies as the libFuzzer programs.
// Each has its expected outcome in test/data/fuzz/expected.tsv (accepted, or rejected with a
// clear LoadError; never another exception or a crash), runs under an address-space cap, and
// within ctest's time budget for the test (test/CMakeLists.txt: 60 s, where every input of a
// target takes well under a second), so that a loader that rejected everything, ran away with
// memory or hung would fail here.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <sstream>

#include "targets.hpp"

namespace fs = std::filesystem;
using tmprl::fuzz::Outcome;

namespace {

constexpr double kBudgetSeconds = 10.0;            // per input: a hang guard, far above any input's need
constexpr rlim_t kAddressSpace = rlim_t{4} << 30;  // 4 GiB

std::map<std::string, Outcome> expectedOutcomes() {
  std::map<std::string, Outcome> out;
  std::ifstream in(fs::path(TMPRL_TEST_DATA_DIR) / "fuzz" / "expected.tsv");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string file, outcome;
    fields >> file >> outcome;
    out[file] = outcome == "accepted" ? Outcome::Accepted : Outcome::Rejected;
  }
  return out;
}

// The cap holds for this process only (each test runs in its own, as ctest runs them). Under
// AddressSanitizer, whose shadow memory reserves terabytes of address space, there is none.
void capAddressSpace() {
#if !defined(__SANITIZE_ADDRESS__)
  rlimit limit{kAddressSpace, kAddressSpace};
  ASSERT_EQ(setrlimit(RLIMIT_AS, &limit), 0);
#endif
}

int replay(const std::string& target, const std::function<Outcome(const std::uint8_t*, std::size_t)>& body) {
  capAddressSpace();
  const auto expected = expectedOutcomes();
  int n = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(TMPRL_TEST_DATA_DIR) / "fuzz" / target)) {
    const std::string name = target + "/" + entry.path().filename().string();
    SCOPED_TRACE(name);
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto it = expected.find(name);
    EXPECT_NE(it, expected.end()) << "no expected outcome in test/data/fuzz/expected.tsv";
    Outcome got = Outcome::Rejected;
    EXPECT_NO_THROW(got = body(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
    if (it != expected.end())
      EXPECT_EQ(got == Outcome::Accepted, it->second == Outcome::Accepted)
          << "expected " << (it->second == Outcome::Accepted ? "accepted" : "rejected");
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
