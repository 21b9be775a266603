#version 330 core
// Lines of real width (the core profile has no wide lines): each segment is a quad whose
// corners are pushed sideways in screen space by half the width.
layout(location = 0) in vec3 a_position;  // this end of the segment, world
layout(location = 1) in vec3 a_other;     // the other end
layout(location = 2) in float a_side;     // -1 or +1: which side of the line
layout(location = 3) in vec4 a_color;

uniform mat4 u_viewProjection;
uniform vec2 u_viewport;  // pixels
uniform float u_width;    // pixels

out vec4 v_color;
out float v_across;  // signed distance from the centre line, pixels

void main() {
  vec4 c0 = u_viewProjection * vec4(a_position, 1.0);
  vec4 c1 = u_viewProjection * vec4(a_other, 1.0);
  vec2 s0 = c0.xy / c0.w * 0.5 * u_viewport;
  vec2 s1 = c1.xy / c1.w * 0.5 * u_viewport;
  vec2 d = s1 - s0;
  d = length(d) > 1e-6 ? normalize(d) : vec2(1.0, 0.0);
  float half_ = 0.5 * u_width + 1.0;  // one extra pixel for the smooth edge
  vec2 offset = vec2(-d.y, d.x) * a_side * half_ - d * half_ * 0.5;
  c0.xy += offset / (0.5 * u_viewport) * c0.w;
  gl_Position = c0;
  v_color = a_color;
  v_across = a_side * half_;
}
