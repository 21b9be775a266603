#version 330 core
// The outline of a rope: its mesh widened across the view by u_outlinePixels and drawn
// behind it in a flat colour, so a dark edge shows along its silhouette, also where it
// passes over another strand.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model;          // node → world
uniform mat4 u_view;           // world → view
uniform mat4 u_projection;     // view → clip
uniform mat3 u_normalMatrix;   // node → view, for normals
uniform int u_orthographic;
uniform float u_pixelWorld;    // orthographic: world units per pixel; perspective: per pixel at depth 1
uniform float u_outlinePixels;

void main() {
  vec4 viewPos = u_view * u_model * vec4(a_position, 1.0);
  vec3 n = normalize(u_normalMatrix * a_normal);
  float perPixel = u_orthographic == 1 ? u_pixelWorld : u_pixelWorld * max(-viewPos.z, 1e-6);
  // Across the view only: the part facing the eye stays where the rope is.
  viewPos.xy += n.xy * u_outlinePixels * perPixel;
  gl_Position = u_projection * viewPos;
}
