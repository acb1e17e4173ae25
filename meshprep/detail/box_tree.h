// A static bounding-volume hierarchy over boxes, for one query: which boxes contain a
// given box. Nesting tests in solid_orientation.cpp ask it for each component, so a mesh
// of many parts costs O(n log n) box tests instead of comparing every pair, which made
// repairing a 100k-triangle soup take minutes (random soups).
#pragma once

#include <cstdint>
#include <vector>

#include "formats/aabb.h"

namespace wedge::meshprep {

/// The hierarchy over `boxes` (kept by index). Building is O(n log n) and deterministic:
/// splits order boxes by centre, ties by index.
class BoxTree {
 public:
  /// Builds the tree over `boxes`; their indices are what queries return.
  explicit BoxTree(std::vector<Aabb> boxes);

  /// Indices of the boxes that contain `box` (boundaries included), in increasing order.
  std::vector<std::uint32_t> containing(const Aabb& box) const;

 private:
  struct Node {
    Aabb bounds;
    std::uint32_t first = 0, count = 0;  ///< a leaf's range in order_
    std::uint32_t left = 0, right = 0;   ///< an inner node's children (count == 0)
  };
  std::uint32_t build(std::uint32_t first, std::uint32_t count);

  std::vector<Aabb> boxes_;
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace wedge::meshprep
