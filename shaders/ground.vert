#version 330 core
// The ground that receives shadows: a square in world coordinates. With KB_GROUND_RESOLVE
// (render/gl_backend.cpp) the rectangles of the picture where its shadow layer is not
// empty, in normalized device coordinates.
layout(location = 0) in vec3 a_position;

uniform mat4 u_viewProjection;  // world → clip

out vec3 v_world;

void main() {
  v_world = a_position;
#if defined(KB_GROUND_RESOLVE)
  gl_Position = vec4(a_position.xy, 0.0, 1.0);
#else
  gl_Position = u_viewProjection * vec4(a_position, 1.0);
#endif
}
