#pragma once
// Reads a robot model from an already-parsed YAML node (the model file's root, or a robot
// block inlined in a world file).
#include "tmprl/world/robot_model.hpp"
#include "tmprl/world/yaml_reader.hpp"

namespace tmprl::world {
/// `prefix` is the key path of `root` in diagnostics ("robot" inside a world file).
void readRobotModel(yaml::Context& ctx, const YAML::Node& root, RobotModel& model, const std::string& prefix);
}  // namespace tmprl::world
