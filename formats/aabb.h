// Axis-aligned bounding boxes in world space (metres), shared by the scene tree, the
// shadow-volume bounds of thesis 5.2 and the asset.
#pragma once

#include <algorithm>
#include <array>
#include <limits>

namespace wedge {

/// A box [min, max]; empty() until something is added.
struct Aabb {
  std::array<double, 3> min{std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity()};
  std::array<double, 3> max{-std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity()};

  /// True when no point was added.
  bool empty() const { return min[0] > max[0]; }
  /// Grows the box to hold `p`.
  void add(const std::array<double, 3>& p) {
    for (int a = 0; a < 3; ++a) {
      min[a] = std::min(min[a], p[a]);
      max[a] = std::max(max[a], p[a]);
    }
  }
  /// Grows the box to hold `other`.
  void add(const Aabb& other) {
    if (other.empty()) return;
    add(other.min);
    add(other.max);
  }
  /// True when `other` lies inside this box (boundaries included).
  bool contains(const Aabb& other) const {
    for (int a = 0; a < 3; ++a)
      if (other.min[a] < min[a] || other.max[a] > max[a]) return false;
    return true;
  }
  /// True when the boxes share a point.
  bool intersects(const Aabb& other) const {
    for (int a = 0; a < 3; ++a)
      if (other.max[a] < min[a] || other.min[a] > max[a]) return false;
    return true;
  }
  bool operator==(const Aabb&) const = default;
};

}  // namespace wedge
