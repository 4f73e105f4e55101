#pragma once
// tmprl/testing.hpp: a GoogleTest kit for physics-in-the-loop tests of your own planners and
// controllers against tmprl's worlds. Header-only; link tmprl::testing and GTest::gtest.
//
//   class MyController : public tmprl::planning::LocalController { ... };
//
//   namespace kit = tmprl::testing;  // (a plain `testing::` would be GoogleTest's)
//   class Drive : public kit::WorldTest {};
//   TEST_F(Drive, ReachesRoomB) {
//     load("small", /*seed=*/3);
//     planning::NavigatorConfig c;
//     c.controller = std::make_shared<MyController>();
//     const auto r = navigate(goalAt("desk_b"), c);
//     EXPECT_TRUE(kit::ReachesRegionWithin(*this, "room_b", 60.0));
//     EXPECT_TRUE(kit::NeverTouchesWalls(*this));
//   }
//
// Everything runs on simulated time. When an assertion fails it draws the recorded drive as a
// top-down PNG (in $TMPRL_TEST_ARTIFACTS, else the system's temporary folder) and names the
// file in the failure message. Units: metres, radians, simulated seconds.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tmprl/learning/executor.hpp"
#include "tmprl/planning/navigator.hpp"
#include "tmprl/render/renderer.hpp"
#include "tmprl/sim/world.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::testing {

/// Where failing assertions write their pictures.
inline std::string artifactDir() {
  if (const char* d = std::getenv("TMPRL_TEST_ARTIFACTS")) return d;
  return std::filesystem::temp_directory_path().string();
}

/// What a test drove: the robot's poses (world time) and every contact, at the control rate.
struct Recording {
  world::Trajectory poses;
  std::vector<std::pair<double, std::string>> contacts;  ///< (time, "wall" / "door:NAME" / ...)
};

/// A fixture with one world, a motion planner and a recording of everything driven in it.
class WorldTest : public ::testing::Test {
 public:
  /// Loads a world by name (worlds/ or $TMPRL_DATA_DIR/worlds) or by path, seeded.
  void load(const std::string& world, std::uint64_t seed = 1, sim::WorldConfig config = {}) {
    spec_ = std::make_unique<world::WorldSpec>(world::loadWorld(world::resolveWorldPath(world)));
    world_ = std::make_unique<sim::World>(*spec_, seed, config);
    planner_ = std::make_unique<planning::MotionPlanner>(*spec_, seed);
    recording_ = {};
    record();
  }
  sim::World& world() { return *world_; }
  const sim::World& world() const { return *world_; }
  const world::WorldSpec& spec() const { return *spec_; }
  planning::MotionPlanner& planner() { return *planner_; }
  const Recording& recording() const { return recording_; }
  void clearRecording() { recording_ = {}; }

  /// A goal at a landmark's pose, or at a door's approach pose with "DOOR@REGION".
  planning::NavGoal goalAt(const std::string& place) const {
    planning::NavGoal g;
    if (const auto at = place.find('@'); at != std::string::npos) {
      const int d = spec_->doorIndex(place.substr(0, at));
      const int side = d < 0 ? -1 : spec_->doors[d].sideOf(spec_->regionIndex(place.substr(at + 1)));
      if (side < 0) throw std::invalid_argument("no door side '" + place + "'");
      g.pose = spec_->doors[d].approach[side];
    } else {
      const int l = spec_->landmarkIndex(place);
      if (l < 0) throw std::invalid_argument("no landmark '" + place + "'");
      g.pose = spec_->landmarks[l].pose;
    }
    return g;
  }

  /// Opens every door and waits, in simulated time, until all are open.
  void openAllDoors() { stepFor(world_->requestAllOpen() - world_->time() + world_->dt()); }

  /// Steps `seconds` of simulated time with the current command, recording every step.
  void stepFor(double seconds) {
    const double end = world_->time() + seconds;
    while (world_->time() < end) {
      world_->step();
      record();
    }
  }

  /// Drives to `goal` with the Navigator (and `config.controller`, if you set one), recording.
  planning::NavResult navigate(const planning::NavGoal& goal, planning::NavigatorConfig config = {}) {
    auto user_tick = config.on_tick;
    config.on_tick = [this, user_tick](sim::World& w, double elapsed) {
      record();
      if (user_tick) user_tick(w, elapsed);
    };
    planning::Navigator nav(*world_, *planner_, config);
    const std::size_t contacts_before = recording_.contacts.size();
    const planning::NavResult r = nav.navigate(goal);
    record();
    // The recording samples at the control rate; the Navigator counts contact at every physics
    // step. A touch that fell between two samples is recorded from its count.
    if (r.contact_time > 0.0 && recording_.contacts.size() == contacts_before)
      recording_.contacts.emplace_back(
          world_->time(), "between control ticks (" + std::to_string(r.contact_time) + " s of contact)");
    return r;
  }

