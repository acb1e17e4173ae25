#version 450 core
// Thesis 6.5, written for GLSL 4.5: a vertex of a face turned away from the light moves
// along p - light by max(0, range - |p - light|); the others stay, and their clip
// position is computed exactly as in the geometry pass (invariant), so caps on a lit
// surface fail the depth test the same way everywhere.
invariant gl_Position;
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 face_normal;
uniform mat4 view_projection;
uniform vec3 light;
uniform float range;
void main() {
  vec3 away = position - light;
  float distance_to_light = length(away);
  vec3 moved = position;
  if (dot(face_normal, away) >= 0.0 && distance_to_light > 0.0)
    moved = position + away / distance_to_light * max(0.0, range - distance_to_light);
  gl_Position = view_projection * vec4(moved, 1.0);
}
