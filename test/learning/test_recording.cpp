// Recordings (tmprl/learning/recording.hpp): what a Recorder keeps is what the file holds and
// what readRecording gives back, typed; version 1 files still read; a damaged file is refused
// at its line; an experiment's recordings end with ActionStatus's words.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include <atomic>
#include <cmath>
#include <limits>

#include "job.hpp"
#include "learning/helpers.hpp"
#include "tmprl/learning/recording.hpp"
#include "tmprl/seeds.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/world_loader.hpp"

using namespace tmprl;
using namespace tmprl::learning;
using namespace tmprl::test;

namespace {

const std::string kCart = std::string(TMPRL_SOURCE_DATA_DIR) + "/test/data/worlds/office_cart.yaml";

// Drives the base straight for `ticks` control ticks, recording each, and ends "blocked".
Recording recordADrive(const world::WorldSpec& spec, int ticks, double time_of_day) {
  sim::World world(spec, 3);
  world.reset(3, time_of_day);
  Recorder rec;
  rec.begin(world, "a straight drive");
  for (int k = 0; k < ticks; ++k) {
    world.command(0.8, 0.3);
    for (int i = 0; i < 10; ++i) world.step();  // a 0.1 s control tick
    rec.tick(world, k < ticks / 2 ? "approach(door_top)" : "go_through(door_top)");
  }
  rec.path(world.time(), {{1.0, 2.0}, {3.0, 4.0}});
  rec.end(world, "blocked");
  return rec.recording();
}

std::vector<std::string> linesOf(const fs::path& gz) {
  gzFile f = gzopen(gz.c_str(), "rb");
  std::string text;
  char buf[4096];
  int n;
  while ((n = gzread(f, buf, sizeof buf)) > 0) text.append(buf, n);
  gzclose(f);
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void writePlain(const fs::path& file, const std::vector<std::string>& lines) {
  std::ofstream out(file);
  for (const auto& l : lines) out << l << '\n';
}

}  // namespace

TEST(Recording, WhatIsWrittenIsReadBackTyped) {
  const world::WorldSpec spec = world::loadWorld(kCart);
  const Recording r = recordADrive(spec, 40, 9 * 3600.0);
  const fs::path file = scratch("recording") / "drive.rec";
  writeRecording(r, file);
  const Recording back = readRecording(file);

  EXPECT_EQ(back.header.title, "a straight drive");
  EXPECT_DOUBLE_EQ(back.header.time_of_day, 9 * 3600.0);
  std::size_t boxes = 0;
  for (const auto& o : spec.obstacles) boxes += o.shape == world::ObstacleSpec::Shape::Box ? 1 : 0;
  EXPECT_EQ(back.header.walls.size(), spec.walls.size() + boxes);
  ASSERT_EQ(back.header.cylinders.size(), 1u);  // the cart
  EXPECT_NEAR(back.header.cylinders[0].x, 10.0, 1e-4);
  EXPECT_NEAR(back.header.cylinders[0].radius, 0.45, 1e-4);
  EXPECT_EQ(back.header.doors.size(), spec.doors.size());
  EXPECT_EQ(back.header.regions.size(), spec.regions.size());

  ASSERT_EQ(back.frames.size(), 40u);
  ASSERT_EQ(back.frames.size(), r.frames.size());
  for (std::size_t k = 0; k < r.frames.size(); ++k) {
    EXPECT_NEAR(back.frames[k].t, r.frames[k].t, 1e-9);
    EXPECT_NEAR(back.frames[k].pose.position.x(), r.frames[k].pose.position.x(), 1e-4);
    EXPECT_NEAR(back.frames[k].pose.yaw, r.frames[k].pose.yaw, 1e-4);
    EXPECT_EQ(back.frames[k].action, r.frames[k].action);
    EXPECT_EQ(back.frames[k].doors, r.frames[k].doors);
  }
  EXPECT_EQ(back.frames.front().action, "approach(door_top)");
  EXPECT_EQ(back.frames.back().action, "go_through(door_top)");
  EXPECT_EQ(back.scans.size(), r.scans.size());
  EXPECT_GT(back.scans.size(), 0u);
  ASSERT_EQ(back.paths.size(), 1u);
  EXPECT_EQ(back.paths[0].points.size(), 2u);
  EXPECT_EQ(back.outcome, "blocked");
  EXPECT_NEAR(back.sim_time, r.sim_time, 1e-9);
  EXPECT_NEAR(back.duration(), 4.0, 1e-6);  // 40 ticks of 0.1 s
}

// A fleet's recording (docs/fleet.md) names its robots in the header and carries the other
// robots' poses in every frame; a world of one robot's has neither key.
TEST(Recording, AFleetsRecordingCarriesEveryRobot) {
  const world::WorldSpec fleet =
      world::loadWorld(std::string(TMPRL_SOURCE_DATA_DIR) + "/worlds/office-fleet.yaml");
  sim::World world(fleet, 3);
  Recorder rec;
  rec.begin(world, "a fleet");
  for (int k = 0; k < 20; ++k) {
    world.command(1, 0.5, 0.0);  // beta drives east from the printer, the others stand
    for (int i = 0; i < 10; ++i) world.step();
    rec.tick(world, "drive");
  }
  rec.end(world, "reached");
  const fs::path file = scratch("recording") / "fleet.rec";
  rec.write(file);
  const Recording back = readRecording(file);
  ASSERT_EQ(back.header.fleet.size(), 3u);
  EXPECT_EQ(back.header.fleet[2].name, "gamma");
  EXPECT_EQ(back.header.fleet[1].radius, fleet.robotModel(1).footprint_radius);
  ASSERT_EQ(back.frames.size(), 20u);
  ASSERT_EQ(back.frames.back().others.size(), 2u);
  EXPECT_NEAR(back.frames.back().others[0].position.x(), world.robotPose(1).position.x(), 1e-4);
  EXPECT_GT(back.frames.back().others[0].position.x() - back.frames.front().others[0].position.x(), 0.5);
  EXPECT_NEAR(back.frames.back().others[1].position.y(), fleet.robotStart(2).position.y(), 1e-4);

  const Recording one = recordADrive(world::loadWorld(kCart), 5, 9 * 3600.0);
  const fs::path single = scratch("recording") / "one.rec";
  writeRecording(one, single);
  for (const std::string& line : linesOf(single)) {
    EXPECT_EQ(line.find("\"fleet\""), std::string::npos);
    EXPECT_EQ(line.find("\"others\""), std::string::npos);
  }
}

TEST(Recording, PoseBetweenFramesIsInterpolatedTheShortWayRound) {
  Recording r;
  r.frames.push_back({0.0, world::Pose2{{0.0, 0.0}, M_PI - 0.1}, {}, "", {}, {}, {}});
  r.frames.push_back({1.0, world::Pose2{{2.0, 4.0}, -M_PI + 0.1}, {}, "", {}, {}, {}});
  const world::Pose2 mid = r.poseAt(0.5);
  EXPECT_NEAR(mid.position.x(), 1.0, 1e-12);
  EXPECT_NEAR(mid.position.y(), 2.0, 1e-12);
  // Across the wrap (0.2 rad the short way), not through zero.
  EXPECT_NEAR(std::cos(mid.yaw), -1.0, 1e-12);
  EXPECT_EQ(r.frameAt(-1.0), -1);
  EXPECT_EQ(r.frameAt(0.99), 0);
  EXPECT_EQ(r.frameAt(1.0), 1);
  EXPECT_NEAR(r.poseAt(5.0).position.x(), 2.0, 1e-12);  // after the last frame: the last pose
}

TEST(Recording, VersionOneFilesStillRead) {
  const world::WorldSpec spec = world::loadWorld(kCart);
  const fs::path dir = scratch("recording-v1");
  writeRecording(recordADrive(spec, 6, 8 * 3600.0), dir / "v2.rec");
  std::vector<std::string> lines = linesOf(dir / "v2.rec");
  // Version 1 called the header's time of day "start_of_day".
  nlohmann::json head = nlohmann::json::parse(lines[0]);
  ASSERT_EQ(head.at("version"), 2);
  head["version"] = 1;
  head["start_of_day"] = head.at("time_of_day");
  head.erase("time_of_day");
  lines[0] = head.dump();
  writePlain(dir / "v1.rec", lines);
  const Recording r = readRecording(dir / "v1.rec");
  EXPECT_DOUBLE_EQ(r.header.time_of_day, 8 * 3600.0);
  EXPECT_EQ(r.frames.size(), 6u);
}

TEST(Recording, ADamagedFileIsRefusedAtItsLine) {
  const world::WorldSpec spec = world::loadWorld(kCart);
  const fs::path dir = scratch("recording-bad");
  writeRecording(recordADrive(spec, 6, 0.0), dir / "good.rec");
  const std::vector<std::string> lines = linesOf(dir / "good.rec");
  auto refusedWith = [&](const std::vector<std::string>& text, const std::string& want) {
    writePlain(dir / "bad.rec", text);
    try {
      readRecording(dir / "bad.rec");
      ADD_FAILURE() << "read a damaged recording; wanted: " << want;
    } catch (const world::LoadError& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
  };
  // Cut short: no end line.
  refusedWith({lines.begin(), lines.end() - 1}, "truncated");
  // A line that is not JSON names its line number.
  std::vector<std::string> garbled = lines;
  garbled[2] = "{\"t\": 0.1, \"pose\": [";
  refusedWith(garbled, "bad.rec:3:");
  // Someone else's file.
  refusedWith({"{\"format\": \"not-ours\"}"}, "not a tmprl recording");
  // From a later version.
  nlohmann::json head = nlohmann::json::parse(lines[0]);
  head["version"] = kRecordingVersion + 1;
  std::vector<std::string> later = lines;
  later[0] = head.dump();
  refusedWith(later, "recording version");
}

TEST(Recording, AnExperimentsRecordingsEndWithTheActionStatusThatEndedThem) {
  ExperimentConfig config =
      parseExperimentConfig(configText("slow_door", 1, 2, 7, "[tmp-rl]", "record: all\n"), "rec.yaml");
  JobContext context{config};
  planning::MotionPlanner motion{context.spec, seeds::motion(config.seed)};
  const fs::path parts = scratch("recording-job") / "parts";
  fs::create_directories(parts);
  std::atomic<int> budget{std::numeric_limits<int>::max()}, done{0};
  runJob(context, 0, motion, parts, budget, done);
  const auto rows = readEpisodeRows(parts / (config.jobName(0) + ".episodes.csv"));
  ASSERT_EQ(rows.size(), 2u);
  for (const EpisodeRow& row : rows) {
    const fs::path file =
        parts.parent_path() / "recordings" / fmt::format("{}-ep{:04d}.rec", config.jobName(0), row.episode);
    const Recording r = readRecording(file);
    if (row.success)
      EXPECT_EQ(r.outcome, "reached");
    else
      EXPECT_TRUE(parseActionStatus(r.outcome).has_value()) << r.outcome;
    EXPECT_NEAR(r.sim_time, row.sim_time, 1e-3);
  }
}

// writeRecording formats a scan's ranges itself, for speed: each scan line must be the very
// text json gives for it (recordingJson's scans), whatever the ranges, to the byte.
TEST(Recording, ScanLinesAreJsonDumps) {
  Recording r;
  r.header.title = "ranges";
  r.frames.push_back({});
  Rng rng(11);
  std::vector<double> edge{0.0,    -0.0,   0.0004, 0.0005, 0.001, 0.01,  0.1,     0.999,
                           1.0,    1.0005, 2.5,    3.2,    3.25,  3.217, 9.9995,  10.0,
                           29.999, 30.0,   123.4,  1000.0, -0.25, -1.5,  -0.0004, 1e9 + 0.25};
  RecordedScan first;
  first.t = 0.0;
  first.ranges = edge;
  r.scans.push_back(first);
  for (int k = 0; k < 200; ++k) {  // noisy ranges, and whole millimetres, centimetres and metres
    RecordedScan s;
    s.t = 0.0;
    s.from = {{rng.uniform(-50, 50), rng.uniform(-50, 50)}, rng.uniform(-3.2, 3.2)};
    for (int i = 0; i < 360; ++i) {
      const double x = rng.uniform(0.0, 31.0);
      s.ranges.push_back(i % 4 == 0   ? x
                         : i % 4 == 1 ? std::round(x * 1e3) / 1e3
                         : i % 4 == 2 ? std::round(x * 1e2) / 1e2
                                      : std::round(x));
    }
    r.scans.push_back(s);
  }
  const fs::path file =
      fs::temp_directory_path() / ("tmprl-scan-lines-" + std::to_string(::getpid()) + ".rec");
  writeRecording(r, file);
  std::vector<std::string> written;
  for (const auto& line : linesOf(file))
    if (line.find("\"scan\":") != std::string::npos) written.push_back(line);
  fs::remove(file);
  const nlohmann::json expected = recordingJson(r)["scans"];
  ASSERT_EQ(written.size(), expected.size());
  for (std::size_t k = 0; k < written.size(); ++k) ASSERT_EQ(written[k], expected[k].dump()) << "scan " << k;
}
