// The scene tree of thesis 5.3: a quad-tree over the scene bounds, subdivided along X and
// Z, preallocated down to a leaf size and never restructured, so objects move by O(1)
// removal and O(depth) insertion. Objects live in the tightest node that contains them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "formats/aabb.h"

namespace wedge::meshprep {

/// A plane n . x + d >= 0 bounding a frustum's inside.
struct Plane {
  std::array<double, 3> normal{};
  double d = 0;
};

/// Six inward-facing planes (any convex set of planes works).
using Frustum = std::vector<Plane>;

/// A sphere, e.g. a light's sphere of influence (thesis 5.4).
struct Sphere {
  std::array<double, 3> center{};
  double radius = 0;
};

/// The preallocated quad-tree. Node n of level l has index (4^l - 1) / 3 + iz * 2^l + ix.
class SceneTree {
 public:
  using Handle = std::uint32_t;

  /// Preallocates every node over `bounds`, halving X and Z until both sides of a leaf
  /// are at most `leaf_size` metres (depth capped at kMaxDepth).
  SceneTree(const Aabb& bounds, double leaf_size);

  static constexpr std::uint32_t kMaxDepth = 10;

  /// Inserts an object with box `box` into the tightest node that contains it, in
  /// O(depth); a box outside the scene bounds stays in the root. Returns its handle.
  Handle insert(const Aabb& box);
  /// Removes an object in O(1). Its handle must not be used again.
  void remove(Handle handle);
  /// Moves an object: walks up from its node until the new box fits, then down as far as
  /// it fits (thesis 5.3). No work when it still fits its node and no child.
  void update(Handle handle, const Aabb& box);

  /// Objects whose boxes meet the volume. Subtrees whose box lies wholly inside are taken
  /// without further tests; wholly outside ones are skipped. Results are sorted.
  std::vector<Handle> query(const Aabb& box) const;
  std::vector<Handle> query(const Sphere& sphere) const;
  std::vector<Handle> query(const Frustum& frustum) const;

  /// The node that holds `handle`.
  std::uint32_t node_of(Handle handle) const { return objects_[handle].node; }
  /// The box an object was inserted or last updated with.
  const Aabb& box_of(Handle handle) const { return objects_[handle].box; }
  /// The box of node `node`: its X-Z cell, with the scene's full Y range.
  Aabb node_box(std::uint32_t node) const;
  /// The level of node `node` (0 for the root).
  std::uint32_t level_of(std::uint32_t node) const;
  /// Levels below the root.
  std::uint32_t depth() const { return depth_; }
  /// Number of preallocated nodes.
  size_t node_count() const { return heads_.size(); }
  const Aabb& bounds() const { return bounds_; }
  double leaf_size() const { return leaf_size_; }

  /// The tightest node below (or at) `start` that contains `box`, walking down.
  std::uint32_t descend(std::uint32_t start, const Aabb& box) const;

 private:
  static constexpr std::uint32_t kNil = 0xffffffffu;
  struct Object {
    Aabb box;
    std::uint32_t node = kNil, prev = kNil, next = kNil;
  };
  enum class Overlap { outside, partial, inside };

  template <typename Volume>
  std::vector<Handle> query_volume(const Volume& volume) const;
  template <typename Volume>
  void visit(std::uint32_t node, const Volume& volume, bool all_inside,
             std::vector<Handle>& out) const;
  void link(Handle handle, std::uint32_t node);
  void unlink(Handle handle);
  std::uint32_t parent_of(std::uint32_t node) const;
  std::uint32_t child_of(std::uint32_t node, int quadrant) const;

  Aabb bounds_;
  double leaf_size_;
  std::uint32_t depth_ = 0;
  std::vector<std::uint32_t> heads_;  // first object of each node
  std::vector<Object> objects_;
};

/// Which part of `box` lies in each volume (used by the queries and by light culling).
bool intersects(const Aabb& box, const Aabb& other);
bool intersects(const Aabb& box, const Sphere& sphere);
bool intersects(const Aabb& box, const Frustum& frustum);
bool contains(const Aabb& outer, const Aabb& box);
bool contains(const Sphere& sphere, const Aabb& box);
bool contains(const Frustum& frustum, const Aabb& box);

}  // namespace wedge::meshprep
