#pragma once
// Reading PNG files (libpng): map images of real floors, and pictures read back by tests.
// Writing them is the renderer's (tmprl/render/image.hpp).

#include <cstdint>
#include <string>
#include <vector>

namespace tmprl::world {

/// 8-bit RGBA pixels, top row first.
struct RgbaPixels {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  ///< 4 bytes per pixel, row-major
};

/// Reads any PNG as 8-bit RGBA. Throws std::runtime_error naming the file when it cannot.
RgbaPixels readPngFile(const std::string& path);

}  // namespace tmprl::world
