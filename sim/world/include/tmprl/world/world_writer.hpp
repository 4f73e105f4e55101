#pragma once
// Writing a WorldSpec back out as a world file (docs/world-format.md), for `tmprl import-ros`:
// every wall, region, door and landmark explicit, so that the file can be edited by hand and
// loads to the same world.

#include <string>

#include "tmprl/world/world_spec.hpp"

namespace tmprl::world {

/// The world as world-file YAML. `robot_ref` is written as the `robot:` path (relative to the
/// file's folder); `header` is written first as comment lines. Numbers are written in their
/// shortest exact form, so that loading the text gives the same doubles.
std::string worldToYaml(const WorldSpec& world, const std::string& robot_ref, const std::string& header = "");

}  // namespace tmprl::world
