#include "formats/shadow_mesh.h"

#include <cmath>

#include "formats/area_normal.h"

namespace wedge {

namespace {

std::array<float, 3> unit_normal(const TriangleMesh& mesh, const std::array<std::uint32_t, 3>& t) {
  const std::array<double, 3> n = area_normal(mesh, t);
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (length == 0) return {0, 0, 0};
  return {static_cast<float>(n[0] / length), static_cast<float>(n[1] / length),
          static_cast<float>(n[2] / length)};
}

}  // namespace

ShadowMeshData build_shadow_mesh(const TriangleMesh& mesh, const Adjacency& adjacency) {
  const size_t faces = mesh.triangles.size();
  ShadowMeshData shadow;
  shadow.positions.resize(3 * faces);
  shadow.face_normals.resize(3 * faces);
  shadow.indices.reserve(3 * faces + 6 * adjacency.edges.size());
  for (size_t f = 0; f < faces; ++f) {
    const auto& t = mesh.triangles[f];
    const std::array<float, 3> normal = unit_normal(mesh, t);
    for (size_t k = 0; k < 3; ++k) {
      const auto& p = mesh.positions[t[k]];
      shadow.positions[3 * f + k] = {static_cast<float>(p[0]), static_cast<float>(p[1]),
                                     static_cast<float>(p[2])};
      shadow.face_normals[3 * f + k] = normal;
      shadow.indices.push_back(static_cast<std::uint32_t>(3 * f + k));
    }
  }
  for (std::uint32_t e = 0; e < adjacency.edges.size(); ++e) {
    const EdgeRecord& edge = adjacency.edges[e];
    if (edge.f1 == kNoFace) continue;
    // f0 runs a -> b from its corner k0; f1 runs b -> a from its corner k1.
    const auto k0 = static_cast<std::uint32_t>(edge_corner(adjacency, edge.f0, e));
    const auto k1 = static_cast<std::uint32_t>(edge_corner(adjacency, edge.f1, e));
    const std::uint32_t a0 = 3 * edge.f0 + k0, b0 = 3 * edge.f0 + (k0 + 1) % 3;
    const std::uint32_t b1 = 3 * edge.f1 + k1, a1 = 3 * edge.f1 + (k1 + 1) % 3;
    shadow.indices.insert(shadow.indices.end(), {b0, a0, a1, b0, a1, b1});
  }
  return shadow;
}

std::vector<std::array<double, 3>> extrude_shadow_mesh(const ShadowMeshData& shadow,
                                                       const std::array<double, 3>& light,
                                                       double range) {
  std::vector<std::array<double, 3>> moved(shadow.positions.size());
  for (size_t v = 0; v < moved.size(); ++v) {
    const auto& p = shadow.positions[v];
    const auto& n = shadow.face_normals[v];
    const double d[3] = {p[0] - light[0], p[1] - light[1], p[2] - light[2]};
    const double distance = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double facing = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
    const double stretch =
        facing < 0 || distance == 0 ? 0 : std::max(0.0, range - distance) / distance;
    for (int a = 0; a < 3; ++a) moved[v][a] = p[a] + d[a] * stretch;
  }
  return moved;
}

}  // namespace wedge
