// A textured rectangle's E evaluated exactly from its texels, with no 4D table
// (docs/tables.md section 3, docs/scenes.md section 9): the float twin of lutgen's
// TexturedLight. E is the light's measure in the region beyond the edge's line inside its
// sector, bounded by A -> A* -> the square's corners the sweep passes -> B* -> B -> A,
// where A* and B* are the points at which the rays from O through A and B leave the square.
// By Green's theorem that measure is the boundary integral of G dy, with G(x, y) the
// texture's integral along its row from x = -1. The texture is constant per texel, so G is
// linear in x inside a texel and each boundary piece inside one texel integrates exactly
// by the trapezoid rule: a hard texel edge (a window, a strip light) costs nothing in
// accuracy, only the texel lines the boundary crosses.
#include "interface.glsl"
#include "light_plane.glsl"

// Per texel (column, row), normalized so the whole light's measure is 1: the weight per
// unit area, and G at the texel's left edge (viewer/scene/coverage_table.cpp).
layout(binding = TEXTURE_UNIT_LIGHT_TEXELS) uniform sampler2D light_texels;

// The integral of G dy along the segment from p to q inside the square: a walk over the
// texels it crosses (Amanatides and Woo's traversal, "A Fast Voxel Traversal Algorithm
// for Ray Tracing", 1987), one trapezoid per texel.
float texel_boundary_integral(vec2 p, vec2 q) {
  // dy = 0 gives nothing, and neither does the left edge, where G = 0.
  if (p.y == q.y || (p.x == -1.0 && q.x == -1.0)) return 0.0;
  ivec2 size = textureSize(light_texels, 0);
  float texel_width = 2.0 / float(size.x);
  // Texel coordinates: u across the columns, v down the rows (row 0 is the top, y = 1).
  float u0 = (p.x + 1.0) * 0.5 * float(size.x), du = (q.x - p.x) * 0.5 * float(size.x);
  float v0 = (1.0 - p.y) * 0.5 * float(size.y), dv = (p.y - q.y) * 0.5 * float(size.y);
  int step_u = du > 0.0 ? 1 : -1, step_v = dv > 0.0 ? 1 : -1;
  int column = int(step_u > 0 ? floor(u0) : ceil(u0) - 1.0);
  int row = int(step_v > 0 ? floor(v0) : ceil(v0) - 1.0);
  // The parameter t at the next column and row line; 2 where none is ever reached.
  float t_u = du == 0.0 ? 2.0 : ((step_u > 0 ? floor(u0) + 1.0 : ceil(u0) - 1.0) - u0) / du;
  float t_v = dv == 0.0 ? 2.0 : ((step_v > 0 ? floor(v0) + 1.0 : ceil(v0) - 1.0) - v0) / dv;
  float dt_u = du == 0.0 ? 0.0 : abs(1.0 / du), dt_v = dv == 0.0 ? 0.0 : abs(1.0 / dv);
  float t = 0.0, integral = 0.0;
  vec2 start = p;
  // A segment inside the square crosses at most size.x + size.y lines.
  for (int piece = 0; piece <= size.x + size.y && t < 1.0; ++piece) {
    float next = min(min(t_u, t_v), 1.0);
    vec2 end = next >= 1.0 ? q : p + next * (q - p);
    ivec2 texel = clamp(ivec2(column, row), ivec2(0), size - 1);
    vec2 weight_and_prefix = texelFetch(light_texels, texel, 0).rg;
    float left = -1.0 + float(texel.x) * texel_width;
    integral += (end.y - start.y) *
                (weight_and_prefix.g + weight_and_prefix.r * (0.5 * (start.x + end.x) - left));
    if (t_u == next) {
      t_u += dt_u;
      column += step_u;
    }
    if (t_v == next) {
      t_v += dt_v;
      row += step_v;
    }
    t = next;
    start = end;
  }
  return integral;
}

// The textured light's E for endpoints already clipped to the square.
float textured_edge_term(vec2 A, vec2 B) {
  if (A == vec2(0.0) || B == vec2(0.0)) return 0.0;
  // E is symmetric in A and B: sweep counter-clockwise, and cross = 0 with O between A and
  // B takes the counter-clockwise side, the half-plane right of A->B, as the limiting
  // values and rect_edge_term do.
  if (cross2(A, B) < 0.0) {
    vec2 swap = A;
    A = B;
    B = swap;
  }
  vec2 exit_a = A / max(abs(A.x), abs(A.y));
  vec2 exit_b = B / max(abs(B.x), abs(B.y));
  float integral = texel_boundary_integral(A, exit_a);
  // Along the boundary, turning at each corner the sweep passes (at most two).
  vec2 current = exit_a;
  for (int turn = 0; turn < 3; ++turn) {
    vec2 corner = next_corner(current);
    if (!(cross2(corner, exit_b) > 0.0)) break;
    integral += texel_boundary_integral(current, corner);
    current = corner;
  }
  integral += texel_boundary_integral(current, exit_b);
  integral += texel_boundary_integral(exit_b, B);
  integral += texel_boundary_integral(B, A);
  return max(0.0, integral);
}
