#version 330 core
// Shading: ambient + a fixed key light (Lambert and Blinn-Phong highlight) + a rim light
// that brightens silhouettes, so the tube reads as round. u_lit = 0 gives flat colour.
// Built three ways (render/gl_backend.cpp): with KB_SHADOWS 1 the key light is shadowed by
// the shadow map (shadow_lib.glsl), looked up at every pixel, and the ambient term darkens
// where another part passes close above (contact darkening); with KB_SHADOWS 2 the same, from
// the lookup made at each vertex (mesh.vert); with KB_SHADOWS 0 there is no shadow code at
// all. (A uniform switch would not do: llvmpipe runs both sides of every branch under a
// mask, so the shadow taps would be paid, on whatever texture unit 0 holds, by frames
// without shadows.)
#ifndef KB_SHADOWS
#define KB_SHADOWS 0
#endif
#if KB_SHADOWS == 1
#include "shadow_lib.glsl"
#endif

in vec3 v_viewPosition;
in vec3 v_normal;
in vec4 v_color;
#if KB_SHADOWS == 1
in vec3 v_worldNormal;
in vec3 v_lightPosition;
in vec3 v_lightNormal;
#elif KB_SHADOWS == 2
in vec2 v_shadow;
#endif

uniform int u_lit;
uniform int u_orthographic;
uniform vec3 u_keyDirection;  // toward the key light, view space, unit
uniform vec3 u_keyColor;
uniform vec3 u_rimDirection;  // toward the rim light (behind the subject), view space, unit
uniform vec3 u_rimColor;
uniform float u_ambient;
uniform float u_diffuse;
uniform float u_specular;
uniform float u_shininess;
uniform float u_rim;

out vec4 o_color;

void main() {
  if (u_lit == 0) {
    o_color = v_color;
    return;
  }
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = u_orthographic == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-v_viewPosition);
  vec3 base = v_color.rgb;
  float keyShare = 1.0, ambientShare = 1.0;
#if KB_SHADOWS
#if KB_SHADOWS == 1
  // shadowAt(v_world, normalize(v_worldNormal) * side), its transform made in mesh.vert.
  float side = gl_FrontFacing ? 1.0 : -1.0;
  vec2 sc = shadowAtClip(v_lightPosition + v_lightNormal * (side / length(v_worldNormal) * shadowNormalOffset()));
#else
  vec2 sc = v_shadow;
#endif
  keyShare = 1.0 - 0.85 * sc.x;
  ambientShare = 1.0 - 0.45 * sc.x * sc.y;
#endif
  float hemi = 0.8 + 0.2 * n.y;
  float lambert = max(dot(n, u_keyDirection), 0.0);
  vec3 h = normalize(u_keyDirection + v);
  float highlight = lambert > 0.0 ? pow(max(dot(n, h), 0.0), u_shininess) : 0.0;
  float fresnel = pow(1.0 - max(dot(n, v), 0.0), 3.0);
  float rim = fresnel * (0.35 + 0.65 * max(dot(n, u_rimDirection) + 0.3, 0.0));
  vec3 c = base * (u_ambient * hemi * ambientShare + u_diffuse * lambert * keyShare * u_keyColor) +
           u_specular * highlight * keyShare * u_keyColor +
           u_rim * rim * u_rimColor * mix(vec3(1.0), base, 0.35);
  o_color = vec4(min(c, vec3(1.0)), v_color.a);
}