  /// Executes symbolic actions ("approach(door_a)", ...) in order, as the agents do; returns
  /// the episode's reward (minus the simulated seconds, or the failure reward).
  double executePlan(const std::vector<std::string>& actions, const std::string& from_landmark,
                     learning::ExecutionParams params = {}) {
    const planning::SymbolicDomain domain(*spec_);
    learning::Executor exec(*world_, *planner_, domain, params);
    planning::SymbolicState s = domain.initialState(spec_->landmarkIndex(from_landmark));
    double reward = 0.0;
    for (const auto& name : actions) {
      const auto a = domain.parseAction(name);
      if (!a || !domain.apply(s, *a)) throw std::invalid_argument("cannot execute '" + name + "' here");
      world::Trajectory drive;
      exec.record(&drive);
      const learning::ActionOutcome o = exec.execute(s, *a);
      recording_.poses.insert(recording_.poses.end(), drive.begin(), drive.end());
      reward += o.reward;
      if (!o.success()) return reward;
      s = *domain.apply(s, *a);
    }
    return reward;
  }

  /// Draws the recording top-down into artifactDir()/NAME.png and returns the path.
  std::string snapshot(const std::string& name) const {
    render::Renderer r(1024, 768);
    render::TopDownScene scene;
    scene.world = spec_.get();
    for (int d = 0; d < static_cast<int>(spec_->doors.size()); ++d) {
      scene.door_open.push_back(world_->doorOpen(d));
      scene.door_angle.push_back(world_->leafAngle(d));
    }
    scene.trajectories.push_back({world::positions(recording_.poses), "recorded drive", std::nullopt});
    if (!recording_.poses.empty()) scene.robot = recording_.poses.back().pose;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    scene.title = info ? std::string(info->test_suite_name()) + "." + info->name() + ": " + name : name;
    const std::string path = (std::filesystem::path(artifactDir()) / (name + ".png")).string();
    render::writePng(path, r.topDown(scene));
    return path;
  }

 private:
  void record() {
    recording_.poses.push_back({world_->time(), world_->robotPose()});
    for (const auto& c : world_->robotContacts()) recording_.contacts.emplace_back(world_->time(), c.with);
  }

  std::unique_ptr<world::WorldSpec> spec_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<planning::MotionPlanner> planner_;
  Recording recording_;
};

namespace detail {
inline std::string failurePicture(const WorldTest& t, const std::string& what) {
  std::string name = what;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (info) name = std::string(info->test_suite_name()) + "-" + info->name() + "-" + name;
  return t.snapshot(name);
}
}  // namespace detail

/// The recorded drive enters `region` no later than `seconds` after the recording began.
inline ::testing::AssertionResult ReachesRegionWithin(const WorldTest& t, const std::string& region,
                                                      double seconds) {
  const int r = t.spec().regionIndex(region);
  if (r < 0) return ::testing::AssertionFailure() << "no region '" << region << "'";
  const auto& poses = t.recording().poses;
  if (poses.empty()) return ::testing::AssertionFailure() << "nothing was recorded";
  for (const auto& p : poses)
    if (t.spec().regionAt(p.pose.position) == r) {
      if (p.t - poses.front().t <= seconds) return ::testing::AssertionSuccess();
      return ::testing::AssertionFailure()
             << "entered " << region << " after " << p.t - poses.front().t << " s, not within " << seconds
             << " s; drive drawn in " << detail::failurePicture(t, "late-" + region);
    }
  return ::testing::AssertionFailure()
         << "never entered " << region << " in " << poses.back().t - poses.front().t << " s; drive drawn in "
         << detail::failurePicture(t, "missed-" + region);
}

/// The robot touched nothing at all during the recording.
inline ::testing::AssertionResult NeverInContact(const WorldTest& t) {
  const auto& c = t.recording().contacts;
  if (c.empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << c.size() << " contacts, the first with " << c.front().second << " at t = " << c.front().first
         << " s; drive drawn in " << detail::failurePicture(t, "contact");
}

/// The robot never touched a wall (doors and obstacles aside).
inline ::testing::AssertionResult NeverTouchesWalls(const WorldTest& t) {
  for (const auto& [time, what] : t.recording().contacts)
    if (what == "wall")
      return ::testing::AssertionFailure() << "touched a wall at t = " << time << " s; drive drawn in "
                                           << detail::failurePicture(t, "wall-contact");
  return ::testing::AssertionSuccess();
}

/// The navigation ended Blocked by `door`, at rest in front of it, not touching it.
inline ::testing::AssertionResult StopsBeforeClosedDoor(const WorldTest& t, const planning::NavResult& r,
                                                        const std::string& door) {
  const int d = t.spec().doorIndex(door);
  if (d < 0) return ::testing::AssertionFailure() << "no door '" << door << "'";
  if (r.outcome != planning::NavOutcome::Blocked || r.blocked_door != d)
    return ::testing::AssertionFailure()
           << "ended " << planning::toString(r.outcome) << " (blocked door " << r.blocked_door
           << "), not blocked by " << door << "; drive drawn in "
           << detail::failurePicture(t, "not-blocked-" + door);
  if (t.world().robotInContact(0.01))
    return ::testing::AssertionFailure()
           << "stopped touching something; drive drawn in " << detail::failurePicture(t, "touching-" + door);
  return ::testing::AssertionSuccess();
}

/// An episode's reward is above a threshold (rewards are minus simulated seconds).
inline ::testing::AssertionResult RewardAbove(const WorldTest& t, double reward, double threshold) {
  if (reward > threshold) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "reward " << reward << " is not above " << threshold
                                       << "; drive drawn in " << detail::failurePicture(t, "reward");
}

}  // namespace tmprl::testing
