#pragma once
// The renderer's state (private to tmprl::render): the top-down map's Cairo canvas and its
// last transform, the font, and the perspective view, which lives in a module of its own.
//
// The perspective view draws with OSMesa, which brings LLVM 15 with it: some 60 MB resident as
// soon as it is loaded, before anything is drawn. So it is not linked into the library. The
// first perspective() loads libtmprl_render_gl.so (perspective.cpp) from beside this library,
// and a process that draws only maps, or no pictures, never loads OSMesa.

#include <memory>

#include "map_painter.hpp"
#include "perspective_view.hpp"
#include "tmprl/render/font.hpp"
#include "tmprl/render/renderer.hpp"

namespace tmprl::render {

struct Renderer::Impl {
  Impl(int width, int height) : canvas(width, height) {}
  MapCanvas canvas;
  Font font;
  MapTransform map;                        // of the last top-down image
  std::unique_ptr<PerspectiveView> scene;  // made by the first perspective()
};

}  // namespace tmprl::render
