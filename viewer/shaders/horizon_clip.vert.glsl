#version 450 core
// The horizon clip draws the scene's triangles again, at the geometry pass's positions.
invariant gl_Position;
layout(location = 0) in vec3 position;
uniform mat4 view_projection;
out vec3 world_position;
void main() {
  world_position = position;
  gl_Position = view_projection * vec4(position, 1.0);
}
