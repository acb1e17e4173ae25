// wedge-fused's tests of a potential silhouette at the pixel: which faces the point sees,
// and where the edge's term is taken from, for the edge `wedge_index`. Included after
// wedge_term.glsl.
#include "fused_edge_info.glsl"

layout(binding = TEXTURE_UNIT_NORMALS) uniform sampler2D fused_normals;

// The pixel's surface point p lifted off its surface along the normal: the point whose
// silhouettes are taken. On a caster's own face the rays below the face's plane then meet
// that face, whose edges become silhouettes and count the layer the surface itself is
// (from the surface point itself the face is seen edge-on, and no edge would mark the
// horizon). The lift must clear the float rounding of p and of the plane tests, a few
// ulps of p's largest coordinate, and no more: the higher the point, the more of the faces
// around p's own it sees from the front, and the edges around that patch lie beside p,
// outside the wedge hulls that p's pixel is drawn in, so their terms go missing and the
// caster's own terminator turns dark. Measured on a 48 x 96 UV sphere's terminator
// (pixels off by more than 0.05 of 2080): lift 2e-4 of the light's distance, 97; 2e-5,
// 56; 2e-6, 18; 5e-7, 7; 1e-7, 11 (the rounding).
vec3 lifted_receiver(vec3 p, ivec2 pixel) {
  vec3 normal = texelFetch(fused_normals, pixel, 0).xyz;
  float largest = max(max(abs(p.x), abs(p.y)), abs(p.z));
  return p + normal * max(5e-7 * distance(p, light_center), 1e-6 * largest);
}

// Whether an edge's term and side are taken from the lifted point rather than from the
// surface point p itself: p's plane tests are the ones the hard volumes' count at p makes
// (so the two agree where the centre's ray grazes the edge, as in wedge-batched), unless p
// lies in the plane of the edge's front face (the receiver's own face, seen edge-on).
bool seen_from_lifted(vec3 p, vec3 a, vec3 b, vec3 witness) {
  vec3 normal = cross(a - p, b - p);
  float side = dot(normal, witness - p);
  return abs(side) <= 1e-4 * length(normal) * length(witness - p);
}

// The edge's other face's witness and its caster (index, one layer): flat from
// wedge_fused_hull.vert.glsl where it draws the fragment, else from the record.
#ifdef WEDGE_HULL_DRAW
flat in vec3 hull_other_witness;
flat in ivec2 hull_caster;
vec3 edge_other_witness() { return hull_other_witness; }
ivec2 edge_caster() { return hull_caster; }
#else
vec3 edge_other_witness() { return fused_edges[wedge_index].other_witness.xyz; }
ivec2 edge_caster() { return fused_edges[wedge_index].caster.xy; }
#endif

// Which of the edge's faces p sees from the front (lutgen's front_faces, thesis 6.5's
// coplanar rule): bit 0 the face a -> b, bit 1 the face b -> a. The edge is a silhouette
// from p when exactly one bit is set.
int front_faces(vec3 p) {
  vec3 a = edge_a(), b = edge_b();
  vec3 n0 = cross(b - a, edge_witness() - a);
  vec3 n1 = cross(a - b, edge_other_witness() - b);
  return (dot(n0, p - a) > 0.0 ? 1 : 0) | (dot(n1, p - b) > 0.0 ? 2 : 0);
}

// The witness of the face p sees from the front, for an edge that is a silhouette from p.
vec3 front_witness(int faces) { return faces == 1 ? edge_witness() : edge_other_witness(); }
