#include "gl/gl_loader.h"

#include <string>

#include "gl/gl_check.h"
#include "gl/gl_error.h"

namespace mien::gl {
namespace {

std::string gl_string(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "(unknown)";
}

}  // namespace

void load_gl_functions(GlProcLoader loader) {
  if (!loader) throw GlUnavailable("loading OpenGL: no get-proc-address function was given");
  // glad 2 reads GL_VERSION itself and returns major * 10000 + minor, or 0 when even
  // glGetString could not be loaded (no current context).
  int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(loader));
  if (version == 0)
    throw GlUnavailable("loading OpenGL: glad could not load the functions "
                        "(is a context current on this thread?)");
  int major = GLAD_VERSION_MAJOR(version);
  int minor = GLAD_VERSION_MINOR(version);
  if (major < 3 || (major == 3 && minor < 3))
    throw GlUnavailable("OpenGL 3.3 core is required, the context gives " + std::to_string(major) +
                        "." + std::to_string(minor) + " (" + gl_string(GL_RENDERER) + ")");
  while (glGetError() != GL_NO_ERROR) {
  }
}

std::string describe_current_context() {
  return "OpenGL " + gl_string(GL_VERSION) + ", renderer " + gl_string(GL_RENDERER) + ", GLSL " +
         gl_string(GL_SHADING_LANGUAGE_VERSION);
}

}  // namespace mien::gl
