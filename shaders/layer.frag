#version 330 core
// The layer's texel for this pixel, exactly (texelFetch: no filtering), blended "over"
// by the fixed-function blend (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), as the CPU's
// composite_layer does (core synthesis.h). A grey target gets the layer's luma with the
// CPU's weights, rounded to 8 bits as the CPU rounds it.

uniform sampler2D u_layer;
uniform ivec2 u_origin;  // the layer's top-left pixel in the target
uniform int u_grey;      // 1: the target holds grey in its red channel

out vec4 o_colour;

void main() {
  vec4 c = texelFetch(u_layer, ivec2(gl_FragCoord.xy) - u_origin, 0);
  if (u_grey == 1) {
    float luma = floor((0.299 * c.r + 0.587 * c.g + 0.114 * c.b) * 255.0 + 0.5) / 255.0;
    c.rgb = vec3(luma);
  }
  o_colour = c;
}
