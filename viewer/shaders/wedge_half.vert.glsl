#version 450 core
// The split halves' triangles (viewer/geometry/penumbra_wedges.h split_wedge), already in world space.
layout(location = 0) in vec3 position;
uniform mat4 view_projection;
void main() { gl_Position = view_projection * vec4(position, 1.0); }
