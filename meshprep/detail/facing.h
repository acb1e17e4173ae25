// Which faces of a mesh face a point light, decided by CGAL's exact orientation predicate
// (Exact_predicates_inexact_constructions_kernel): the answer never flips by rounding,
// so a light grazing a face cannot give a broken or self-contradicting silhouette.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "formats/mesh_import.h"

namespace wedge::meshprep {

/// For each face, 1 when `light` lies strictly on the side its normal points to (the face
/// is lit), 0 otherwise. A light in a face's plane counts as back-facing, as in the thesis
/// 6.5 vertex shader, which keeps a vertex in place only when dot(n, p - light) < 0.
std::vector<std::uint8_t> front_facing_faces(const TriangleMesh& mesh,
                                             const std::array<double, 3>& light);

/// The sign of det(b - a, c - a, d - a), exactly: +1, 0 or -1.
int orientation_sign(const std::array<double, 3>& a, const std::array<double, 3>& b,
                     const std::array<double, 3>& c, const std::array<double, 3>& d);

}  // namespace wedge::meshprep
