#version 330 core
// Shadows on the ground: a dark layer blended over the background and the grid, darker
// where the caster is close (contact darkening), fading out towards the square's edge.
//
// Built three ways (render/gl_backend.cpp): as it is, the taps at every pixel; with
// KB_GROUND_LAYER 1 the same darkness written to the red channel of a layer of a coarser
// resolution (GroundPlane::layerScale); with KB_GROUND_RESOLVE 1 that layer read back,
// filtered, at every pixel of the picture, and blended as the first way blends.
#include "shadow_lib.glsl"

in vec3 v_world;

uniform vec2 u_groundCenter;  // world x, y
uniform float u_halfExtent;   // of the square
uniform float u_strength;     // darkness of a full shadow (0 … 1)
uniform sampler2D u_groundLayer;  // KB_GROUND_RESOLVE: the layer, on the picture's extent
uniform vec2 u_viewport;          // KB_GROUND_RESOLVE: the picture's size in pixels

out vec4 o_color;

float darkness() {
  vec2 sc = shadowAt(v_world, vec3(0.0, 0.0, 1.0));
  float edge = max(abs(v_world.x - u_groundCenter.x), abs(v_world.y - u_groundCenter.y)) / u_halfExtent;
  float fade = 1.0 - smoothstep(0.7, 1.0, edge);
  return min(u_strength * sc.x * (0.7 + 0.5 * sc.y) * fade, 0.85);
}

void main() {
#if defined(KB_GROUND_LAYER)
  o_color = vec4(darkness(), 0.0, 0.0, 1.0);
#elif defined(KB_GROUND_RESOLVE)
  o_color = vec4(0.0, 0.0, 0.0, texture(u_groundLayer, gl_FragCoord.xy / u_viewport).r);
#else
  o_color = vec4(0.0, 0.0, 0.0, darkness());
#endif
}
