#version 330 core
// The shadow pass: lit meshes (rope, fingers, fixtures) seen from the key light, depth only.
layout(location = 0) in vec3 a_position;

uniform mat4 u_model;                // node → world
uniform mat4 u_lightViewProjection;  // world → light clip space

void main() { gl_Position = u_lightViewProjection * u_model * vec4(a_position, 1.0); }
