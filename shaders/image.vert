#version 330 core
// Shows a texture as a quad covering the image's pixels [0, w] x [0, h] through a view
// transform (app/gl/warp_renderer.cpp draw_result / draw_source). Texture row 0 is
// the image's top row, as in every texture the warp renderer makes.

layout(location = 0) in vec2 a_corner;  // (0,0), (1,0), (0,1), (1,1)

uniform mat3 u_image_to_ndc;
uniform vec2 u_image_size;  // pixels

out vec2 v_uv;

void main() {
  vec3 ndc = u_image_to_ndc * vec3(a_corner * u_image_size, 1.0);
  gl_Position = vec4(ndc.xy, 0.0, 1.0);
  v_uv = a_corner;
}
