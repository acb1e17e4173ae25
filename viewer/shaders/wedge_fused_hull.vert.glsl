#version 450 core
// wedge-fused's hull draw (wedge_hull.glsl), with the edge's other face and caster passed
// on flat as well (fused_edges.glsl).
#include "wedge_hull.glsl"
#include "fused_edge_info.glsl"
flat out vec3 hull_other_witness;
flat out ivec2 hull_caster;
void main() {
  emit_hull_vertex();
  hull_other_witness = fused_edges[wedge_index].other_witness.xyz;
  hull_caster = fused_edges[wedge_index].caster.xy;
}
