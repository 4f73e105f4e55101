#include "tmprl/world/png_file.hpp"

#include <png.h>

#include <stdexcept>

namespace tmprl::world {

RgbaPixels readPngFile(const std::string& path) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str()))
    throw std::runtime_error("cannot read PNG " + path);
  img.format = PNG_FORMAT_RGBA;
  RgbaPixels out;
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  out.rgba.resize(4u * img.width * img.height);
  if (!png_image_finish_read(&img, nullptr, out.rgba.data(), 0, nullptr)) {
    png_image_free(&img);
    throw std::runtime_error("cannot decode PNG " + path);
  }
  return out;
}

}  // namespace tmprl::world
