#pragma once
// Recordings (docs/rendering.md, "Recordings"): everything needed to replay a drive, one JSON
// object per line. The first line describes the world as drawn (walls, doors, regions, the
// robot and its lidar); then, in time order, a frame per control tick ({"t", "pose", "doors",
// "action"}), a scan at the lidar's rate ({"t", "scan"}), the planned path ({"t", "path"});
// the last line, {"end": true, "outcome", "sim_time"}, marks a complete file. Times are
// simulated seconds from the start of the recording.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tmprl/sim/world.hpp"

namespace tmprl::cli {

inline constexpr const char* kRecordingFormat = "tmprl-recording";
inline constexpr int kRecordingVersion = 1;

/// Writes a recording as the drive runs. The file appears complete or not at all: it is
/// written as FILE.part and renamed by finish().
class RecordingWriter {
 public:
  RecordingWriter(const std::filesystem::path& file, const sim::World& world, const std::string& title);
  /// One control tick: the robot's pose, every door's state and the current action; the latest
  /// scan when the lidar took a new one since the last call.
  void tick(const sim::World& world, double t, const std::string& action);
  void path(double t, const std::vector<world::Vec2>& points);
  void finish(const std::string& outcome, double sim_time);

 private:
  void line(const nlohmann::json& j);
  std::filesystem::path file_, part_;
  std::ofstream out_;
  double t0_ = 0.0;
  std::uint64_t last_scan_ = 0;
  double last_t_ = -1.0;  // of the last frame: one frame per time
};

/// A recording read back and checked.
struct Recording {
  nlohmann::json header;
  std::vector<nlohmann::json> frames, scans, paths;
  nlohmann::json end;
};

/// Reads a recording; a missing, truncated or foreign file throws ExitError(2) with the reason
/// and the file's line.
Recording readRecording(const std::filesystem::path& file);

}  // namespace tmprl::cli
