#version 330 core
// The warp (app/gl/warp_renderer.cpp): one vertex per mesh vertex.
// Positions are destination (expressive) pixels, the attribute carried to the
// fragment shader is the source (neutral) pixel, both in image pixels, y down.

layout(location = 0) in vec2 a_destination;  // destination pixels
layout(location = 1) in vec2 a_source;       // source pixels

uniform mat3 u_image_to_ndc;  // destination pixels -> NDC (ViewTransform::image_to_ndc)

// Affine map within a triangle: no perspective division wanted.
noperspective out vec2 v_source;

void main() {
  vec3 ndc = u_image_to_ndc * vec3(a_destination, 1.0);
  gl_Position = vec4(ndc.xy, 0.0, 1.0);
  v_source = a_source;
}
