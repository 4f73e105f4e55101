#pragma once
// Recordings (docs/rendering.md, "Recordings"): everything needed to replay a drive or an
// episode, typed here and written and read by this module alone. On disk (gzip) it is one JSON
// object per line: the header (the world as drawn: walls, cylinders, doors, regions, the robot
// and its lidar); then, in time order, a frame per control tick ({"t", "pose", "doors",
// "action", "leaves" with hinged doors, "people" where anyone walks, "others" in a fleet: the other
// robots' poses}), a scan at the lidar's rate
// ({"t", "scan", "from"}) and each planned path ({"t", "path"}); the last line, {"end": true,
// "outcome", "sim_time"}, marks a complete file. Times are simulated seconds from the start of
// the recording; lengths are rounded to a tenth of a millimetre, ranges to a millimetre.
//
// The outcome is one vocabulary for drives and episodes, ActionStatus's: "reached" (a drive's
// goal, or an episode's task done), else what ended it ("blocked", "no_path", "stuck",
// "timeout", "door_timeout").
//
// A Recorder keeps the moments in memory (poses, door bits, the scans' floats) and writes the
// file only when asked, so that an experiment can record every episode and keep the ones it
// draws. Recording reads the world; it never changes what the simulation does.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tmprl/sim/world.hpp"

namespace tmprl::learning {

inline constexpr const char* kRecordingFormat = "tmprl-recording";
/// 2: the header's time of day is "time_of_day" (1: "start_of_day"), cylinders are drawn, the
/// outcome is an ActionStatus name. Version 1 files are still read.
inline constexpr int kRecordingVersion = 2;

/// The world as a recording draws it (not enough to run it).
struct RecordingHeader {
  struct Lidar {
    int rays = 0;
    double angle_min = 0.0, angle_increment = 0.0, range_max = 0.0;
  };
  /// A box: centre, half length along its yaw, half width across it (walls, box obstacles).
  struct Box {
    double x = 0.0, y = 0.0, half_length = 0.0, half_width = 0.0, yaw = 0.0;
  };
  struct Cylinder {
    double x = 0.0, y = 0.0, radius = 0.0;
  };
  struct Leaf {
    int hinge_end = 0;
    double toward = 1.0;
    double open_angle = 0.0;
  };
  struct Door {
    std::string name;
    world::Vec2 center = world::Vec2::Zero();
    double yaw = 0.0, width = 1.0, thickness = 0.05;
    std::optional<Leaf> leaf;  ///< a hinged door's: frames carry its angle
  };
  struct Region {
    std::string name;
    world::Polygon polygon;
  };
  std::string title, world;
  double time_of_day = 0.0;  ///< at t = 0, seconds since the first midnight
  double robot_radius = 0.25;
  Lidar lidar;
  std::vector<Box> walls;
  std::vector<Cylinder> cylinders;
  std::vector<Door> doors;
  std::vector<Region> regions;
  bool people = false;  ///< the world has people: frames carry their positions
  double person_radius = 0.25;
  /// A fleet's robots (docs/fleet.md), the recorded one first: frames carry the others'
  /// poses. Empty in a world of one robot.
  struct FleetRobot {
    std::string name;
    double radius = 0.25;
  };
  std::vector<FleetRobot> fleet;
};

struct RecordedFrame {
  double t = 0.0;
  world::Pose2 pose;
  std::vector<std::uint8_t> doors;  ///< per door, 1 when open
  std::string action;
  std::vector<double> leaves;        ///< per door, the leaf's angle (worlds with hinged doors)
  std::vector<world::Vec2> people;   ///< those present (worlds with people)
  std::vector<world::Pose2> others;  ///< a fleet's other robots, in the header's order after the first
};
struct RecordedScan {
  double t = 0.0;
  world::Pose2 from;
  std::vector<double> ranges;
};
struct RecordedPath {
  double t = 0.0;
  std::vector<world::Vec2> points;
};

struct Recording {
  RecordingHeader header;
  std::vector<RecordedFrame> frames;  ///< in time order, one per time
  std::vector<RecordedScan> scans;
  std::vector<RecordedPath> paths;
  std::string outcome;
  double sim_time = 0.0;

  /// The recording's length in simulated seconds.
  double duration() const;
  /// The last frame, scan or path at or before t; -1 when none.
  int frameAt(double t) const;
  int scanAt(double t) const;
  int pathAt(double t) const;
  /// The robot at simulated time t: a recorded frame, or between two, linearly (yaw the short way).
  world::Pose2 poseAt(double t) const;
};

class Recorder {
 public:
  /// Starts a recording at the world's current time, which becomes t = 0, of robot `robot` (in a
  /// fleet: the header's fleet and each frame's others then list the other robots after it).
  void begin(const sim::World& world, const std::string& title, int robot = 0);
  bool active() const { return active_; }
  /// One control tick: the robot's pose, every door's state and the current action; the
  /// latest scan when the lidar took a new one since the last tick. One frame per time.
  void tick(const sim::World& world, const std::string& action);
  /// A path planned at world time `when`.
  void path(double when, const std::vector<world::Vec2>& points);
  /// Ends the recording with the outcome (an ActionStatus name), at the world's current time.
  void end(const sim::World& world, const std::string& outcome);
  /// The recording so far, as it will be written.
  Recording recording() const;
  /// Writes the recording, whole or not at all (FILE.part, then renamed). Throws
  /// std::runtime_error when it cannot.
  void write(const std::filesystem::path& file) const;

 private:
  struct Frame {
    double t;
    world::Pose2 pose;
    std::vector<std::uint8_t> doors;
    int action;
    std::vector<world::Vec2> people;
    std::vector<double> leaves;
    std::vector<world::Pose2> others;
  };
  struct Scan {
    double t;
    world::Pose2 from;
    std::vector<float> ranges;
  };
  bool active_ = false;
  int robot_ = 0;        // the recorded robot
  bool hinged_ = false;  // the world has hinged doors: frames carry leaf angles
  RecordingHeader header_;
  double t0_ = 0.0, last_t_ = -1.0;
  world::PeopleRecord people_now_;  // scratch
  std::int64_t last_scan_ = 0;
  std::vector<std::string> actions_;
  std::vector<Frame> frames_;
  std::vector<Scan> scans_;
  std::vector<RecordedPath> paths_;
  std::string outcome_;
  double sim_time_ = 0.0;
};

/// Writes a recording, whole or not at all (FILE.part, then renamed), gzip-compressed. Throws
/// std::runtime_error when it cannot.
void writeRecording(const Recording& recording, const std::filesystem::path& file);
/// Reads a recording (of this version or an earlier one). A missing, truncated or foreign file
/// throws world::LoadError with the reason at the file's line.
Recording readRecording(const std::filesystem::path& file);
/// The recording as the viewer page reads it: {"header", "frames", "scans", "paths", "end"},
/// each as its line of the file.
nlohmann::json recordingJson(const Recording& recording);

}  // namespace tmprl::learning
