#version 330 core
// Triangle meshes: the rope tube, fingers, fixtures (lit) and diagram strokes (flat).
// Inputs in node coordinates; lighting happens in view space.
//
// With shadows (render/gl_backend.cpp builds the program three ways, KB_SHADOWS 0, 1, 2):
// 1: the shadow is looked up at every pixel (mesh.frag). The point's and the normal's
//    light clip coordinates are linear in the vertex, so they are transformed here and
//    interpolated; the fragment only adds the normal offset.
// 2: the shadow is looked up at each vertex and interpolated (fingertips, whose level of
//    detail keeps their vertices a few pixels apart on screen; DrawMesh::vertexShadows).
#ifndef KB_SHADOWS
#define KB_SHADOWS 0
#endif
#if KB_SHADOWS == 2
#include "shadow_lib.glsl"
#endif
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;

uniform mat4 u_model;         // node → world
uniform mat4 u_view;          // world → view
uniform mat4 u_projection;    // view → clip
uniform mat3 u_normalMatrix;  // node → view, for normals

out vec3 v_viewPosition;
out vec3 v_normal;
out vec4 v_color;
#if KB_SHADOWS == 1
uniform mat4 u_lightViewProjection;  // world → light clip space (shadow_lib.glsl)
out vec3 v_worldNormal;  // its length and side, for the normal offset
out vec3 v_lightPosition;  // light clip coordinates of the point
out vec3 v_lightNormal;    // the light's linear part applied to v_worldNormal
#elif KB_SHADOWS == 2
out vec2 v_shadow;  // shadowAt of the vertex
#endif

void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  vec4 viewPos = u_view * world;
  v_viewPosition = viewPos.xyz;
  v_normal = u_normalMatrix * a_normal;
  v_color = a_color;
#if KB_SHADOWS == 1
  v_worldNormal = mat3(u_model) * a_normal;
  v_lightPosition = (u_lightViewProjection * world).xyz;
  v_lightNormal = mat3(u_lightViewProjection) * v_worldNormal;
#elif KB_SHADOWS == 2
  // Drawn with its back faces culled (closed and opaque), so every face shown faces out.
  v_shadow = shadowAt(world.xyz, normalize(mat3(u_model) * a_normal));
#endif
  gl_Position = u_projection * viewPos;
}
