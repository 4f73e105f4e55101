#include "tmprl/render/font.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <filesystem>
#include <map>
#include <stdexcept>
#include <vector>

namespace tmprl::render {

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
          for (int c = 0; c < out.width; ++c)
            out.coverage.push_back(g->bitmap.buffer[r * g->bitmap.pitch + c]);
      }
    }
    return it->second;
  }
};

std::string Font::defaultFile() {
  for (const char* p :
       {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf"})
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

}  // namespace tmprl::render
