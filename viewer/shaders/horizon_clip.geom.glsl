#version 450 core
// Drops a triangle only where the light is wholly above the horizon of the side the eye
// sees (as the fragment shader turns the normal), where the fraction is 1 and the min
// changes nothing. Where the light is wholly below, the fraction is 0: the shadow volumes
// darken such a face only when the shadow mesh is the render mesh, and a shadow proxy
// (meshprep --shadow-lod) lies inside it, so a face past the terminator whose rays to the
// light graze the caster's skin thinner than the proxy's tolerance would stay lit.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec3 world_position[];
uniform vec3 light_center;
uniform float light_radius;
uniform vec3 eye;
void main() {
  vec3 n = cross(world_position[1] - world_position[0], world_position[2] - world_position[0]);
  float length_n = length(n);
  if (length_n == 0.0) return;
  n /= length_n;
  if (dot(n, eye - world_position[0]) < 0.0) n = -n;
  if (dot(n, light_center - world_position[0]) >= light_radius) return;
  for (int i = 0; i < 3; ++i) {
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}
