// The normal of a mesh triangle, for the sink and the shadow mesh alike.
#pragma once

#include <array>
#include <cstdint>

#include "formats/mesh_import.h"

namespace wedge::meshprep {

/// (b - a) x (c - a) for triangle `t` = (a, b, c) of `mesh`: outward for a
/// counter-clockwise face, its length twice the face's area.
inline std::array<double, 3> area_normal(const TriangleMesh& mesh,
                                         const std::array<std::uint32_t, 3>& t) {
  const auto& a = mesh.positions[t[0]];
  const auto& b = mesh.positions[t[1]];
  const auto& c = mesh.positions[t[2]];
  const std::array<double, 3> u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const std::array<double, 3> v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}

}  // namespace wedge::meshprep
