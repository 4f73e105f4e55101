#pragma once
// Loading and validating world files. Every problem is reported as
// `file:line:col: error: message (path)`; all of them are gathered before LoadError is thrown.

#include <filesystem>
#include <string>
#include <vector>

#include "tmprl/world/world_spec.hpp"

namespace tmprl::world {

/// Loads and validates a world file. A relative `robot:` path resolves against the world
/// file's folder. Throws LoadError.
WorldSpec loadWorld(const std::filesystem::path& file);

/// Parses world text; `file_name` is used in diagnostics and `base_dir` resolves the robot.
WorldSpec parseWorld(const std::string& text, const std::string& file_name,
                     const std::filesystem::path& base_dir);

/// Runs the geometric checks on an already-built spec (used by loaders of other formats)
/// and fills region_component. Throws LoadError.
void validateWorld(WorldSpec& spec);

/// Resolves a world argument: an existing path, or a name looked up in the worlds/ folder.
std::filesystem::path resolveWorldPath(const std::string& name_or_path);
/// A data file named by a config: `path` if absolute, else beside the config (`beside`/path) when
/// it is there, else under the project's data folder (as worlds are found), else beside.
std::filesystem::path resolveDataPath(const std::string& path, const std::filesystem::path& beside);

/// The world files in the worlds/ folder (TMPRL_DATA_DIR first, then the source tree), sorted.
std::vector<std::filesystem::path> worldFiles();

}  // namespace tmprl::world
