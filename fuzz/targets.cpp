#include "targets.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tmprl/learning/experiment.hpp"
#include "tmprl/world/ros_map.hpp"
#include "tmprl/world/world_loader.hpp"

#ifndef TMPRL_SOURCE_DATA_DIR
#define TMPRL_SOURCE_DATA_DIR "."
#endif

namespace tmprl::fuzz {

Outcome world(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    world::parseWorld(text, "fuzz-world.yaml", std::filesystem::path(TMPRL_SOURCE_DATA_DIR) / "worlds");
  } catch (const world::LoadError&) {
    return Outcome::Rejected;
  }
  return Outcome::Accepted;
}

Outcome config(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    learning::parseExperimentConfig(text, "fuzz-config.yaml");
  } catch (const world::LoadError&) {
    return Outcome::Rejected;
  }
  return Outcome::Accepted;
}

Outcome occupancyMap(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("tmprl-fuzz-map-" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::atexit([] {  // the process's own folder goes with it
      std::error_code ec;
      fs::remove_all(fs::temp_directory_path() / ("tmprl-fuzz-map-" + std::to_string(::getpid())), ec);
    });
    std::ofstream(d / "map.yaml") << "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                     "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
    return d;
  }();
  std::ofstream(dir / "map.pgm", std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const world::OccupancyMap map = world::loadOccupancyMap(dir / "map.yaml");
    world::mergeBlockedCells(map);
  } catch (const world::LoadError&) {
    return Outcome::Rejected;
  }
  return Outcome::Accepted;
}

}  // namespace tmprl::fuzz
