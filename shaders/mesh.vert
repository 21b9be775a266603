#version 330 core
// Triangle meshes: the rope tube, fingers, fixtures (lit) and diagram strokes (flat).
// Inputs in node coordinates; lighting happens in view space.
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
out vec3 v_world;        // for the shadow map
out vec3 v_worldNormal;

void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  vec4 viewPos = u_view * world;
  v_world = world.xyz;
  v_worldNormal = mat3(u_model) * a_normal;
  v_viewPosition = viewPos.xyz;
  v_normal = u_normalMatrix * a_normal;
  v_color = a_color;
  gl_Position = u_projection * viewPos;
}
