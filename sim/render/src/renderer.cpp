#include "tmprl/render/renderer.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "renderer_impl.hpp"

namespace tmprl::render {
namespace {

// The perspective module's entry point, loaded once per process and kept: beside the library
// that holds this function, else where the build left it (a static build), else by name.
MakePerspectiveView perspectiveModule() {
  static MakePerspectiveView make = [] {
    std::vector<std::string> tried;
    Dl_info self{};
    if (dladdr(reinterpret_cast<void*>(&perspectiveModule), &self) && self.dli_fname)
      tried.push_back((std::filesystem::path(self.dli_fname).parent_path() / kPerspectiveModule).string());
    tried.push_back(TMPRL_RENDER_GL_BUILT);
    tried.push_back(kPerspectiveModule);
    std::string why;
    for (const std::string& file : tried) {
      if (file.find('/') != std::string::npos && !std::filesystem::exists(file)) continue;
      if (void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL)) {
        if (void* entry = dlsym(handle, kPerspectiveEntry))
          return reinterpret_cast<MakePerspectiveView>(entry);
        why = dlerror();
      } else {
        why = dlerror();
      }
    }
    throw std::runtime_error(std::string("perspective views need ") + kPerspectiveModule +
                             " (OSMesa), which did not load: " + (why.empty() ? "not found" : why));
  }();
  return make;
}

}  // namespace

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

Renderer::Renderer(int width, int height) : width_(width), height_(height) {
  if (width < 16 || height < 16) throw std::invalid_argument("Renderer: image too small");
  impl_ = std::make_unique<Impl>(width, height);
}

Renderer::~Renderer() = default;

Image Renderer::perspective(const PerspectiveScene& scene) {
  if (!scene.world) throw std::invalid_argument("Renderer: no world");
  if (!impl_->scene) impl_->scene.reset(perspectiveModule()(width_, height_));
  Image img = impl_->scene->draw(scene);
  if (!scene.title.empty()) impl_->font.draw(img, kPad, kTitle - 8, scene.title, 18, {20, 20, 20, 255});
  return img;
}

Eigen::Vector2d Renderer::toPixel(const Vec2& p) const {
  return impl_->map.toPixel(p);
}

}  // namespace tmprl::render
