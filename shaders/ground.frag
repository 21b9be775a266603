#version 330 core
// Shadows on the ground: a dark layer blended over the background and the grid, darker
// where the caster is close (contact darkening), fading out towards the square's edge.
#include "shadow_lib.glsl"

in vec3 v_world;

uniform vec2 u_groundCenter;  // world x, y
uniform float u_halfExtent;   // of the square
uniform float u_strength;     // darkness of a full shadow (0 … 1)

out vec4 o_color;

void main() {
  vec2 sc = shadowAt(v_world, vec3(0.0, 0.0, 1.0));
  float edge = max(abs(v_world.x - u_groundCenter.x), abs(v_world.y - u_groundCenter.y)) / u_halfExtent;
  float fade = 1.0 - smoothstep(0.7, 1.0, edge);
  float a = u_strength * sc.x * (0.7 + 0.5 * sc.y) * fade;
  o_color = vec4(0.0, 0.0, 0.0, min(a, 0.85));
}
