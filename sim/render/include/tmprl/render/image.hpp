#pragma once
// Image: an RGBA raster (top row first) and its PNG encoding (libpng). The off-screen renderer
// draws with OSMesa, reads its pixels into an Image, and adds text (font.hpp) and legends.

#include <cstdint>
#include <string>
#include <vector>

namespace tmprl::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba& o) const { return r == o.r && g == o.g && b == o.b && a == o.a; }
};

class Image {
 public:
  Image() = default;
  Image(int width, int height, Rgba fill = {255, 255, 255, 255});
  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ == 0; }
  Rgba at(int x, int y) const;
  void set(int x, int y, Rgba c);
  /// Blends c over the pixel with coverage `alpha` in [0, 1].
  void blend(int x, int y, Rgba c, double alpha);
  void fillRect(int x0, int y0, int x1, int y1, Rgba c);
  std::uint8_t* data() { return pixels_.data(); }
  const std::uint8_t* data() const { return pixels_.data(); }

 private:
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> pixels_;
};

/// Writes a PNG; `compression` is zlib's level (1 is fast, 9 small). Throws std::runtime_error.
void writePng(const std::string& path, const Image& image, int compression = 1);
/// Reads a PNG (for tests and tools). Throws std::runtime_error.
Image readPng(const std::string& path);

}  // namespace tmprl::render
