// The normal of a mesh triangle, and the area-weighted normal of a vertex, for the shadow
// mesh, the proxy sink and the self-shadow rays alike.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "formats/mesh_import.h"

namespace wedge {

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

/// Per vertex of `mesh`, the sum of the area_normal()s of its faces (not normalized; zero
/// for a vertex of no face), summed in face order.
inline std::vector<std::array<double, 3>> area_vertex_normals(const TriangleMesh& mesh) {
  std::vector<std::array<double, 3>> normals(mesh.positions.size(), {0, 0, 0});
  for (const auto& t : mesh.triangles) {
    const std::array<double, 3> n = area_normal(mesh, t);
    for (std::uint32_t corner : t)
      for (size_t k = 0; k < 3; ++k) normals[corner][k] += n[k];
  }
  return normals;
}

}  // namespace wedge
