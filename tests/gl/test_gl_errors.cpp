// GL failure paths: broken shaders name their file and carry the log; shader lookup
// order; sizes the renderer must handle or refuse.

#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>

#include "gl/headless_warp.h"
#include "gl/osmesa_context.h"
#include "gl/overlay_renderer.h"
#include "gl/shader_source.h"
#include "gl/warp_renderer.h"
#include "gl_test_support.h"
#include "mien/paths.h"

namespace mien::gl {
namespace {

/// Sets MIEN_SHADERS for one scope and restores what was there.
class ShaderDirOverride {
 public:
  explicit ShaderDirOverride(const std::filesystem::path& dir) {
    if (const char* old = std::getenv("MIEN_SHADERS")) old_ = old;
    ::setenv("MIEN_SHADERS", dir.c_str(), 1);
  }
  ~ShaderDirOverride() {
    if (old_) ::setenv("MIEN_SHADERS", old_->c_str(), 1);
    else ::unsetenv("MIEN_SHADERS");
  }

 private:
  std::optional<std::string> old_;
};

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

/// The message of the GlFailure `make` throws, or "" (a GlUnavailable, a "no GL here"
/// that callers fall back on, would escape and fail the test).
std::string thrown_message(auto&& make) {
  try {
    make();
  } catch (const GlFailure& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("a fragment shader that does not compile: GlFailure names the file, GLSL version and log") {
  test::context();
  auto dir = mien::test::temp_dir("gl-broken-shader");
  write_text(dir / "warp.frag", "#version 330 core\nout vec4 o_colour;\nvoid main() { o_colour = undefined_thing; }\n");
  ShaderDirOverride override_dir(dir);
  std::string message = thrown_message([] { WarpRenderer renderer; });
  INFO(message);
  CHECK(message.find((dir / "warp.frag").string()) != std::string::npos);
  CHECK(message.find("failed to compile") != std::string::npos);
  CHECK(message.find("#version 330 core") != std::string::npos);
  CHECK(message.find("undefined_thing") != std::string::npos);  // the compiler's log
  CHECK(message.find("context GLSL 4.") != std::string::npos);
}

TEST_CASE("a vertex shader that does not compile (overlay): the message names that file") {
  test::context();
  auto dir = mien::test::temp_dir("gl-broken-vertex");
  write_text(dir / "overlay.vert", "#version 330 core\nvoid main() { gl_Position = vec4(1.0) }\n");
  ShaderDirOverride override_dir(dir);
  std::string message = thrown_message([] { OverlayRenderer overlay; });
  INFO(message);
  CHECK(message.find((dir / "overlay.vert").string()) != std::string::npos);
  CHECK(message.find("failed to compile") != std::string::npos);
}

TEST_CASE("a shader that compiles but lacks a uniform the renderer sets is refused after linking") {
  test::context();
  auto dir = mien::test::temp_dir("gl-missing-uniform");
  write_text(dir / "warp.frag",
             "#version 330 core\nuniform sampler2D u_source;\nnoperspective in vec2 v_source;\n"
             "out vec4 o_colour;\nvoid main() { o_colour = texture(u_source, v_source); }\n");
  ShaderDirOverride override_dir(dir);
  std::string message = thrown_message([] { WarpRenderer renderer; });
  INFO(message);
  CHECK(message.find("uniform 'u_source_size' is not an active uniform") != std::string::npos);
  CHECK(message.find((dir / "warp.frag").string()) != std::string::npos);
}

TEST_CASE("shader sources: MIEN_SHADERS first, then the source tree, embedded copies identical") {
  auto dir = mien::test::temp_dir("gl-shader-order");
  write_text(dir / "warp.vert", "// override\n");
  {
    ShaderDirOverride override_dir(dir);
    ShaderSource vert = load_shader_source("warp.vert");
    CHECK(vert.origin == (dir / "warp.vert").string());
    CHECK(vert.text == "// override\n");
    // Not in the override directory: found in the source tree.
    ShaderSource frag = load_shader_source("warp.frag");
    CHECK(frag.origin == (mien::test::source_dir() / "shaders" / "warp.frag").string());
    CHECK_THROWS_AS(load_shader_source("no_such_shader.frag"), GlFailure);
  }
  for (const char* name : {"warp.vert", "warp.frag", "image.vert", "image.frag", "overlay.vert", "overlay.frag"}) {
    CAPTURE(name);
    const char* embedded = embedded_shader_text(name);
    REQUIRE(embedded != nullptr);
    CHECK(std::string(embedded) == read_file(mien::test::source_dir() / "shaders" / name));
  }
}

TEST_CASE("MIEN_NO_GL acts out a machine without GL: the context is GlUnavailable, not a GlFailure") {
  ::setenv("MIEN_NO_GL", "1", 1);
  std::string message;
  try {
    OsMesaContext context;
  } catch (const GlUnavailable& e) {
    message = e.what();
  }
  ::unsetenv("MIEN_NO_GL");
  CHECK(message.find("MIEN_NO_GL is set") != std::string::npos);
  ::setenv("MIEN_NO_GL", "0", 1);  // "0" switches it off
  CHECK_NOTHROW(OsMesaContext());
  ::unsetenv("MIEN_NO_GL");
  test::context();  // the shared test context current again
}

TEST_CASE("an image wider than GL_MAX_TEXTURE_SIZE is refused with the limit in the message") {
  test::context();
  WarpRenderer renderer;
  Image too_wide(16385, 1, 1, 7);  // llvmpipe's limit is 16384
  // No GL for this image: GlUnavailable, which the CLI answers with the CPU warper.
  std::string message;
  try {
    renderer.set_source(too_wide);
  } catch (const GlUnavailable& e) {
    message = e.what();
  }
  INFO(message);
  CHECK(message.find("16385x1 exceeds") != std::string::npos);
  CHECK(message.find("GL_MAX_TEXTURE_SIZE") != std::string::npos);
}

TEST_CASE("read back sizes: 1x1, single rows and columns, odd widths, 1 to 4 channels") {
  test::context();
  WarpRenderer renderer;
  for (int channels : {1, 2, 3, 4})
    for (auto [w, h] : {std::pair{1, 1}, {1, 9}, {9, 1}, {5, 3}, {127, 2}, {2, 127}}) {
      CAPTURE(channels);
      CAPTURE(w);
      CAPTURE(h);
      Image source = test::synthetic_image(w, h, channels, 11);
      // Shift the whole image right by half a pixel: every pixel blends two texels.
      std::vector<Vec2> from = {{0, 0}, {w, 0}, {w, h}, {0, h}};
      std::vector<Vec2> to = {{0.5, 0}, {w + 0.5, 0}, {w + 0.5, h}, {0.5, h}};
      std::vector<Triangle> triangles = {{0, 1, 2}, {0, 2, 3}};
      renderer.set_source(source);
      renderer.set_mesh(from, triangles);
      renderer.set_destination(to);
      renderer.render();
      Image gpu = renderer.read_back();
      REQUIRE(gpu.width == w);
      REQUIRE(gpu.height == h);
      REQUIRE(gpu.channels == channels);
      Image cpu = warp_image(source, from, to, triangles);
      test::Parity p = test::measure_parity(gpu, cpu, from, to, triangles);
      CHECK(p.max_difference <= 1);
      CHECK(p.outside_unequal == 0);
    }
}

}  // namespace
}  // namespace mien::gl
