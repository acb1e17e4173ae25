// What proves a shadow proxy sound, for meshprep's build and `meshprep check`
// (docs/shadow-lod.md section 2, "Measured, then repeated"): no sample of the render
// surface lies inside its proxy.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "formats/mesh_import.h"

namespace wedge::meshprep {

/// How deep a render sample may lie inside its proxy and still count as on it, as a share
/// of the caster's box diagonal: the rounding of points computed on a face the proxy keeps
/// (a vertex whose faces could not all sink stays put).
inline constexpr double kProxySlack = 1e-7;

/// The diagonal of the box of `mesh`'s positions, metres (0 for no positions).
double box_diagonal(const TriangleMesh& mesh);

/// Points on `surface`, `per_face` of them on each triangle, at fixed barycentric
/// coordinates that fill it evenly (per_face 1 is the centroid), plus every vertex.
std::vector<std::array<double, 3>> surface_samples(const TriangleMesh& surface, int per_face);

/// How many of `points` lie inside the closed mesh `solid` by more than `slack` metres:
/// inside by CGAL's Side_of_triangle_mesh (ray parity over an AABB tree), and farther
/// than `slack` from its surface by CGAL's AABB tree. The slack absorbs the rounding of
/// points computed on a face that both meshes share (a proxy keeps every face it did not
/// need to change). A shadow proxy is sound when none of its render mesh's samples are.
size_t points_inside(const TriangleMesh& solid, const std::vector<std::array<double, 3>>& points,
                     double slack);

/// How many samples of the render surface (its vertices and six points per face) lie
/// inside `proxy` by more than kProxySlack of the render mesh's diagonal, and not inside
/// the render mesh itself: where a scan crosses itself its surface lies inside its own
/// solid, and a proxy inside that solid may hold it. 0 for a sound proxy.
size_t render_samples_inside(const TriangleMesh& render, const TriangleMesh& proxy);

}  // namespace wedge::meshprep
