#version 450 core
// Keeps a triangle only when its plane passes within the light's radius of the centre:
// elsewhere the light is wholly above or below the surface's horizon.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec3 world_position[];
uniform vec3 light_center;
uniform float light_radius;
void main() {
  vec3 n = cross(world_position[1] - world_position[0], world_position[2] - world_position[0]);
  float length_n = length(n);
  if (length_n == 0.0 || abs(dot(n / length_n, light_center - world_position[0])) >= light_radius)
    return;
  for (int i = 0; i < 3; ++i) {
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}
