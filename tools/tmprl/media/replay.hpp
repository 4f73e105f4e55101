#pragma once
// `tmprl replay`: a recording (tmprl/learning/recording.hpp) as an interactive page
// (replay_html.cpp), a video or a GIF (replay_video.cpp, video.cpp).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tmprl/learning/experiment_config.hpp"
#include "tmprl/learning/recording.hpp"
#include "tmprl/render/renderer.hpp"

namespace tmprl::cli {

using learning::Recording;

/// One self-contained HTML page that replays the recording: the map, the robot, its lidar and
/// path, the doors, a timeline with play, pause and speed, and the time and action.
std::string replayHtml(const Recording& recording);

/// The world as the recording drew it: walls, cylinders, doors and regions (enough to draw, not
/// to run).
world::WorldSpec recordedWorld(const Recording& recording);

/// How a video shows the recording: the whole map from above, a window that follows the robot,
/// or the perspective camera behind it.
struct ReplayView {
  enum class Kind { Top, Follow, Perspective };
  Kind kind = Kind::Top;
  int width = 1280, height = 720;
  bool lidar = true, path = true;
};

/// Draws a recording's moments, off-screen.
class ReplayFrames {
 public:
  ReplayFrames(const Recording& recording, const ReplayView& view);
  ~ReplayFrames();
  /// The picture at simulated time t: the map, the doors as they were, the planned path, the
  /// trail, the latest scan's rays, the robot, and the clock and action in the title.
  render::Image at(double t);

 private:
  const Recording& r_;
  ReplayView view_;
  world::WorldSpec world_;
  render::Renderer renderer_;
  std::vector<world::Vec2> trail_;
  world::LidarScan scan_;
};

/// The video of a recording at `speed` simulated seconds per second (frame k shows simulated
/// time k * speed / fps, so it lasts the recording's time / speed). Returns the frame count.
long writeReplayVideo(const Recording& recording, const ReplayView& view, const std::string& file,
                      double speed, int fps);

/// For each agent of an experiment's results in `dir`: the last episode of run 0, from its
/// recording, as replays/AGENT.mp4 (10x, top view) and replays/AGENT.html under `out`.
/// Agents without that recording are skipped. Returns how many were written.
///
/// Each agent's replay is a `tmprl replay` of its own (this program again, as a child process),
/// at most `parallel` at a time: a video's encoder and frames (some 60 MB at 1280x720) are
/// given back when it ends, not kept in the heap of the process that runs the experiments.
int writeAgentReplays(const learning::ExperimentConfig& config, const std::filesystem::path& dir,
                      const std::filesystem::path& out, int parallel = 1);

}  // namespace tmprl::cli
