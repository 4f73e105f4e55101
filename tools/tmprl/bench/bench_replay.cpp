// bench replay: how fast a recording becomes a video. A drive across the office is recorded
// (as tmprl navigate --record does), then its frames are drawn off-screen at 1280x720 and
// encoded to H.264, as tmprl replay --video does: frames per second, against the bound of 60.
#include <unistd.h>

#include <filesystem>

#include "bench/bench.hpp"
#include "commands.hpp"
#include "media/replay.hpp"
#include "media/video.hpp"
#include "tmprl/planning/navigator.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::cli {

nlohmann::json benchReplay(const BenchOptions& options) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("tmprl-bench-replay-" + std::to_string(::getpid()));
  const auto spec =
      world::loadWorld(world::resolveWorldPath(options.world.empty() ? "office" : options.world));
  sim::World world(spec, options.seed);
  world.stepFor(world.requestAllOpen() - world.time() + world.dt());
  planning::MotionPlanner planner(spec, options.seed);
  planning::NavigatorConfig config;
  learning::Recorder rec;
  config.on_tick = [&](sim::World& w, double) { rec.tick(w, "navigate to mail_room"); };
  planning::Navigator navigator(world, planner, config);
  const double start = world.time();
  rec.begin(world, "bench replay");
  planning::NavGoal goal;
  goal.pose = spec.landmarks[std::max(0, spec.landmarkIndex("mail_room"))].pose;
  const planning::NavResult nav = navigator.navigate(goal);
  rec.path(start, nav.path);
  rec.end(world, planning::toString(nav.outcome));
  rec.write(dir / "drive.rec");
  const Recording r = learning::readRecording(dir / "drive.rec");

  // The video: frames at 30 fps of video, 2 simulated seconds per second.
  ReplayView view;
  const int fps = 30;
  const double speed = 2.0, duration = r.duration();
  const long frames =
      std::max(1L, static_cast<long>(std::min(duration * fps / speed, 600.0 * options.scale)));
  ReplayFrames draw(r, view);
  VideoOptions vo;
  vo.file = (dir / "drive.mp4").string();
  vo.fps = fps;
  draw.at(0.0);  // warm up (llvmpipe builds its shaders on first use)
  VideoEncoder enc(vo);
  double render_ms = 0.0, encode_ms = 0.0;
  const auto t0 = BenchClock::now();
  for (long k = 0; k < frames; ++k) {
    auto t = BenchClock::now();
    const render::Image img = draw.at(k * speed / fps);
    render_ms += msSince(t);
    t = BenchClock::now();
    enc.add(img);
    encode_ms += msSince(t);
  }
  enc.finish();
  const double wall_s = msSince(t0) / 1e3;
  const auto bytes = fs::file_size(vo.file);
  fs::remove_all(dir);
  const double fps_measured = frames / wall_s;
  return {{"frames", frames},
          {"size", {vo.width, vo.height}},
          {"codec", enc.codecName()},
          {"fps", fps_measured},
          {"render_ms_per_frame", render_ms / frames},
          {"encode_ms_per_frame", encode_ms / frames},
          {"video_bytes", bytes},
          {"drive", {{"outcome", planning::toString(nav.outcome)}, {"sim_s", nav.sim_time}}},
          {"fps_over_target", fps_measured / 60.0},
          {"targets", {{"fps", 60.0}}}};
}

}  // namespace tmprl::cli
