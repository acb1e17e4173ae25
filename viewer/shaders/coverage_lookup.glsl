// Coverage-table lookups, as lutgen's samplers take them (docs/tables.md):
//  - sphere3d: the EXR atlas as a 3D RG texture (same, diff), trilinear, clamp-to-edge,
//    with the parameterization's mapping (lutgen/sphere3d_params.cpp);
//  - ama4d `endpoints`: the (N*N) x (N*N) atlas as a 2D texture, the nearest tile for A
//    and bilinear inside the tile for B (AAM03's sampling);
//  - ama4d `sector-triangle`: E = sigma (S - T), S from the 1D sector table, T bilinear
//    over the four tiles around A, each bilinear in B (lutgen/ama4d_sector_triangle.cpp).
#include "interface.glsl"
#include "pi.glsl"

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

layout(binding = TEXTURE_UNIT_AMA4D_SECTOR) uniform sampler1D ama4d_sector;

// F(theta): the light's measure from angle -pi to theta over the whole, linear between
// the table's nodes.
float sector_cumulative(float theta) {
  float m = float(textureSize(ama4d_sector, 0));
  return texture(ama4d_sector, node(clamp((theta + kPi) / (2.0 * kPi), 0.0, 1.0), m)).r;
}

// The light's measure swept counter-clockwise from ray `from` to ray `to`, which are less
// than pi apart or exactly pi. A sweep near 2 pi is one ray: its angles out of order by
// rounding, or at -pi and +pi. Empty (lutgen/ama4d_sector_triangle.cpp).
float sector_counter_clockwise(vec2 from, vec2 to) {
  float theta_from = atan(from.y, from.x), theta_to = atan(to.y, to.x);
  float swept = sector_cumulative(theta_to) - sector_cumulative(theta_from);
  bool crosses_cut = theta_to < theta_from;
  float angle = theta_to - theta_from + (crosses_cut ? 2.0 * kPi : 0.0);
  if (angle > 1.5 * kPi) return 0.0;
  return crosses_cut ? swept + 1.0 : swept;
}

// T(A, B) from the grid-node atlas: bilinear in A over four tiles (weights in float),
// each tile fetched bilinearly in B by the texture unit.
float ama4d_triangle_term(vec2 A, vec2 B) {
  float n = float(ama4d_n);
  vec2 position = clamp((A + 1.0) * 0.5, 0.0, 1.0) * (n - 1.0);
  vec2 tile = min(floor(position), vec2(n - 2.0));
  vec2 weight = position - tile;
  vec2 inside = 0.5 + clamp((B + 1.0) * 0.5, 0.0, 1.0) * (n - 1.0);
  float t00 = texture(ama4d, (tile * n + inside) / (n * n)).r;
  float t10 = texture(ama4d, ((tile + vec2(1.0, 0.0)) * n + inside) / (n * n)).r;
  float t01 = texture(ama4d, ((tile + vec2(0.0, 1.0)) * n + inside) / (n * n)).r;
  float t11 = texture(ama4d, ((tile + vec2(1.0, 1.0)) * n + inside) / (n * n)).r;
  return mix(mix(t00, t10, weight.x), mix(t01, t11, weight.x), weight.y);
}

// E from a sector-triangle ama4d table for endpoints A, B already clipped to the light.
float ama4d_sector_edge_term(vec2 A, vec2 B) {
  if (A == vec2(0.0) || B == vec2(0.0)) return 0.0;
  // cross = 0 with O between A and B takes the counter-clockwise side, as the table does.
  bool counter_clockwise = A.x * B.y - A.y * B.x >= 0.0;
  // One sweep, from the ray that starts it: llvmpipe would run both sides of a choice
  // between two calls. Clockwise, E = -(-sweep(B, A) - T) = sweep(B, A) + T, exactly.
  float swept = sector_counter_clockwise(counter_clockwise ? A : B, counter_clockwise ? B : A);
  float triangle = ama4d_triangle_term(A, B);
  return max(0.0, counter_clockwise ? swept - triangle : swept + triangle);
}
