#include "meshprep/proxy_sink.h"

#include <array>
#include <cmath>
#include <cstdint>

#include "formats/area_normal.h"
#include "meshprep/detail/float_rounding.h"

namespace wedge::meshprep {

namespace {

double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

}  // namespace

TriangleMesh sunk(TriangleMesh proxy, double depth, const std::vector<bool>& held) {
  const std::vector<std::array<double, 3>> normals = area_vertex_normals(proxy);
  std::vector<bool> steady = held;
  for (size_t f = 0; f < proxy.triangles.size(); ++f) {
    const std::array<double, 3> n = area_normal(proxy, proxy.triangles[f]);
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
