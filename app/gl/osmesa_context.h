#pragma once
// A headless OpenGL 3.3 core context in an OSMesa buffer (Mesa's llvmpipe): the
// context tests, benchmarks and `mien ... --backend gl` render in. No OSMesa or GL
// type appears here.

#include <memory>
#include <string>

#include "gl/gl_error.h"

namespace mien::gl {

class OsMesaContext {
 public:
  /// Creates a core-profile 3.3 context (OSMesaCreateContextAttribs), makes it current
  /// on this thread with a small buffer of its own (rendering goes to FBOs), and loads
  /// GL functions through OSMesaGetProcAddress. Throws GlUnavailable with a clear
  /// message (what failed, what was asked for) when any step fails, and when the
  /// environment variable MIEN_NO_GL is set (not "" or "0"): a machine without GL, acted out.
  OsMesaContext();
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  /// Makes this context current again (after another was made current on the thread).
  void make_current();

  /// describe_current_context() of this context.
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mien::gl
