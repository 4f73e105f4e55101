#pragma once
// The image of a map_server map, read as grey levels (private to tmprl::world): binary or
// ASCII PGM (8 or 16 bit), or PNG (the colour channels averaged, as map_server does).

#include <filesystem>
#include <string>
#include <vector>

namespace tmprl::world {

struct GrayImage {
  int width = 0, height = 0;
  std::vector<double> value;  // 0..255, row 0 at the top
};

/// Reads a map image by its extension (.png, else PGM). Returns an empty image and sets `why`
/// on failure: a missing or truncated file, a bad header, or more pixels than the file holds.
GrayImage readMapImage(const std::filesystem::path& file, std::string& why);

}  // namespace tmprl::world
