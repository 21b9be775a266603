#version 330 core
// Anti-aliased disc, or ring when a ring width is given.
in vec4 v_color;
in vec2 v_local;
flat in vec2 v_shape;
out vec4 o_color;

void main() {
  float r = length(v_local);
  float outer = clamp(v_shape.x + 0.5 - r, 0.0, 1.0);
  float inner = v_shape.y > 0.0 ? clamp(r - (v_shape.x - v_shape.y) + 0.5, 0.0, 1.0) : 1.0;
  float coverage = outer * inner;
  if (coverage <= 0.0) discard;
  o_color = vec4(v_color.rgb, v_color.a * coverage);
}
