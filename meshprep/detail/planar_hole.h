// Deterministic triangulation of a near-planar hole: a constrained Delaunay triangulation
// of its border projected on the border's own plane. It replaces CGAL's 2D step, whose
// average normal flips each fan triangle's normal into the +x half-space (so the normals
// of a hole facing along y or z cancel, and caps such as pig.stl's feet fail it), and
// whose fallback, the 3D Delaunay search, visits cells in heap-address order: outputs
// then depended on what else the process had allocated, and outputs must be byte-identical.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace wedge::meshprep {

/// Triangulates the closed border `ring` (points in border order, no repeat of the first)
/// when it is near planar and simple on its plane: every point within a quarter of the
/// border's box diagonal of the Newell plane, and no two border edges crossing once
/// projected. Returns ring.size() - 2 triangles of ring indices, each in the border's own
/// rotational order, so a triangle (i, j, k) can be added as the face the border bounds.
/// Returns nothing for a border that is not near planar or not simple. Deterministic: a
/// function of the points and their order only.
std::vector<std::array<std::uint32_t, 3>> triangulate_planar_hole(
    const std::vector<std::array<double, 3>>& ring);

}  // namespace wedge::meshprep
