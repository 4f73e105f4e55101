#include "tmprl/render/image.hpp"

#include <png.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "tmprl/world/png_file.hpp"

namespace tmprl::render {

Image::Image(int width, int height, Rgba fill)
    : width_(width), height_(height), pixels_(4u * width * height) {
  for (std::size_t i = 0; i < pixels_.size(); i += 4) {
    pixels_[i] = fill.r;
    pixels_[i + 1] = fill.g;
    pixels_[i + 2] = fill.b;
    pixels_[i + 3] = fill.a;
  }
}

Rgba Image::at(int x, int y) const {
  const std::size_t i = 4u * (static_cast<std::size_t>(y) * width_ + x);
  return {pixels_[i], pixels_[i + 1], pixels_[i + 2], pixels_[i + 3]};
}

void Image::set(int x, int y, Rgba c) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  const std::size_t i = 4u * (static_cast<std::size_t>(y) * width_ + x);
  pixels_[i] = c.r;
  pixels_[i + 1] = c.g;
  pixels_[i + 2] = c.b;
  pixels_[i + 3] = c.a;
}

void Image::blend(int x, int y, Rgba c, double alpha) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_ || alpha <= 0.0) return;
  const std::size_t i = 4u * (static_cast<std::size_t>(y) * width_ + x);
  const double a = std::min(1.0, alpha * c.a / 255.0);
  pixels_[i] = static_cast<std::uint8_t>(pixels_[i] + (c.r - pixels_[i]) * a + 0.5);
  pixels_[i + 1] = static_cast<std::uint8_t>(pixels_[i + 1] + (c.g - pixels_[i + 1]) * a + 0.5);
  pixels_[i + 2] = static_cast<std::uint8_t>(pixels_[i + 2] + (c.b - pixels_[i + 2]) * a + 0.5);
  pixels_[i + 3] = 255;
}

void Image::fillRect(int x0, int y0, int x1, int y1, Rgba c) {
  for (int y = std::max(0, y0); y < std::min(height_, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(width_, x1); ++x) set(x, y, c);
}

void writePng(const std::string& path, const Image& image, int compression) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write " + path);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    throw std::runtime_error("cannot encode PNG " + path);
  }
  png_init_io(png, f);
  png_set_compression_level(png, compression);
  png_set_filter(png, 0, PNG_FILTER_SUB);  // cheap, and it suits flat-coloured maps
  png_set_IHDR(png, info, image.width(), image.height(), 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height(); ++y)
    png_write_row(png,
                  const_cast<png_bytep>(image.data() + 4u * static_cast<std::size_t>(y) * image.width()));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + path);
}

Image readPng(const std::string& path) {
  const world::RgbaPixels pixels = world::readPngFile(path);
  Image out(pixels.width, pixels.height);
  std::copy(pixels.rgba.begin(), pixels.rgba.end(), out.data());
  return out;
}

}  // namespace tmprl::render
