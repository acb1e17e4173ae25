#include "meshprep/scene_tree.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wedge::meshprep {

namespace {

std::uint32_t level_offset(std::uint32_t level) { return ((1u << (2 * level)) - 1) / 3; }

// The box corner farthest along `normal` (positive vertex) or against it.
std::array<double, 3> corner_along(const Aabb& box, const std::array<double, 3>& normal,
                                   bool positive) {
  std::array<double, 3> p{};
  for (int a = 0; a < 3; ++a) p[a] = (normal[a] >= 0) == positive ? box.max[a] : box.min[a];
  return p;
}

double signed_distance(const Plane& plane, const std::array<double, 3>& p) {
  return plane.normal[0] * p[0] + plane.normal[1] * p[1] + plane.normal[2] * p[2] + plane.d;
}

}  // namespace

bool intersects(const Aabb& box, const Sphere& sphere) {
  double squared = 0;
  for (int a = 0; a < 3; ++a) {
    const double c = sphere.center[a];
    const double gap = c < box.min[a] ? box.min[a] - c : c > box.max[a] ? c - box.max[a] : 0;
    squared += gap * gap;
  }
  return squared <= sphere.radius * sphere.radius;
}

bool contains(const Sphere& sphere, const Aabb& box) {
  double squared = 0;
  for (int a = 0; a < 3; ++a) {
    const double far =
        std::max(std::abs(box.min[a] - sphere.center[a]), std::abs(box.max[a] - sphere.center[a]));
    squared += far * far;
  }
  return squared <= sphere.radius * sphere.radius;
}

bool intersects(const Aabb& box, const Frustum& frustum) {
  // Conservative, as usual for culling: a box outside no single plane counts as meeting.
  for (const Plane& plane : frustum)
    if (signed_distance(plane, corner_along(box, plane.normal, true)) < 0) return false;
  return true;
}

bool contains(const Frustum& frustum, const Aabb& box) {
  for (const Plane& plane : frustum)
    if (signed_distance(plane, corner_along(box, plane.normal, false)) < 0) return false;
  return true;
}

bool intersects(const Aabb& box, const Aabb& other) { return box.intersects(other); }
bool contains(const Aabb& outer, const Aabb& box) { return outer.contains(box); }

SceneTree::SceneTree(const Aabb& bounds, double leaf_size)
    : bounds_(bounds), leaf_size_(leaf_size) {
  if (bounds.empty() || !(leaf_size > 0))
    throw std::invalid_argument("scene tree needs bounds and a positive leaf size");
  const double side = std::max(bounds.max[0] - bounds.min[0], bounds.max[2] - bounds.min[2]);
  while (depth_ < kMaxDepth && side / std::ldexp(1.0, static_cast<int>(depth_)) > leaf_size)
    ++depth_;
  heads_.assign(level_offset(depth_ + 1), kNil);
}

std::uint32_t SceneTree::level_of(std::uint32_t node) const {
  std::uint32_t level = 0;
  while (level < depth_ && node >= level_offset(level + 1)) ++level;
  return level;
}

Aabb SceneTree::node_box(std::uint32_t node) const {
  const std::uint32_t level = level_of(node);
  const std::uint32_t cells = 1u << level, index = node - level_offset(level);
  const std::uint32_t ix = index % cells, iz = index / cells;
  Aabb box = bounds_;
  const double wx = (bounds_.max[0] - bounds_.min[0]) / cells;
  const double wz = (bounds_.max[2] - bounds_.min[2]) / cells;
  box.min[0] = bounds_.min[0] + ix * wx;
  box.max[0] = ix + 1 == cells ? bounds_.max[0] : bounds_.min[0] + (ix + 1) * wx;
  box.min[2] = bounds_.min[2] + iz * wz;
  box.max[2] = iz + 1 == cells ? bounds_.max[2] : bounds_.min[2] + (iz + 1) * wz;
  return box;
}

