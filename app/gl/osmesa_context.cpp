// Only OSMesa's header here: it includes the system GL/gl.h, which must not meet glad's.
#include "gl/osmesa_context.h"

#include <GL/osmesa.h>

#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <string>
#include <vector>

#include "gl/gl_loader.h"

namespace mien::gl {
namespace {

GlProc osmesa_proc(const char* name) { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); }

}  // namespace

struct OsMesaContext::Impl {
  OSMesaContext context = nullptr;
  // OSMesa needs a colour buffer to make the context current; we render into FBOs of
  // any size, so a tiny one will do.
  std::vector<std::uint8_t> buffer = std::vector<std::uint8_t>(4 * 4 * 4, 0);
};

OsMesaContext::OsMesaContext() : impl_(std::make_unique<Impl>()) {
  if (const char* no_gl = std::getenv("MIEN_NO_GL"); no_gl && *no_gl && std::string_view(no_gl) != "0")
    throw GlUnavailable("OSMesa: MIEN_NO_GL is set, so no GL context is made (a machine without GL, acted out)");
  const int attributes[] = {OSMESA_FORMAT,        OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,    0,
                            OSMESA_STENCIL_BITS,  0,
                            OSMESA_ACCUM_BITS,    0,
                            OSMESA_PROFILE,       OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3,
                            0};
  impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!impl_->context)
    throw GlUnavailable("OSMesa: could not create an OpenGL 3.3 core-profile context "
                        "(OSMesaCreateContextAttribs failed; is Mesa's libosmesa6 with llvmpipe installed?)");
  make_current();
  try {
    load_gl_functions(&osmesa_proc);
  } catch (...) {
    OSMesaDestroyContext(impl_->context);
    throw;
  }
}

OsMesaContext::~OsMesaContext() {
  if (impl_->context) OSMesaDestroyContext(impl_->context);
}

void OsMesaContext::make_current() {
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, 4, 4))
    throw GlUnavailable("OSMesa: OSMesaMakeCurrent failed for the 3.3 core context");
}

std::string OsMesaContext::description() const { return describe_current_context(); }

}  // namespace mien::gl
