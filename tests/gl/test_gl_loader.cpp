// Loading GL: a context that cannot give functions, or gives a version below 3.3, is
// refused with a message that says what was found. The "old context" is faked by a
// loader whose glGetString reports 3.1; the real functions are loaded again after.

#include <doctest/doctest.h>

#include <GL/osmesa.h>

#include <cstring>
#include <string>

#include "gl/gl_loader.h"
#include "gl_test_support.h"

namespace mien::gl {
namespace {

constexpr unsigned kGlVendor = 0x1F00, kGlRenderer = 0x1F01, kGlVersion = 0x1F02;

const unsigned char* old_context_get_string(unsigned name) {
  const char* text = name == kGlVersion    ? "3.1 Mesa (faked by test_gl_loader)"
                     : name == kGlRenderer ? "fake renderer"
                     : name == kGlVendor   ? "fake vendor"
                                           : "";
  return reinterpret_cast<const unsigned char*>(text);
}

GlProc real_proc(const char* name) { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); }

GlProc old_context_proc(const char* name) {
  if (std::strcmp(name, "glGetString") == 0) return reinterpret_cast<GlProc>(&old_context_get_string);
  return real_proc(name);
}

GlProc no_functions(const char*) { return nullptr; }

std::string load_message(GlProcLoader loader) {
  try {
    load_gl_functions(loader);
  } catch (const GlUnavailable& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("load_gl_functions refuses a context below 3.3, no functions, or no loader") {
  test::context();
  std::string old = load_message(&old_context_proc);
  std::string none = load_message(&no_functions);
  std::string null = load_message(nullptr);
  load_gl_functions(&real_proc);  // restore before any CHECK can stop the test
  INFO(old);
  CHECK(old.find("OpenGL 3.3 core is required, the context gives 3.1") != std::string::npos);
  CHECK(old.find("fake renderer") != std::string::npos);
  CHECK(none.find("glad could not load the functions") != std::string::npos);
  CHECK(null.find("no get-proc-address function") != std::string::npos);
  CHECK(describe_current_context().find("OpenGL 4.5") != std::string::npos);  // restored
}

}  // namespace
}  // namespace mien::gl
