// tmprl replay RECORDING [--html OUT.html] [--video OUT.mp4] [--gif OUT.gif] [--speed S]
//   [--view top|follow|perspective] [--size WxH] [--fps N]: a recorded drive (tmprl navigate
// --record) as one self-contained page to watch in a browser, offline, and as an H.264 video or
// a GIF (docs/rendering.md, "Replays"). A missing, truncated or foreign recording is exit 2, and
// no output file is left behind.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <tmprl/atomic_file.hpp>

#include "commands.hpp"
#include "media/replay.hpp"
#include "media/video.hpp"

namespace tmprl::cli {
namespace {

namespace fs = std::filesystem;

struct ReplayArgs {
  std::string recording, html, video, gif, png;
  double png_time = 0.0;
  double speed = 1.0;
  std::string view = "top";
  std::string size;
  int fps = 0;  // 0: 30 for a video, 10 for a GIF
  bool no_lidar = false, no_path = false;
};

ReplayView viewOf(const ReplayArgs& a, int width, int height) {
  ReplayView view;
  view.kind = a.view == "follow"        ? ReplayView::Kind::Follow
              : a.view == "perspective" ? ReplayView::Kind::Perspective
                                        : ReplayView::Kind::Top;
  view.width = width;
  view.height = height;
  view.lidar = !a.no_lidar;
  view.path = !a.no_path;
  return view;
}

// A video or GIF of the options' size, speed and view.
void writeVideo(const Recording& r, const ReplayArgs& a, const std::string& file, bool gif) {
  VideoOptions vo;
  vo.file = file;
  vo.fps = a.fps > 0 ? a.fps : gif ? 10 : 30;
  vo.width = gif ? 640 : 1280;
  vo.height = gif ? 360 : 720;
  if (!a.size.empty() && std::sscanf(a.size.c_str(), "%dx%d", &vo.width, &vo.height) != 2)
    throw ExitError(2, "--size takes WxH, for example 1280x720, not '" + a.size + "'");
  if (vo.width < 64 || vo.height < 64 || vo.width > 7680 || vo.height > 4320)
    throw ExitError(2, "--size " + a.size + " is outside 64x64 .. 7680x4320");
  const long frames = writeReplayVideo(r, viewOf(a, vo.width, vo.height), file, a.speed, vo.fps);
  std::cout << fmt::format(
      "{}: {} frames at {} fps, {:.2f} s of video for {:.2f} s simulated ({}x speed, {} view)\n", file,
      frames, vo.fps, static_cast<double>(frames) / vo.fps, r.duration(), a.speed, a.view);
}

void run(const ReplayArgs& a) {
  if (a.html.empty() && a.video.empty() && a.gif.empty())
    if (a.png.empty())
      throw ExitError(2, "replay: give --html OUT.html, --video OUT.mp4, --gif OUT.gif or --png OUT.png");
  const Recording r = learning::readRecording(a.recording);
  if (!a.html.empty()) {
    writeAtomically(a.html, replayHtml(r));
    std::cout << a.html << ": " << r.frames.size() << " frames, " << r.scans.size() << " scans, "
              << r.sim_time << " s simulated\n";
  }
  if (!a.png.empty()) {
    ReplayFrames draw(r, viewOf(a, 1280, 720));
    const std::string part = a.png + ".part";
    render::writePng(part, draw.at(std::min(a.png_time, r.duration())));
    std::filesystem::rename(part, a.png);
    std::cout << a.png << ": the " << a.view << " view at t = " << a.png_time << " s\n";
  }
  if (!a.video.empty()) writeVideo(r, a, a.video, false);
  if (!a.gif.empty()) writeVideo(r, a, a.gif, true);
}

}  // namespace

void addReplayCommand(CLI::App& app) {
  auto args = std::make_shared<ReplayArgs>();
  auto* cmd = app.add_subcommand("replay", "Replay a recorded drive: an interactive page for a browser");
  cmd->add_option("recording", args->recording, "A recording (tmprl navigate --record FILE)")->required();
  cmd->add_option("--html", args->html, "Write one self-contained HTML viewer here");
  cmd->add_option("--video", args->video, "Write an H.264 video here (.mp4)");
  cmd->add_option("--gif", args->gif, "Write an animated GIF here, for short clips (640x360, 10 fps)");
  cmd->add_option("--speed", args->speed, "Simulated seconds per second of video (default 1)")
      ->check(CLI::Range(0.01, 1000.0));
  cmd->add_option("--view", args->view,
                  "top: the whole map; follow: a window around the robot; perspective: behind it")
      ->check(CLI::IsMember({"top", "follow", "perspective"}));
  cmd->add_option("--size", args->size, "Frame size WxH (default 1280x720; GIF 640x360)");
  cmd->add_option("--fps", args->fps, "Video frames per second (default 30; GIF 10)")
      ->check(CLI::Range(1, 120));
  cmd->add_option("--png", args->png, "Write one frame as a PNG (1280x720), at --png-time");
  cmd->add_option("--png-time", args->png_time, "Simulated time of the --png frame, seconds");
  cmd->add_flag("--no-lidar", args->no_lidar, "Leave the lidar rays out of the video");
  cmd->add_flag("--no-path", args->no_path, "Leave the planned path out of the video");
  cmd->callback([args] { run(*args); });
}

}  // namespace tmprl::cli
