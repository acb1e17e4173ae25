// The wedge term that wedge-batched, wedge-loop and the common-plane split halves share:
// for the surface point the pixel shows, the edge's E and its side sigma_e, with the
// common-plane projection and E as `coverage_mode` says (COVERAGE_*).
// The including stage declares `int wedge_index` (a flat input, a uniform or a global it
// sets) first, and defines WEDGE_HULL_DRAW where it is drawn by wedge_hull.vert.glsl, or
// WEDGE_TERM_COMPUTE in a compute stage (which has no gl_FragCoord).
#include "interface.glsl"
#include "wedge_buffer.glsl"
#include "common_plane.glsl"
#include "disk_edge_term.glsl"
#include "cap_edge_term.glsl"
#include "coverage_lookup.glsl"
#include "light_plane.glsl"
#include "textured_light_term.glsl"

// How E is evaluated (COVERAGE_*) and the light's shape (LIGHT_SHAPE_*): constants of the
// program variant (viewer/passes/wedge_term_programs.h), so the compiler drops the paths
// of the others.
const int coverage_mode = WEDGE_COVERAGE_MODE;
const int light_shape = WEDGE_LIGHT_SHAPE;
layout(binding = TEXTURE_UNIT_POSITIONS) uniform sampler2D positions;
uniform vec3 light_center;
uniform float light_radius;
// wedge-fused's reference point O', the light's centre moved by this tiny offset in a
// direction no scene face lies along, so no face plane holds it exactly (the numeric twin
// of lutgen's symbolic perturbation): the side sigma_e and the terms are taken from O',
// as the volumes' count is. 0 for the other methods.
uniform vec3 reference_offset;

// The wedge's edge, its witness and its hull's face planes (n, d): flat from the hull
// draw's vertex stage where it draws the fragment, else from the wedge's record. A
// storage-buffer read at an index llvmpipe cannot prove uniform is a gather per lane (the
// colonnade's wedge-fused wedge pass: 26.0 ms with the edge read per fragment, 24.7 flat).
#ifdef WEDGE_HULL_DRAW
flat in vec4 hull_planes[6];
flat in vec3 hull_edge[3];
vec4 hull_plane(int face) { return hull_planes[face]; }
vec3 edge_a() { return hull_edge[0]; }
vec3 edge_b() { return hull_edge[1]; }
vec3 edge_witness() { return hull_edge[2]; }
#else
vec4 hull_plane(int face) { return wedges[wedge_index].planes[face]; }
vec3 edge_a() { return wedges[wedge_index].a.xyz; }
vec3 edge_b() { return wedges[wedge_index].b.xyz; }
vec3 edge_witness() { return wedges[wedge_index].witness.xyz; }
#endif

// E of the edge for the light's unit disk, from the edge's line (docs/coverage.md 1).
float edge_term(EdgeLine line, CommonPlane frame) {
  if (coverage_mode == COVERAGE_SPHERE3D) return table_edge_term(line.d0, line.a, line.b);
  if (coverage_mode == COVERAGE_AMA4D || coverage_mode == COVERAGE_AMA4D_SECTOR) {
    // The 4D table takes the endpoints clipped to the light along the line (which leaves
    // E as it is, docs/coverage.md 1).
    float h = sqrt(1.0 - line.d0 * line.d0);
    vec2 A = line.foot + clamp(line.a, -h, h) * line.direction;
    vec2 B = line.foot + clamp(line.b, -h, h) * line.direction;
    return coverage_mode == COVERAGE_AMA4D ? ama4d_edge_term(A, B) : ama4d_sector_edge_term(A, B);
  }
  if (coverage_mode == COVERAGE_SOLID_ANGLE)
    return cap_edge_term(line.d0, line.a, line.b, frame.rho / frame.distance);
  return disk_edge_term(line.d0, line.a, line.b);
}

