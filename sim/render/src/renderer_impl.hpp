#pragma once
// The renderer's state (private to tmprl::render): the OSMesa context and its frame, the font,
// and the last top-down map's transform.

#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

#include "gl_draw.hpp"
#include "tmprl/render/font.hpp"
#include "tmprl/render/renderer.hpp"

namespace tmprl::render {

struct Renderer::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;
  Font font;
  MapTransform map;  // of the last top-down image
};

}  // namespace tmprl::render
