#pragma once
// Between the renderer and its perspective module (private to tmprl::render): the view's
// interface and the module's entry point (renderer_impl.hpp says why it is a module).

#include "tmprl/render/renderer.hpp"

namespace tmprl::render {

/// The perspective view's drawing: the scene into an image of the size it was made for,
/// without the title (the renderer writes it with its font).
class PerspectiveView {
 public:
  virtual ~PerspectiveView() = default;
  virtual Image draw(const PerspectiveScene& scene) = 0;
};

/// The module's one entry point: a view of width x height pixels. Throws std::runtime_error.
using MakePerspectiveView = PerspectiveView* (*)(int width, int height);
inline constexpr const char* kPerspectiveModule = "libtmprl_render_gl.so";
inline constexpr const char* kPerspectiveEntry = "tmprl_render_gl_make_perspective_view";

}  // namespace tmprl::render
