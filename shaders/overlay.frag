#version 330 core
// Points are drawn as discs with a dark rim (readable on any image); other
// primitives take their colour as is.

uniform bool u_points;

in vec4 v_colour;
out vec4 o_colour;

void main() {
  if (u_points) {
    vec2 d = gl_PointCoord * 2.0 - 1.0;
    float r2 = dot(d, d);
    if (r2 > 1.0) discard;
    o_colour = r2 > 0.55 ? vec4(0.0, 0.0, 0.0, v_colour.a) : v_colour;
  } else {
    o_colour = v_colour;
  }
}
