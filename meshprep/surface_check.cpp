#include "meshprep/detail/surface_check.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "formats/half_edges.h"

namespace wedge::meshprep {

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

}  // namespace

bool zero_area(const TriangleMesh& mesh, const std::array<std::uint32_t, 3>& t) {
  const auto& a = mesh.positions[t[0]];
  const auto& b = mesh.positions[t[1]];
  const auto& c = mesh.positions[t[2]];
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  return u[1] * v[2] - u[2] * v[1] == 0 && u[2] * v[0] - u[0] * v[2] == 0 &&
         u[0] * v[1] - u[1] * v[0] == 0;
}

SurfaceDefects check_surface(const TriangleMesh& mesh) {
  SurfaceDefects defects;
  const auto& triangles = mesh.triangles;
  const size_t vertex_count = mesh.positions.size();
  const auto halfedge_count = static_cast<std::uint32_t>(triangles.size() * 3);
  auto from = [&](std::uint32_t h) { return half_edge_from(triangles, h); };
  auto to = [&](std::uint32_t h) { return half_edge_to(triangles, h); };
  for (const auto& t : triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      ++defects.repeated_index_faces;
    else if (zero_area(mesh, t))
      ++defects.zero_area_faces;
  }
  // The half-edges of one edge share a bucket (half_edges.h).
  const HalfEdgeBuckets buckets = bucket_half_edges(triangles, vertex_count);
  const std::vector<std::uint32_t>& start = buckets.start;
  const std::vector<std::uint32_t>& bucket = buckets.half_edges;
  // Each undirected edge once (at its first half-edge in the bucket): its faces and the
  // twin of each half-edge where the edge is manifold and consistent.
  std::vector<std::uint32_t> twin(halfedge_count, kNone);
  std::vector<bool> counted(halfedge_count, false);
  for (std::uint32_t v = 0; v < vertex_count; ++v) {
    for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
      const std::uint32_t h = bucket[i];
      if (counted[h] || from(h) == to(h)) continue;
      const std::uint32_t other_end = std::max(from(h), to(h));
      std::uint32_t forward = 0, backward = 0, reverse = kNone;
      for (std::uint32_t j = i; j < start[v + 1]; ++j) {
        const std::uint32_t g = bucket[j];
        if (std::max(from(g), to(g)) != other_end || from(g) == to(g)) continue;
        counted[g] = true;
        if (from(g) == from(h)) {
          ++forward;
        } else {
          ++backward;
          reverse = g;
        }
      }
      const std::uint32_t faces = forward + backward;
      if (faces == 1)
        ++defects.boundary_edges;
      else if (faces > 2)
        ++defects.non_manifold_edges;
      else if (backward != 1)
        ++defects.inconsistent_edges;
      else
        twin[h] = reverse, twin[reverse] = h;
    }
  }
  if (defects.non_manifold_edges > 0) return defects;
  // A vertex is manifold when the half-edges leaving it form one fan. Around vertex v,
  // the half-edge g = (v -> b) turns forward to twin(previous(g)) = (v -> c) and back to
  // next(twin(g)); both are one-to-one, so from any half-edge the walk back ends on a
  // border or returns to where it started, and the walk forward from there covers the fan.
  std::vector<bool> visited(halfedge_count, false);
  std::vector<std::uint32_t> fans(vertex_count, 0);
  auto previous = [](std::uint32_t h) { return h / 3 * 3 + (h % 3 + 2) % 3; };
  auto next = [](std::uint32_t h) { return h / 3 * 3 + (h % 3 + 1) % 3; };
  for (std::uint32_t h = 0; h < halfedge_count; ++h) {
    if (visited[h] || from(h) == to(h)) continue;
    std::uint32_t first = h;
    while (twin[first] != kNone && next(twin[first]) != h) first = next(twin[first]);
    ++fans[from(h)];
    for (std::uint32_t g = first; g != kNone && !visited[g]; g = twin[previous(g)])
      visited[g] = true;
  }
  for (std::uint32_t v = 0; v < vertex_count; ++v)
    if (fans[v] > 1) ++defects.non_manifold_vertices;
  return defects;
}

}  // namespace wedge::meshprep
