#version 330 core
// Text with a halo in the background colour, so labels stay readable over strokes.
in vec2 v_uv;
in vec4 v_color;

uniform sampler2D u_atlas;   // single channel: glyph coverage
uniform vec2 u_texel;        // 1 / atlas size
uniform vec4 u_haloColor;
uniform float u_haloRadius;  // pixels; 0 = no halo

out vec4 o_color;

void main() {
  float a = texture(u_atlas, v_uv).r;
  float halo = 0.0;
  if (u_haloRadius > 0.0) {
    for (int i = 0; i < 12; ++i) {
      float t = 6.2831853 * float(i) / 12.0;
      halo = max(halo, texture(u_atlas, v_uv + vec2(cos(t), sin(t)) * u_haloRadius * u_texel).r);
      halo = max(halo, texture(u_atlas, v_uv + vec2(cos(t), sin(t)) * 0.5 * u_haloRadius * u_texel).r);
    }
  }
  float alpha = max(a, halo * u_haloColor.a);
  if (alpha <= 0.0) discard;
  vec3 rgb = mix(u_haloColor.rgb, v_color.rgb, alpha > 0.0 ? a / alpha : 0.0);
  o_color = vec4(rgb, alpha * v_color.a);
}