// E of edge [a, b] for a sphere light seen from p, through the common plane; -1 where the
// edge has no projection (p inside the light, the edge behind p or seen end on) or its
// line misses the disk.
float sphere_edge_term(vec3 p, vec3 a, vec3 b) {
  CommonPlane frame;
  if (!common_plane_frame(p, light_center, light_radius, frame)) return -1.0;
  // Only the part of the edge in front of p (towards the light) can occlude it.
  if (!clip_edge_in_front(frame, a, b)) return -1.0;
  // Seen from O': the endpoints moved by O's offset in the light frame (E changes by a
  // fraction of the offset, except where the edge's line runs between O and O').
  vec2 reference = reference_offset == vec3(0.0)
                       ? vec2(0.0)
                       : project_to_common_plane(frame, light_center + reference_offset);
  EdgeLine line;
  if (!edge_line(project_to_common_plane(frame, a) - reference,
                 project_to_common_plane(frame, b) - reference, line))
    return -1.0;
  if (line.d0 >= 1.0) return -1.0;
  return edge_term(line, frame);
}

// E of edge [a, b] for a rectangle light seen from p: projected onto the light's plane,
// clipped to the square along its line, then the exact rect term, a table of the light's
// shape, or a textured light's exact term; -1 where the edge has no projection (p on the
// unlit side, which the planar clip pass sets to 0; the edge behind p) or its line misses
// the square.
float planar_edge_term(vec3 p, vec3 a, vec3 b) {
  float height = light_height(p, light_center);
  if (!(height > 0.0)) return -1.0;
  if (!clip_edge_towards_light(p, height, a, b)) return -1.0;
  vec2 reference = reference_offset == vec3(0.0)
                       ? vec2(0.0)
                       : project_to_light_plane(p, height, light_center,
                                                light_center + reference_offset);
  vec2 A = project_to_light_plane(p, height, light_center, a) - reference;
  vec2 B = project_to_light_plane(p, height, light_center, b) - reference;
  if (A == B || !clip_edge_to_square(A, B)) return -1.0;
  if (coverage_mode == COVERAGE_AMA4D) return ama4d_edge_term(A, B);
  if (coverage_mode == COVERAGE_AMA4D_SECTOR) return ama4d_sector_edge_term(A, B);
  if (coverage_mode == COVERAGE_TEXTURED) return textured_edge_term(A, B);
  return rect_edge_term(A, B);
}

// E of edge [a, b] seen from p for the light's shape; -1 where it has no projection.
float light_edge_term(vec3 p, vec3 a, vec3 b) {
  return light_shape == LIGHT_SHAPE_RECT ? planar_edge_term(p, a, b) : sphere_edge_term(p, a, b);
}

// sigma_e = +1 when O is on the loop's inner side: the caster's side of the plane through p
// and the edge, which `witness` (a point of the edge's face) marks. A tie (O in that plane,
// as on a face whose plane holds the light's centre) counts as inner: the same symbolic
// perturbation as the facing test's "coplanar is back-facing" (thesis 6.5), which moves
// the light into every face plane's caster side, so the stencil's count agrees
// (docs/coverage.md 1, exact ties).
float inner_side(vec3 p, vec3 a, vec3 b, vec3 witness) {
  vec3 normal = cross(a - p, b - p);
  float light_side = dot(normal, light_center + reference_offset - p);
  float caster_side = dot(normal, witness - p);
  return light_side * caster_side >= 0.0 ? 1.0 : -1.0;
}

#ifndef WEDGE_TERM_COMPUTE  // the per-fragment functions, whose pixel is gl_FragCoord

// The surface point the pixel shows, where it lies inside the wedge's hull; false for no
// surface or a point outside.
bool point_in_wedge(out vec3 p) {
  vec4 surface = texelFetch(positions, ivec2(gl_FragCoord.xy), 0);
  p = surface.xyz;
  if (isnan(surface.x)) return false;
  // Points in front of the hull's near side are outside it too: six plane tests are much
  // cheaper than the term they save.
  for (int face = 0; face < 6; ++face) {
    vec4 plane = hull_plane(face);
    if (dot(plane.xyz, p) + plane.w > 1e-4) return false;
  }
  return true;
}

// Discards the fragment where the wedge adds nothing (no surface, outside the hull, no
// projection, E = 0); otherwise returns E, with sigma = +1 when the light's centre is on
// the loop's inner side of the edge and -1 when outer.
float wedge_term(out float sigma) {
  vec3 p;
  if (!point_in_wedge(p)) discard;
  vec3 a = edge_a(), b = edge_b();
  float E = light_edge_term(p, a, b);
  if (E <= 0.0) discard;
  sigma = inner_side(p, a, b, edge_witness());
  return E;
}

#endif
