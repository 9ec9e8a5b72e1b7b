#version 330 core
// Overlays (app/gl/overlay_renderer.cpp): points, edges, arrows, highlighted
// triangles, all given in image pixels and mapped like the image under them.

layout(location = 0) in vec2 a_position;  // image pixels
layout(location = 1) in vec4 a_colour;    // RGBA 0..1
layout(location = 2) in float a_size;     // point diameter, view pixels (points only)

uniform mat3 u_image_to_ndc;

out vec4 v_colour;

void main() {
  vec3 ndc = u_image_to_ndc * vec3(a_position, 1.0);
  gl_Position = vec4(ndc.xy, 0.0, 1.0);
  gl_PointSize = a_size;
  v_colour = a_colour;
}
