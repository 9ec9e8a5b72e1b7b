#version 330 core
// The warp (app/gl/warp_renderer.cpp): one vertex per mesh vertex. Positions are
// destination (expressive) pixels; the texture coordinate is the source (neutral)
// pixel over the source size, so texel (i, j)'s centre (i+.5, j+.5) is its GL centre
// (texture row 0 is image row 0, y down in both).

layout(location = 0) in vec2 a_destination;  // destination pixels
layout(location = 1) in vec2 a_source;       // source pixels

uniform mat3 u_image_to_ndc;  // destination pixels -> NDC
uniform vec2 u_source_size;   // pixels

// Affine map within a triangle: no perspective division wanted.
noperspective out vec2 v_uv;

void main() {
  vec3 ndc = u_image_to_ndc * vec3(a_destination, 1.0);
  gl_Position = vec4(ndc.xy, 0.0, 1.0);
  v_uv = a_source / u_source_size;
}
