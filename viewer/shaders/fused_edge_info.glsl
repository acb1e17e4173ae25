// wedge-fused's per-wedge record beside the Wedge (viewer/geometry/potential_silhouette_wedges.h): the edge's
// other face, and its caster. wedges[i].witness is the third vertex of the face that runs
// a -> b, fused_edges[i].other_witness that of the face that runs b -> a.
#include "interface.glsl"
struct FusedEdgeInfo {
  vec4 other_witness;
  ivec4 caster;  // (caster index, 1 when the caster has one layer, -, -)
};
layout(std430, binding = STORAGE_BUFFER_FUSED_EDGES) readonly buffer FusedEdges {
  FusedEdgeInfo fused_edges[];
};
