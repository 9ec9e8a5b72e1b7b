#version 330 core
// The mouth-interior layer (app/gl/warp_renderer.cpp render): a quad over the layer's
// pixels [x, x+w) x [y, y+h) of the warp target, in destination pixels. Its edges lie
// on pixel boundaries, so exactly the pixels whose centres are in the layer are drawn.

layout(location = 0) in vec2 a_corner;  // (0,0), (1,0), (0,1), (1,1)

uniform mat3 u_image_to_ndc;  // destination pixels -> NDC
uniform vec4 u_rect;          // x, y, width, height of the layer, pixels

void main() {
  vec3 ndc = u_image_to_ndc * vec3(u_rect.xy + a_corner * u_rect.zw, 1.0);
  gl_Position = vec4(ndc.xy, 0.0, 1.0);
}
