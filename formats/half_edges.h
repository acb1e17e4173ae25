// The half-edges of a triangle mesh by index, and their buckets by smaller vertex: what the
// edge table (adjacency.h), meshprep's surface checks and its linear repair each build on.
// Half-edge h = 3f + k runs from corner k to corner k + 1 of face f. Bucketed by their
// smaller vertex with a counting sort, the half-edges of one undirected edge fall in one
// short bucket, whatever the mesh's size, in time and memory linear in it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace wedge {

/// The vertex half-edge `h` of `triangles` starts at.
inline std::uint32_t half_edge_from(const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                    std::uint32_t h) {
  return triangles[h / 3][h % 3];
}

/// The vertex half-edge `h` of `triangles` ends at.
inline std::uint32_t half_edge_to(const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                  std::uint32_t h) {
  return triangles[h / 3][(h % 3 + 1) % 3];
}

/// Every half-edge of `triangles` by its smaller vertex: bucket v is
/// half_edges[start[v] .. start[v + 1]), in increasing half-edge order.
struct HalfEdgeBuckets {
  std::vector<std::uint32_t> start;  ///< vertex_count + 1 offsets
  std::vector<std::uint32_t> half_edges;
};

/// Buckets the half-edges of `triangles`, whose indices must all be below `vertex_count`.
HalfEdgeBuckets bucket_half_edges(const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                  size_t vertex_count);

}  // namespace wedge
