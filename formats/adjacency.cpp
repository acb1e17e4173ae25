#include "formats/adjacency.h"

#include "core/errors.h"
#include "formats/half_edges.h"

namespace wedge {

namespace {

constexpr std::uint32_t kUnassigned = 0xffffffffu;

std::string edge_name(std::uint32_t a, std::uint32_t b) {
  return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")";
}

}  // namespace

Adjacency build_adjacency(const TriangleMesh& mesh, const std::string& where, bool allow_open) {
  const auto& triangles = mesh.triangles;
  const size_t vertex_count = mesh.positions.size();
  const size_t halfedge_count = triangles.size() * 3;
  for (const auto& t : triangles)
    for (std::uint32_t v : t)
      if (v >= vertex_count) throw InputError(where + ": index past the vertices");
  // The twin of a half-edge is in the same short bucket (half_edges.h).
  const HalfEdgeBuckets buckets = bucket_half_edges(triangles, vertex_count);
  const auto& bucket_start = buckets.start;
  const auto& bucket = buckets.half_edges;

  Adjacency adjacency;
  adjacency.face_edges.assign(triangles.size(), {kUnassigned, kUnassigned, kUnassigned});
  adjacency.edges.reserve(halfedge_count / 2);
  for (std::uint32_t h = 0; h < halfedge_count; ++h) {
    const std::uint32_t face = h / 3, corner = h % 3;
    if (adjacency.face_edges[face][corner] != kUnassigned) continue;
    const auto& t = triangles[face];
    const std::uint32_t a = t[corner], b = t[(corner + 1) % 3];
    if (a == b)
      throw InputError(where + ": face " + std::to_string(face) + " repeats vertex " +
                       std::to_string(a));
    const std::uint32_t low = std::min(a, b), high = std::max(a, b);
    std::uint32_t twin = kUnassigned;
    size_t same_direction = 0, uses = 0;
    for (std::uint32_t i = bucket_start[low]; i < bucket_start[low + 1]; ++i) {
      const std::uint32_t other = bucket[i];
      if (other == h) continue;
      const auto& u = triangles[other / 3];
      const std::uint32_t c = u[other % 3], d = u[(other % 3 + 1) % 3];
      if (c == b && d == a) {
        ++uses;
        twin = other;
      } else if (c == a && d == b) {
        ++same_direction;
      }
    }
    if (uses + same_direction > 1) {
      throw InputError(where + ": " + edge_name(low, high) + " has " +
                       std::to_string(uses + same_direction + 1) +
                       " faces; expected 2 (non-manifold)");
    }
    if (same_direction == 1) {
      throw InputError(where + ": " + edge_name(low, high) +
                       ": both faces run it the same way (inconsistent orientation)");
    }
    const auto edge = static_cast<std::uint32_t>(adjacency.edges.size());
    EdgeRecord record{low, high, face, kNoFace, a == low};
    if (twin == kUnassigned) {
      if (!allow_open)
        throw InputError(where + ": " + edge_name(low, high) +
                         " has 1 face; the mesh is not closed");
    } else {
      record.f1 = twin / 3;
      adjacency.face_edges[twin / 3][twin % 3] = edge;
    }
    adjacency.face_edges[face][corner] = edge;
    adjacency.edges.push_back(record);
  }
  return adjacency;
}

int edge_corner(const Adjacency& adjacency, std::uint32_t face, std::uint32_t edge) {
  const auto& edges = adjacency.face_edges[face];
  return edges[0] == edge ? 0 : edges[1] == edge ? 1 : 2;
}

}  // namespace wedge
