#include "formats/half_edges.h"

#include <algorithm>

namespace wedge {

HalfEdgeBuckets bucket_half_edges(const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                  size_t vertex_count) {
  const auto count = static_cast<std::uint32_t>(triangles.size() * 3);
  const auto low = [&](std::uint32_t h) {
    return std::min(half_edge_from(triangles, h), half_edge_to(triangles, h));
  };
  HalfEdgeBuckets buckets{std::vector<std::uint32_t>(vertex_count + 1, 0),
                          std::vector<std::uint32_t>(count)};
  for (std::uint32_t h = 0; h < count; ++h) ++buckets.start[low(h) + 1];
  for (size_t v = 0; v < vertex_count; ++v) buckets.start[v + 1] += buckets.start[v];
  std::vector<std::uint32_t> fill(buckets.start.begin(), buckets.start.end() - 1);
  for (std::uint32_t h = 0; h < count; ++h) buckets.half_edges[fill[low(h)]++] = h;
  return buckets;
}

}  // namespace wedge
