#version 330 core
// The warp's sampling, mirroring the CPU warper (core warp.h): bilinear between texel
// centres, clamp to edge (both set on the texture). Kept to a single texture() call:
// llvmpipe runs both sides of a branch, and a second path (e.g. texelFetch at exact
// texel centres) cost a third more per pixel. Exactness where it matters comes from
// elsewhere: identity triangles are not drawn at all (the target starts as an exact
// copy of the source), and at exact texel centres llvmpipe's filter returns the texel
// (tests/gl "whole-pixel translation" holds it to that).

uniform sampler2D u_source;

noperspective in vec2 v_uv;
out vec4 o_colour;

void main() { o_colour = texture(u_source, v_uv); }
