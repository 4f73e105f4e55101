// bench render: milliseconds per 1024x768 top-down PNG of the largest built-in world with a
// long drive on it, render plus encode, against the bound of 25 ms; and the same
// encoded at zlib's default level 6, as the baseline that the fast setting is measured against.
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "bench/bench.hpp"
#include "tmprl/render/renderer.hpp"
#include "tmprl/world/world_loader.hpp"

namespace tmprl::cli {

nlohmann::json benchRender(const BenchOptions& options) {
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point t0) {
    return 1e3 * std::chrono::duration<double>(Clock::now() - t0).count();
  };
  const world::WorldSpec world =
      world::loadWorld(world::resolveWorldPath(options.world.empty() ? "office" : options.world));
  // A drive that visits every landmark and door approach pose in turn.
  render::LabelledPath drive;
  drive.label = "a drive";
  for (const auto& l : world.landmarks) drive.points.push_back(l.pose.position);
  for (const auto& d : world.doors) drive.points.push_back(d.approach[0].position);
  render::TopDownScene scene;
  scene.world = &world;
  scene.trajectories = {drive};
  scene.title = world.name;
  render::Renderer renderer(1024, 768);
  const std::string file =
      (std::filesystem::temp_directory_path() / ("tmprl-bench-render-" + std::to_string(::getpid()) + ".png"))
          .string();
  const int n = std::max(3, static_cast<int>(std::lround(20 * options.scale)));
  renderer.topDown(scene);  // warm up (first use builds llvmpipe's shaders)
  double render = 0.0, encode = 0.0, encode_default = 0.0;
  for (int i = 0; i < n; ++i) {
    auto t0 = Clock::now();
    const render::Image img = renderer.topDown(scene);
    render += ms(t0);
    t0 = Clock::now();
    render::writePng(file, img, 1);
    encode += ms(t0);
    t0 = Clock::now();
    render::writePng(file, img, 6);
    encode_default += ms(t0);
  }
  const auto bytes = std::filesystem::file_size(file);
  std::filesystem::remove(file);
  return {{"world", world.name},
          {"width", 1024},
          {"height", 768},
          {"images", n},
          {"ms_render", render / n},
          {"ms_encode", encode / n},
          {"ms_per_png", (render + encode) / n},
          {"ms_per_png_zlib6", (render + encode_default) / n},
          {"png_bytes_zlib6", bytes},
          {"target_ms_per_png", 25.0},
          {"ratio_to_target", (render + encode) / n / 25.0}};
}

}  // namespace tmprl::cli
