#version 330 core
// Screen-space discs and rings at 3D points (grasp vertices, crossing badges).
layout(location = 0) in vec3 a_center;  // world
layout(location = 1) in vec2 a_corner;  // -1 … 1 across the quad
layout(location = 2) in vec4 a_color;
layout(location = 3) in vec4 a_shape;   // radius px, ring width px (0 = filled), pixel offset x, y (y down)

uniform mat4 u_viewProjection;
uniform vec2 u_viewport;

out vec4 v_color;
out vec2 v_local;  // pixels from the centre
flat out vec2 v_shape;

void main() {
  vec4 c = u_viewProjection * vec4(a_center, 1.0);
  float extent = a_shape.x + 1.0;
  vec2 local = a_corner * extent;
  vec2 shift = vec2(a_shape.z, -a_shape.w);
  c.xy += (local + shift) / (0.5 * u_viewport) * c.w;
  gl_Position = c;
  v_color = a_color;
  v_local = local;
  v_shape = a_shape.xy;
}
