#include "gl/headless_warp.h"

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "gl/osmesa_context.h"
#include "gl/warp_renderer.h"

namespace mien::gl {
namespace {

/// One context and renderer per process, made on first use (shader compilation under
/// llvmpipe costs tens of milliseconds; a batch of warps should pay it once).
struct Headless {
  OsMesaContext context;
  WarpRenderer renderer;
};

std::mutex headless_mutex;

Headless& headless() {
  // Intentionally never destroyed: at exit Mesa may already have torn itself down.
  static Headless* instance = nullptr;
  static std::optional<std::string> failure;
  if (instance) {
    instance->context.make_current();  // another thread may call us next time
    return *instance;
  }
  if (failure) throw GlUnavailable(*failure);
  try {
    instance = new Headless();
  } catch (const GlUnavailable& e) {
    failure = e.what();
    throw;
  }
  return *instance;
}

}  // namespace

Image warp_image_headless(const Image& source, const std::vector<Vec2>& from,
                          const std::vector<Vec2>& to, const std::vector<Triangle>& triangles) {
  return warp_image_headless(source, from, to, triangles, ImageLayer{});
}

Image warp_image_headless(const Image& source, const std::vector<Vec2>& from,
                          const std::vector<Vec2>& to, const std::vector<Triangle>& triangles,
                          const ImageLayer& layer) {
  std::lock_guard<std::mutex> lock(headless_mutex);
  Headless& h = headless();
  h.renderer.set_source(source);
  h.renderer.set_mesh(from, triangles);
  h.renderer.set_destination(to);
  h.renderer.set_layer(layer);
  h.renderer.render();
  return h.renderer.read_back();
}

}  // namespace mien::gl
