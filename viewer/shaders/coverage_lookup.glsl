// Coverage-table lookups, as lutgen's samplers take them (docs/tables.md):
//  - sphere3d: the EXR atlas as a 3D RG texture (same, diff), trilinear, clamp-to-edge,
//    with the parameterization's mapping (lutgen/sphere3d_params.cpp);
//  - ama4d for a disk light: the (N*N) x (N*N) atlas as a 2D texture, the nearest tile
//    for A and bilinear inside the tile for B (AAM03's sampling).
#include "interface.glsl"

layout(binding = TEXTURE_UNIT_SPHERE3D_TABLE) uniform sampler3D table;
uniform int param;  // PARAM_*
uniform vec3 dims;  // N0, N1, N2

float angle_fraction(float d0, float d) {
  float alpha = acos(min(d0, 1.0));
  return alpha > 0.0 ? min(1.0, atan(d, d0) / alpha) : 0.0;
}

// The texture coordinate of node s in [0, 1] on an axis of n texel centres.
float node(float s, float n) { return (0.5 + (n - 1.0) * s) / n; }

// E from a sphere3d table for signed endpoint positions a, b along the edge line (from
// its foot F) at distance d0.
float table_edge_term(float d0, float a, float b) {
  bool same = a * b >= 0.0;
  float d1 = min(abs(a), 1.0), d2 = min(abs(b), 1.0);
  vec3 t;
  if (param == PARAM_THESIS) {
    t = vec3(d0, d1, d2);
  } else if (param == PARAM_ANGLE) {
    t = vec3(clamp(d0, 0.0, 1.0), angle_fraction(d0, d1), angle_fraction(d0, d2));
  } else {
    float u1 = angle_fraction(d0, d1), u2 = angle_fraction(d0, d2);
    t = vec3(node(acos(clamp(d0, 0.0, 1.0)) / 1.57079632679, dims.x), node(min(u1, u2), dims.y),
             node(max(u1, u2), dims.z));
  }
  vec2 stored = texture(table, t).rg;
  return same ? stored.r : stored.g;
}

layout(binding = TEXTURE_UNIT_AMA4D_TABLE) uniform sampler2D ama4d;
uniform int ama4d_n;

// E from a disk ama4d table for endpoints A, B already clipped to the unit disk.
float ama4d_edge_term(vec2 A, vec2 B) {
  float n = float(ama4d_n);
  // The nearest tile for A: texel centres at -1 + 2 (i + 0.5) / n.
  vec2 tile = clamp(floor((A + 1.0) * 0.5 * n), 0.0, n - 1.0);
  // Bilinear for B, clamped to the tile's own texel centres so no neighbour bleeds in.
  vec2 inside = clamp((B + 1.0) * 0.5 * n - 0.5, 0.0, n - 1.0);
  return texture(ama4d, (tile * n + inside + 0.5) / (n * n)).r;
}
