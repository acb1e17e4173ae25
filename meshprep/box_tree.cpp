#include "meshprep/detail/box_tree.h"

#include <algorithm>
#include <numeric>

namespace wedge::meshprep {

namespace {

constexpr std::uint32_t kLeafSize = 4;

double centre(const Aabb& box, int axis) { return box.min[axis] + box.max[axis]; }

}  // namespace

BoxTree::BoxTree(std::vector<Aabb> boxes) : boxes_(std::move(boxes)), order_(boxes_.size()) {
  std::iota(order_.begin(), order_.end(), 0u);
  if (!boxes_.empty()) build(0, static_cast<std::uint32_t>(boxes_.size()));
}

std::uint32_t BoxTree::build(std::uint32_t first, std::uint32_t count) {
  const std::uint32_t index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Aabb bounds;
  for (std::uint32_t i = first; i < first + count; ++i) bounds.add(boxes_[order_[i]]);
  nodes_[index].bounds = bounds;
  if (count <= kLeafSize) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  // Median split on the longest axis of the bounds.
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (bounds.max[a] - bounds.min[a] > bounds.max[axis] - bounds.min[axis]) axis = a;
  const auto begin = order_.begin() + first;
  std::nth_element(begin, begin + count / 2, begin + count, [&](std::uint32_t a, std::uint32_t b) {
    const double ca = centre(boxes_[a], axis), cb = centre(boxes_[b], axis);
    return ca < cb || (ca == cb && a < b);
  });
  const std::uint32_t left = build(first, count / 2);
  const std::uint32_t right = build(first + count / 2, count - count / 2);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

std::vector<std::uint32_t> BoxTree::containing(const Aabb& box) const {
  std::vector<std::uint32_t> found;
  if (nodes_.empty()) return found;
  std::vector<std::uint32_t> stack{0};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    // A node's bounds hold all its boxes, so a box it does not contain, none of them does.
    if (!node.bounds.contains(box)) continue;
    if (node.count == 0) {
      stack.push_back(node.left);
      stack.push_back(node.right);
      continue;
    }
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
      if (boxes_[order_[i]].contains(box)) found.push_back(order_[i]);
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace wedge::meshprep
