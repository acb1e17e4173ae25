#version 450 core
in vec3 world_position;
in vec3 world_normal;
layout(location = 0) out vec4 out_position;
layout(location = 1) out vec4 out_normal;
void main() {
  out_position = vec4(world_position, 1.0);
  out_normal = vec4(world_normal, 0.0);
}
