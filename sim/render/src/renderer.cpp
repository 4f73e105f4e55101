#include "tmprl/render/renderer.hpp"

#include <stdexcept>

#include "renderer_impl.hpp"

namespace tmprl::render {

Rgba Palette::trajectory(std::size_t i) {
  static const Rgba colours[] = {{31, 119, 180, 255}, {255, 127, 14, 255}, {148, 103, 189, 255},
                                 {23, 190, 207, 255}, {140, 86, 75, 255},  {227, 119, 194, 255},
                                 {188, 189, 34, 255}, {127, 127, 127, 255}};
  return colours[i % (sizeof(colours) / sizeof(colours[0]))];
}

Rgba Palette::fleet(std::size_t r) {
  static const Rgba colours[] = {robot,
                                 {31, 119, 180, 255},
                                 {148, 103, 189, 255},
                                 {23, 190, 207, 255},
                                 {140, 86, 75, 255},
                                 {227, 119, 194, 255}};
  return colours[r % (sizeof(colours) / sizeof(colours[0]))];
}

Rgba Palette::region(std::size_t i) {
  // Pastels, twelve of them, so that neighbours rarely share one.
  static const Rgba colours[] = {{174, 199, 232, 255}, {255, 187, 120, 255}, {152, 223, 138, 255},
                                 {255, 152, 150, 255}, {197, 176, 213, 255}, {196, 156, 148, 255},
                                 {247, 182, 210, 255}, {219, 219, 141, 255}, {158, 218, 229, 255},
                                 {199, 199, 199, 255}, {255, 221, 153, 255}, {170, 225, 200, 255}};
  return colours[i % (sizeof(colours) / sizeof(colours[0]))];
}

Renderer::Renderer(int width, int height) : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  if (width < 16 || height < 16) throw std::invalid_argument("Renderer: image too small");
  impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!impl_->context) throw std::runtime_error("OSMesa could not create a context (libosmesa6)");
  impl_->buffer.resize(4u * width * height);
}

Renderer::~Renderer() {
  if (impl_->context) OSMesaDestroyContext(impl_->context);
}

Eigen::Vector2d Renderer::toPixel(const Vec2& p) const {
  return impl_->map.toPixel(p);
}

}  // namespace tmprl::render
