#version 330 core
// 1 = the texture holds grey in red, 2 = grey in red and alpha in green, 0 = as is.
uniform sampler2D u_image;
uniform int u_grey_channels;
in vec2 v_uv;
out vec4 o_colour;
void main() {
  vec4 c = texture(u_image, v_uv);
  o_colour = u_grey_channels == 1 ? vec4(c.rrr, 1.0) : u_grey_channels == 2 ? vec4(c.rrr, c.g) : c;
}
