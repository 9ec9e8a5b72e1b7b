#pragma once
// Loading OpenGL functions for the context that is current on this thread.
// The same loader (glad 2, generated at build time) serves a GLFW window
// (pass glfwGetProcAddress) and an OSMesa buffer (OsMesaContext does it itself).

#include <string>

namespace mien::gl {

/// Matches GLFWglproc, OSMESAproc and glad's GLADapiproc.
using GlProc = void (*)();
/// Matches glfwGetProcAddress; OsMesaContext wraps OSMesaGetProcAddress to this shape.
using GlProcLoader = GlProc (*)(const char* name);

/// Loads every OpenGL 3.3 core function through `loader` for the current context and
/// checks the context's version. Throws GlUnavailable when loading fails or the
/// version is below 3.3 (the message gives the version found and GL_RENDERER).
/// Function pointers are process-global: load once per context kind.
void load_gl_functions(GlProcLoader loader);

/// "OpenGL 4.5 (Core Profile) Mesa 22.3.6, renderer llvmpipe (LLVM 15.0.6, 256 bits),
/// GLSL 4.50" for logs and --version. Needs a current context with functions loaded.
std::string describe_current_context();

}  // namespace mien::gl
