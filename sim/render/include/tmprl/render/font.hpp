#pragma once
// Text drawn into an Image with FreeType, from a Debian font (fonts-dejavu-core): titles,
// labels and legends of the renderer's pictures.

#include <memory>
#include <string>

#include "tmprl/render/image.hpp"

namespace tmprl::render {

/// A TrueType face rendered by FreeType. Not thread-safe; one per renderer.
class Font {
 public:
  /// Opens `file`, or the default DejaVu Sans when empty. Throws std::runtime_error naming the
  /// file when it cannot.
  explicit Font(const std::string& file = "");
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// Draws `text` with its baseline starting at (x, y) in pixels (y down), `size` pixels high.
  /// Returns the advance in pixels.
  int draw(Image& image, int x, int y, const std::string& text, int size, Rgba colour);
  /// The advance of `text` without drawing it.
  int measure(const std::string& text, int size);
  static std::string defaultFile();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tmprl::render
