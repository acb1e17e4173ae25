#include "meshprep/proxy_sink.h"

#include <array>
#include <cmath>
#include <cstdint>

#include "meshprep/detail/float_rounding.h"

namespace wedge::meshprep {

namespace {

// The face normal of `t`, its length twice the face's area.
std::array<double, 3> area_normal(const TriangleMesh& mesh, const std::array<std::uint32_t, 3>& t) {
  const auto& a = mesh.positions[t[0]];
  const auto& b = mesh.positions[t[1]];
  const auto& c = mesh.positions[t[2]];
  const std::array<double, 3> u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const std::array<double, 3> v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}

double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

}  // namespace

TriangleMesh sunk(TriangleMesh proxy, double depth, const std::vector<bool>& held) {
  std::vector<std::array<double, 3>> face_normals, normals(proxy.positions.size(), {0, 0, 0});
  face_normals.reserve(proxy.triangles.size());
  for (const auto& t : proxy.triangles) {
    face_normals.push_back(area_normal(proxy, t));
    for (std::uint32_t corner : t)
      for (size_t k = 0; k < 3; ++k) normals[corner][k] += face_normals.back()[k];
  }
  std::vector<bool> steady = held;
  for (size_t f = 0; f < proxy.triangles.size(); ++f) {
    const std::array<double, 3>& n = face_normals[f];
    for (std::uint32_t corner : proxy.triangles[f]) {
      const auto& m = normals[corner];
      const double cosine = dot(n, m) / std::sqrt(dot(n, n) * dot(m, m));
      if (!(cosine > 0.1)) steady[corner] = true;
    }
  }
  for (size_t v = 0; v < proxy.positions.size(); ++v) {
    if (steady[v]) continue;
    const auto& n = normals[v];
    const double length = std::sqrt(dot(n, n));
    for (size_t k = 0; k < 3; ++k)
      proxy.positions[v][k] = float_rounded(proxy.positions[v][k] - depth * n[k] / length);
  }
  return proxy;
}

}  // namespace wedge::meshprep
