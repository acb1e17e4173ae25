// Union-find over the integers 0 .. n-1 (path halving; the smaller index is kept as the
// root, so a set's root is its first member and results do not depend on the order of
// joins): the connected components of meshes, by shared vertices or by shared edges.
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace wedge {

/// Disjoint sets of the integers 0 .. n-1.
class DisjointSets {
 public:
  /// `n` sets of one member each.
  explicit DisjointSets(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
  /// The root of `i`'s set: its smallest member.
  std::uint32_t find(std::uint32_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  /// Merges the sets of `a` and `b`.
  void join(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace wedge
