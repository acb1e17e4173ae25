#version 450 core
// The hull draw of wedge-batched and wedge-loop (wedge_hull.glsl).
#include "wedge_hull.glsl"
void main() { emit_hull_vertex(); }