std::uint32_t SceneTree::parent_of(std::uint32_t node) const {
  const std::uint32_t level = level_of(node);
  const std::uint32_t cells = 1u << level, index = node - level_offset(level);
  const std::uint32_t ix = index % cells, iz = index / cells;
  return level_offset(level - 1) + (iz / 2) * (cells / 2) + ix / 2;
}

std::uint32_t SceneTree::child_of(std::uint32_t node, int quadrant) const {
  const std::uint32_t level = level_of(node);
  const std::uint32_t cells = 1u << level, index = node - level_offset(level);
  const std::uint32_t ix = 2 * (index % cells) + (quadrant & 1),
                      iz = 2 * (index / cells) + (quadrant >> 1);
  return level_offset(level + 1) + iz * (2 * cells) + ix;
}

std::uint32_t SceneTree::descend(std::uint32_t node, const Aabb& box) const {
  while (level_of(node) < depth_) {
    std::uint32_t fitting = kNil;
    for (int q = 0; q < 4 && fitting == kNil; ++q) {
      const std::uint32_t child = child_of(node, q);
      if (node_box(child).contains(box)) fitting = child;
    }
    if (fitting == kNil) break;
    node = fitting;
  }
  return node;
}

void SceneTree::link(Handle handle, std::uint32_t node) {
  Object& object = objects_[handle];
  object.node = node;
  object.prev = kNil;
  object.next = heads_[node];
  if (object.next != kNil) objects_[object.next].prev = handle;
  heads_[node] = handle;
}

void SceneTree::unlink(Handle handle) {
  Object& object = objects_[handle];
  if (object.prev != kNil)
    objects_[object.prev].next = object.next;
  else
    heads_[object.node] = object.next;
  if (object.next != kNil) objects_[object.next].prev = object.prev;
  object.node = object.prev = object.next = kNil;
}

SceneTree::Handle SceneTree::insert(const Aabb& box) {
  const auto handle = static_cast<Handle>(objects_.size());
  objects_.push_back({box});
  link(handle, descend(0, box));
  return handle;
}

void SceneTree::remove(Handle handle) { unlink(handle); }

void SceneTree::update(Handle handle, const Aabb& box) {
  std::uint32_t node = objects_[handle].node;
  objects_[handle].box = box;
  while (node != 0 && !node_box(node).contains(box)) node = parent_of(node);
  node = descend(node, box);
  if (node == objects_[handle].node) return;
  unlink(handle);
  link(handle, node);
}

template <typename Volume>
void SceneTree::visit(std::uint32_t node, const Volume& volume, bool all_inside,
                      std::vector<Handle>& out) const {
  // The root may hold boxes that stick out of the scene bounds, so its objects are
  // always tested one by one.
  const bool take_all = all_inside && node != 0;
  for (std::uint32_t h = heads_[node]; h != kNil; h = objects_[h].next)
    if (take_all || intersects(objects_[h].box, volume)) out.push_back(h);
  if (level_of(node) == depth_) return;
  for (int q = 0; q < 4; ++q) {
    const std::uint32_t child = child_of(node, q);
    if (all_inside) {
      visit(child, volume, true, out);
      continue;
    }
    const Aabb box = node_box(child);
    if (!intersects(box, volume)) continue;
    visit(child, volume, contains(volume, box), out);
  }
}

template <typename Volume>
std::vector<SceneTree::Handle> SceneTree::query_volume(const Volume& volume) const {
  std::vector<Handle> out;
  visit(0, volume, false, out);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<SceneTree::Handle> SceneTree::query(const Aabb& box) const { return query_volume(box); }
std::vector<SceneTree::Handle> SceneTree::query(const Sphere& sphere) const {
  return query_volume(sphere);
}
std::vector<SceneTree::Handle> SceneTree::query(const Frustum& frustum) const {
  return query_volume(frustum);
}

}  // namespace wedge::meshprep
