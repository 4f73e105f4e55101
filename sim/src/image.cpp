#include "tmprl/sim/image.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H
#include <png.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace tmprl::sim {

Image::Image(int width, int height, Rgba fill) : width_(width), height_(height), pixels_(4u * width * height) {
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
    png_write_row(png, const_cast<png_bytep>(image.data() + 4u * static_cast<std::size_t>(y) * image.width()));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + path);
}

Image readPng(const std::string& path) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) throw std::runtime_error("cannot read PNG " + path);
  img.format = PNG_FORMAT_RGBA;
  Image out(static_cast<int>(img.width), static_cast<int>(img.height));
  if (!png_image_finish_read(&img, nullptr, out.data(), 0, nullptr)) {
    png_image_free(&img);
    throw std::runtime_error("cannot decode PNG " + path);
  }
  return out;
}

struct Font::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  struct Glyph {
    int left = 0, top = 0, advance = 0, width = 0, rows = 0;
    std::vector<std::uint8_t> coverage;
  };
  std::map<std::pair<int, unsigned char>, Glyph> cache;  // (size, character) -> rendered glyph

  const Glyph& glyph(int size, unsigned char ch) {
    auto [it, fresh] = cache.try_emplace({size, ch});
    if (fresh) {
      FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(size));
      if (!FT_Load_Char(face, ch, FT_LOAD_RENDER)) {
        const FT_GlyphSlot g = face->glyph;
        Glyph& out = it->second;
        out.left = g->bitmap_left;
        out.top = g->bitmap_top;
        out.advance = static_cast<int>(g->advance.x >> 6);
        out.width = static_cast<int>(g->bitmap.width);
        out.rows = static_cast<int>(g->bitmap.rows);
        for (int r = 0; r < out.rows; ++r)
          for (int c = 0; c < out.width; ++c) out.coverage.push_back(g->bitmap.buffer[r * g->bitmap.pitch + c]);
      }
    }
    return it->second;
  }
};

std::string Font::defaultFile() {
  for (const char* p : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf"})
    if (std::filesystem::exists(p)) return p;
  return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

Font::Font(const std::string& file) : impl_(std::make_unique<Impl>()) {
  const std::string path = file.empty() ? defaultFile() : file;
  if (FT_Init_FreeType(&impl_->library)) throw std::runtime_error("FreeType did not start");
  if (FT_New_Face(impl_->library, path.c_str(), 0, &impl_->face)) {
    FT_Done_FreeType(impl_->library);
    throw std::runtime_error("cannot load font " + path + " (Debian package fonts-dejavu-core)");
  }
}

Font::~Font() {
  if (impl_->face) FT_Done_Face(impl_->face);
  if (impl_->library) FT_Done_FreeType(impl_->library);
}

int Font::draw(Image& image, int x, int y, const std::string& text, int size, Rgba colour) {
  int pen = x;
  for (unsigned char ch : text) {
    const Impl::Glyph& g = impl_->glyph(size, ch);
    for (int row = 0; row < g.rows; ++row)
      for (int col = 0; col < g.width; ++col) {
        const std::uint8_t cov = g.coverage[static_cast<std::size_t>(row) * g.width + col];
        if (cov) image.blend(pen + g.left + col, y - g.top + row, colour, cov / 255.0);
      }
    pen += g.advance;
  }
  return pen - x;
}

int Font::measure(const std::string& text, int size) {
  int pen = 0;
  for (unsigned char ch : text) pen += impl_->glyph(size, ch).advance;
  return pen;
}

}  // namespace tmprl::sim
