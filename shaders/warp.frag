#version 330 core
// The warp's sampling, mirroring the CPU warper (core warp.h): bilinear between texel
// centres, clamp-to-edge (sampler state), texcoord = source pixel / size (texture row 0
// is image row 0). Where the source point is a texel centre the texel is fetched as is,
// so identity parts of the mesh copy the image exactly whatever the hardware's
// filtering precision (llvmpipe weighs with 8-bit fractions).

uniform sampler2D u_source;
uniform vec2 u_source_size;  // pixels

noperspective in vec2 v_source;  // source pixels
out vec4 o_colour;

// 1/512 texel: well below what moves a bilinear result by half a grey level
// (255 / 512 < 0.5), well above float rounding of interpolated coordinates.
const float kCentreSnap = 1.0 / 512.0;

void main() {
  vec2 texel = v_source - 0.5;  // texel space: centres at integers
  vec2 centre = floor(texel + 0.5);
  if (all(lessThan(abs(texel - centre), vec2(kCentreSnap)))) {
    ivec2 last = textureSize(u_source, 0) - 1;
    o_colour = texelFetch(u_source, clamp(ivec2(centre), ivec2(0), last), 0);
  } else {
    o_colour = texture(u_source, v_source / u_source_size);
  }
}
