// Merging shards outside any cluster: the merged folder equals the unsharded run, and
// mismatched or incomplete shard sets are refused before anything is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "learning/helpers.hpp"
#include "tmprl/learning/merge.hpp"

using namespace tmprl;
using namespace tmprl::learning;
using namespace tmprl::test;

namespace {

void runShard(const ExperimentConfig& c, const fs::path& dir, int shard, int shards) {
  RunOptions o = quiet(dir);
  o.shard = shard;
  o.shards = shards;
  runExperiment(c, o);
}

std::string refusal(const std::vector<std::string>& dirs, const fs::path& out) {
  try {
    mergeShards(dirs, out.string());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Merge, RefusesAnIncompleteSetAndNamesTheMissingJobs) {
  const auto c = parseExperimentConfig(configText("slow_door", 2, 2, 21, "[tmp]"), "merge.yaml");
  const fs::path s0 = scratch("m-s0"), out = scratch("m-out");
  runShard(c, s0, 0, 2);
  const std::string why = refusal({s0.string()}, out);
  EXPECT_NE(why.find("1 of 2 jobs are finished in none of the folders (job0001-tmp-run001)"),
            std::string::npos)
      << why;
  EXPECT_TRUE(fs::is_empty(out)) << "nothing is written";
}

TEST(Merge, RefusesShardsOfDifferentConfigs) {
  const auto c = parseExperimentConfig(configText("slow_door", 2, 2, 21, "[tmp]"), "merge.yaml");
  const auto other = parseExperimentConfig(configText("slow_door", 2, 2, 22, "[tmp]"), "merge.yaml");
  const fs::path s0 = scratch("d-s0"), s1 = scratch("d-s1"), out = scratch("d-out");
  runShard(c, s0, 0, 2);
  runShard(other, s1, 1, 2);
  const std::string why = refusal({s0.string(), s1.string()}, out);
  EXPECT_NE(why.find("holds a different experiment config"), std::string::npos) << why;
  EXPECT_TRUE(fs::is_empty(out));
}

TEST(Merge, CompleteShardsMergeToTheUnshardedRun) {
  const auto c = parseExperimentConfig(configText("slow_door", 2, 2, 21, "[tmp, tp-rl]"), "merge.yaml");
  const fs::path whole = scratch("w"), s0 = scratch("c-s0"), s1 = scratch("c-s1"), s2 = scratch("c-s2"),
                 out = scratch("c-out");
  runExperiment(c, quiet(whole));
  runShard(c, s0, 0, 3);
  runShard(c, s1, 1, 3);
  runShard(c, s2, 2, 3);
  mergeShards({s2.string(), s0.string(), s1.string()}, out.string());  // in any order
  for (const char* f : {"episodes.csv", "actions.csv", "summary.json", "config.yaml"})
    EXPECT_EQ(readFile(out / f), readFile(whole / f)) << f;
}
