#pragma once
// Recordings (docs/rendering.md, "Recordings"): everything needed to replay a drive or an
// episode, one JSON object per line. The first line describes the world as drawn (walls, doors,
// regions, the robot and its lidar); then, in time order, a frame per control tick ({"t",
// "pose", "doors", "action", and "people" where anyone walks}), a scan at the lidar's rate ({"t", "scan",
// "from"}) and each planned path ({"t", "path"}); the last line, {"end": true, "outcome", "sim_time"}, marks
// a complete file. Times are simulated seconds from the start of the recording.
//
// A Recorder keeps the moments in memory (poses, door bits, the scans' floats) and writes the
// file only when asked, so that an experiment can record every episode and keep the ones it
// draws. Recording reads the world; it never changes what the simulation does.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tmprl/sim/world.hpp"

namespace tmprl::learning {

inline constexpr const char* kRecordingFormat = "tmprl-recording";
inline constexpr int kRecordingVersion = 1;

class Recorder {
 public:
  /// Starts a recording at the world's current time, which becomes t = 0.
  void begin(const sim::World& world, const std::string& title);
  bool active() const { return active_; }
  /// One control tick: the robot's pose, every door's state and the current action; the
  /// latest scan when the lidar took a new one since the last tick. One frame per time.
  void tick(const sim::World& world, const std::string& action);
  /// A path planned at world time `when`.
  void path(double when, const std::vector<world::Vec2>& points);
  /// Ends the recording with the outcome, at the world's current time.
  void end(const sim::World& world, const std::string& outcome);
  /// Writes the recording, whole or not at all (FILE.part, then renamed). Throws
  /// std::runtime_error when it cannot.
  void write(const std::filesystem::path& file) const;

 private:
  struct Frame {
    double t;
    world::Pose2 pose;
    std::vector<std::uint8_t> doors;
    int action;
    std::vector<world::Vec2> people;  ///< positions of those present (worlds with people)
    std::vector<double> leaves;       ///< each door's leaf angle, rad (worlds with hinged doors)
  };
  struct Scan {
    double t;
    world::Pose2 from;
    std::vector<float> ranges;
  };
  struct Path {
    double t;
    std::vector<world::Vec2> points;
  };
  bool active_ = false;
  bool hinged_ = false;  // the world has hinged doors: frames carry leaf angles
  nlohmann::json header_;
  double t0_ = 0.0, last_t_ = -1.0;
  double person_radius_ = 0.25;
  world::PeopleRecord people_now_;  // scratch
  std::int64_t last_scan_ = 0;
  std::vector<std::string> actions_;
  std::vector<Frame> frames_;
  std::vector<Scan> scans_;
  std::vector<Path> paths_;
  std::string outcome_;
  double sim_time_ = 0.0;
};

/// A recording read back and checked.
struct Recording {
  nlohmann::json header;
  std::vector<nlohmann::json> frames, scans, paths;
  nlohmann::json end;
};

/// Reads a recording. A missing, truncated or foreign file throws world::LoadError with the
/// reason at the file's line.
Recording readRecording(const std::filesystem::path& file);

}  // namespace tmprl::learning
