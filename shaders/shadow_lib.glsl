// Shadow-map lookups shared by the mesh and ground programs: the renderer puts this text
// where their include line names this file (render/gl_backend.cpp, shaderSource).
//
// The map holds the depth of the nearest lit mesh along the key light (0 at the light,
// 1 at the far end of u_depthSpan world units). A point is in shadow where the map holds
// something nearer the light. The penumbra grows with the distance to the occluder, so
// shadows are sharp and dark where the occluder is close (contact darkening) and soft
// further away. Fixed taps: the same pixel always gives the same value.
uniform sampler2D u_shadowMap;
uniform mat4 u_lightViewProjection;  // world -> light clip space
uniform float u_shadowTexel;         // one texel of the map in uv units
uniform float u_uvPerWorld;          // uv units per world unit across the light
uniform float u_depthSpan;           // world units of the light's depth range
uniform float u_contactRange;        // world: occluders closer than this darken more

const vec2 kPoisson[12] = vec2[](vec2(-0.326, -0.406), vec2(-0.840, -0.074), vec2(-0.696, 0.457),
                                 vec2(-0.203, 0.621), vec2(0.962, -0.195), vec2(0.473, -0.480),
                                 vec2(0.519, 0.767), vec2(0.185, -0.893), vec2(0.507, 0.064),
                                 vec2(0.896, 0.412), vec2(-0.322, -0.933), vec2(-0.792, -0.598));

// The world distance a receiver is moved along its normal before the lookup, a texel and
// a half, so that a surface does not shadow itself.
float shadowNormalOffset() { return 1.5 * u_shadowTexel / u_uvPerWorld; }

// (shadow, contact) at the point whose light clip coordinates are c (the light's view is
// orthographic, so w is 1): shadow is the share of the taps that see an occluder (0 … 1),
// contact how close the occluder is (1: touching, 0: u_contactRange or more away).
vec2 shadowAtClip(vec3 c) {
  vec3 s = c * 0.5 + 0.5;
  if (s.x < 0.0 || s.y < 0.0 || s.x > 1.0 || s.y > 1.0) return vec2(0.0);
  float bias = shadowNormalOffset() / u_depthSpan;  // the same offset, in depth units
  // Blocker search: the mean depth of what lies nearer the light, over a wide disc.
  float searchR = 0.25 * u_contactRange * u_uvPerWorld + 3.0 * u_shadowTexel;
  float blockers = 0.0, blockerDepth = 0.0;
  float centre = texture(u_shadowMap, s.xy).r;
  if (centre < s.z - bias) {
    blockers += 1.0;
    blockerDepth += centre;
  }
  for (int i = 0; i < 12; i += 3) {
    float d = texture(u_shadowMap, s.xy + kPoisson[i] * searchR).r;
    if (d < s.z - bias) {
      blockers += 1.0;
      blockerDepth += d;
    }
  }
  if (blockers == 0.0) return vec2(0.0);
  // Distance to the occluder (world), then a penumbra of a twentieth of it, at most a
  // tenth of the contact range (about half a rope radius), so that the shadow of a thin
  // rope stays a line one can follow.
  float gap = max(s.z - blockerDepth / blockers, 0.0) * u_depthSpan;
  float radius = clamp(0.05 * gap * u_uvPerWorld, 1.5 * u_shadowTexel, 0.1 * u_contactRange * u_uvPerWorld + 1.5 * u_shadowTexel);
  float lit = 0.0;
  for (int i = 0; i < 12; ++i) {
    float d = texture(u_shadowMap, s.xy + kPoisson[i] * radius).r;
    lit += d < s.z - bias ? 0.0 : 1.0;
  }
  float shadow = 1.0 - lit / 12.0;
  float contact = 1.0 - smoothstep(0.0, u_contactRange, gap);
  return vec2(shadow, contact);
}

// The same at world point p with world normal n (unit).
vec2 shadowAt(vec3 p, vec3 n) {
  vec4 c = u_lightViewProjection * vec4(p + n * shadowNormalOffset(), 1.0);
  return shadowAtClip(c.xyz / c.w);
}
