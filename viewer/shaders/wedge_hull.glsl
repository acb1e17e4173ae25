// The hull draw's vertex logic (wedge_hull.vert.glsl, wedge_fused_hull.vert.glsl): each
// instance is one wedge, its 36 vertices the 12 triangles of its hull, read from the
// storage buffer; the wedge's index, face planes and edge passed on flat, so that the
// fragment stage reads them once per triangle and not through a storage-buffer gather per
// fragment (wedge_term.glsl).
#include "wedge_buffer.glsl"
uniform mat4 view_projection;
uniform int first_wedge;
flat out int wedge_index;
flat out vec4 hull_planes[6];
flat out vec3 hull_edge[3];  // a, b, witness
const int kBox[36] = int[36](0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                             2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5);

void emit_hull_vertex() {
  wedge_index = first_wedge + gl_InstanceID;
  for (int face = 0; face < 6; ++face) hull_planes[face] = wedges[wedge_index].planes[face];
  hull_edge[0] = wedges[wedge_index].a.xyz;
  hull_edge[1] = wedges[wedge_index].b.xyz;
  hull_edge[2] = wedges[wedge_index].witness.xyz;
  gl_Position = view_projection * vec4(wedges[wedge_index].hull[kBox[gl_VertexID]].xyz, 1.0);
}
