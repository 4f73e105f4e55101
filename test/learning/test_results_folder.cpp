// Results folders are never silently replaced: refusals, resumes and replacements, what they
// keep and what they remove, and how two configs are said to differ. No physics.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "learning/helpers.hpp"
#include "tmprl/learning/results_folder.hpp"

using namespace tmprl;
using namespace tmprl::learning;
using namespace tmprl::test;

namespace {

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// A fake run: its record, a result and a sub-folder, written where the folder says.
void run(ResultsFolder& f, const std::string& record, const std::string& result, bool extra = false) {
  write(f.writeTo() / "config.yaml", record);
  write(f.writeTo() / "episodes.csv", result);
  write(f.writeTo() / "parts" / "job0.csv", result);
  if (extra) write(f.writeTo() / "transfer.png", "png");
  f.commit();
}

std::string refusal(const fs::path& dir, const std::string& record, Existing mode,
                    Resumable resumable = Resumable::Yes) {
  try {
    ResultsFolder f(dir, "config.yaml", record, mode, resumable);
  } catch (const ResultsExist& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ResultsFolder, ANewOrEmptyFolderIsUsedAsItIs) {
  const fs::path dir = scratch("rf-new") / "out";
  for (Existing mode : {Existing::Refuse, Existing::Resume, Existing::Replace}) {
    fs::remove_all(dir);
    ResultsFolder f(dir, "config.yaml", "seed: 1\n", mode);
    EXPECT_EQ(f.writeTo(), dir);
    EXPECT_FALSE(f.heldResults());
    run(f, "seed: 1\n", "a");
    EXPECT_EQ(readFile(dir / "episodes.csv"), "a");
  }
}

TEST(ResultsFolder, TheSameRunIsRefusedWithResumeAndForceNamed) {
  const fs::path dir = scratch("rf-same");
  {
    ResultsFolder f(dir, "config.yaml", "seed: 1\n", Existing::Refuse);
    run(f, "seed: 1\n", "first");
  }
  const std::string why = refusal(dir, "seed: 1\n", Existing::Refuse);
  EXPECT_NE(why.find("already holds the results of this run"), std::string::npos) << why;
  EXPECT_NE(why.find("--resume"), std::string::npos) << why;
  EXPECT_NE(why.find("--force"), std::string::npos) << why;
  EXPECT_EQ(refusal(dir, "seed: 1\n", Existing::Refuse, Resumable::No).find("--resume"), std::string::npos);
  EXPECT_EQ(readFile(dir / "episodes.csv"), "first");
  // Resuming the same run goes on in place.
  ResultsFolder again(dir, "config.yaml", "seed: 1\n", Existing::Resume);
  EXPECT_EQ(again.writeTo(), dir);
  EXPECT_TRUE(again.heldResults());
}

TEST(ResultsFolder, ADifferentRunIsRefusedWithItsDifferences) {
  const fs::path dir = scratch("rf-other");
  {
    ResultsFolder f(dir, "config.yaml", "seed: 1\nruns: 2\n", Existing::Refuse);
    run(f, "seed: 1\nruns: 2\n", "first");
  }
  for (Existing mode : {Existing::Refuse, Existing::Resume}) {
    const std::string why = refusal(dir, "seed: 1\nruns: 3\n", mode);
    EXPECT_NE(why.find("different run"), std::string::npos) << why;
    EXPECT_NE(why.find("runs: 2 in the folder, 3 now"), std::string::npos) << why;
    EXPECT_EQ(why.find("seed"), std::string::npos) << "an equal key is not a difference: " << why;
  }
}

TEST(ResultsFolder, ForceReplacesOnlyOnCommitAndKeepsTheUsersFiles) {
  const fs::path dir = scratch("rf-force");
  {
    ResultsFolder f(dir, "config.yaml", "seed: 1\n", Existing::Refuse);
    run(f, "seed: 1\n", "old", /*extra=*/true);
  }
  write(dir / "notes.txt", "mine");
  write(dir / "parts" / "mine.txt", "inside one of ours");
  ResultsFolder f(dir, "config.yaml", "seed: 2\n", Existing::Replace);
  ASSERT_NE(f.writeTo(), dir);
  write(f.writeTo() / "config.yaml", "seed: 2\n");
  write(f.writeTo() / "episodes.csv", "new");
  // Until the new run is complete, the old results are untouched.
  EXPECT_EQ(readFile(dir / "episodes.csv"), "old");
  EXPECT_TRUE(fs::exists(dir / "transfer.png"));
  f.commit();
  EXPECT_EQ(readFile(dir / "episodes.csv"), "new");
  EXPECT_EQ(readFile(dir / "config.yaml"), "seed: 2\n");
  EXPECT_FALSE(fs::exists(dir / "transfer.png")) << "an old file of tmprl's that the new run did not write";
  EXPECT_FALSE(fs::exists(dir / "parts")) << "a folder of tmprl's goes whole";
  EXPECT_EQ(readFile(dir / "notes.txt"), "mine");
  EXPECT_FALSE(fs::exists(f.writeTo()));
}

TEST(ResultsFolder, AFailedReplacementLeavesTheOldResults) {
  const fs::path dir = scratch("rf-fail");
  {
    ResultsFolder f(dir, "config.yaml", "seed: 1\n", Existing::Refuse);
    run(f, "seed: 1\n", "old");
  }
  {
    ResultsFolder f(dir, "config.yaml", "seed: 2\n", Existing::Replace);
    write(f.writeTo() / "episodes.csv", "half");
    // no commit: the run failed
  }
  EXPECT_EQ(readFile(dir / "episodes.csv"), "old");
  EXPECT_EQ(readFile(dir / "config.yaml"), "seed: 1\n");
  // A later --force starts its staging afresh.
  ResultsFolder f(dir, "config.yaml", "seed: 2\n", Existing::Replace);
  EXPECT_FALSE(fs::exists(f.writeTo() / "episodes.csv"));
}

TEST(ConfigDifferences, ComparesYamlByValueAndNamesEachKey) {
  EXPECT_TRUE(configDifferences("a: 1\nb: [x, y]\n", "b: [x, y]   # same\na: 1\n").size() ==
              1);  // layout only
  const auto d = configDifferences("a: 1\nb: {c: 2}\nl: [x]\n", "a: 1\nb: {c: 3}\nl: [x, y]\nn: z\n");
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0], "b.c: 2 in the folder, 3 now");
  EXPECT_EQ(d[1], "l[1]: absent in the folder, y now");
  EXPECT_EQ(d[2], "n: absent in the folder, z now");
  EXPECT_EQ(configDifferences("a: 1\nold: 2\n", "a: 1\n").at(0), "old: 2 in the folder, absent now");
  // Not YAML: line by line.
  EXPECT_EQ(configDifferences("a: [\n", "b: {\n").at(0), "line 1: 'a: [' in the folder, 'b: {' now");
}
