#include "meshprep/proxy_sink.h"

#include <array>
#include <cmath>
#include <cstdint>

#include "formats/area_normal.h"
#include "meshprep/detail/facing.h"
#include "meshprep/detail/float_rounding.h"
#include "meshprep/detail/proxy_defects.h"

namespace wedge::meshprep {

namespace {

double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// `proxy` sunk `depth` inward (proxy_sink.h), each face keeping its facing towards every
// light: near the terminator a face is almost edge-on to the light, and sinking its
// corners by different normals can turn it, which would cut an island of small loops
// (wedges) out of the silhouette. The corners of a face that turned are held and the
// proxy sunk again; a face with all its corners held is where it was, so this ends.
// `facing`: the proxy's front_facing_faces for each of `lights`, in order.
TriangleMesh sunk_keeping_facing(const TriangleMesh& proxy, double depth, std::vector<bool> held,
                                 const std::vector<LodLight>& lights,
                                 const std::vector<std::vector<std::uint8_t>>& facing) {
  for (;;) {
    TriangleMesh candidate = sunk(proxy, depth, held);
    bool turned = false;
    for (size_t l = 0; l < lights.size(); ++l) {
      const std::vector<std::uint8_t> now = front_facing_faces(candidate, lights[l].centre);
      for (size_t f = 0; f < now.size(); ++f) {
        if (now[f] == facing[l][f]) continue;
        for (std::uint32_t v : proxy.triangles[f]) held[v] = true;
        turned = true;
      }
    }
    if (!turned) return candidate;
  }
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

SinkOutcome sink_clear(const TriangleMesh& proxy, double depth, DefectFinder& find_defects,
                       const std::vector<LodLight>& lights) {
  constexpr int kSinkTries = 4;
  std::vector<std::vector<std::uint8_t>> facing;
  for (const LodLight& light : lights) facing.push_back(front_facing_faces(proxy, light.centre));
  std::vector<bool> held(proxy.positions.size(), false);
  std::optional<SolidInterior> unsunk;
  for (int attempt = 0;; ++attempt) {
    const bool last = attempt == kSinkTries;
    TriangleMesh candidate = last ? proxy : sunk_keeping_facing(proxy, depth, held, lights, facing);
    const SolidInterior in_candidate(candidate, find_defects.slack());
    SurfaceSamples covered = find_defects.covered(in_candidate);
    if (covered.empty()) return {std::move(candidate), {}};
    if (last) return {std::nullopt, std::move(covered)};
    if (!unsunk) unsunk.emplace(proxy, find_defects.slack());
    SurfaceSamples covered_unsunk = find_defects.covered(*unsunk, covered);
    if (!covered_unsunk.empty()) return {std::nullopt, std::move(covered_unsunk)};
    // Each covered sample holds the corners of the face nearest to it; where all three
    // are held already, their 1-rings too.
    std::vector<bool> corners(held.size(), false);
    bool grew = false;
    for (const auto& q : covered)
      for (std::uint32_t v : in_candidate.nearest_face(q)) {
        corners[v] = true;
        grew = grew || !held[v];
      }
    if (!grew) corners = with_one_rings(proxy, corners);
    for (size_t v = 0; v < held.size(); ++v) held[v] = held[v] || corners[v];
  }
}

}  // namespace wedge::meshprep
