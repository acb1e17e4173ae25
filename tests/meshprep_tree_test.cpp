// The scene tree (thesis 5.3) and the bounds and culling of thesis 5.2 and 5.4, checked
// against brute force and against the CPU extrusion of real shadow meshes.
#include <gtest/gtest.h>

#include <random>

#include "formats/adjacency.h"
#include "formats/shadow_mesh.h"
#include "meshprep/scene_tree.h"
#include "meshprep/shadow_bounds.h"
#include "tests/fixtures/mesh_fixtures.h"

namespace wedge::meshprep {
namespace {

Aabb box_at(double x, double y, double z, double size) {
  Aabb box;
  box.add(std::array<double, 3>{x, y, z});
  box.add(std::array<double, 3>{x + size, y + size, z + size});
  return box;
}

Aabb scene_bounds() {
  Aabb bounds;
  bounds.add(std::array<double, 3>{0, 0, 0});
  bounds.add(std::array<double, 3>{80, 10, 80});
  return bounds;
}

std::vector<Aabb> random_boxes(unsigned seed, int count) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> position(0, 76), size(0.1, 4), height(0, 6);
  std::vector<Aabb> boxes;
  for (int i = 0; i < count; ++i)
    boxes.push_back(box_at(position(random), height(random), position(random), size(random)));
  return boxes;
}

template <typename Volume>
std::vector<SceneTree::Handle> brute_force(const std::vector<Aabb>& boxes,
                                           const std::vector<bool>& alive, const Volume& volume) {
  std::vector<SceneTree::Handle> hits;
  for (SceneTree::Handle h = 0; h < boxes.size(); ++h)
    if (alive[h] && intersects(boxes[h], volume)) hits.push_back(h);
  return hits;
}

TEST(SceneTree, PreallocatesDownToTheLeafSize) {
  const SceneTree tree(scene_bounds(), 5);
  EXPECT_EQ(tree.depth(), 4u);  // 80 m / 2^4 = 5 m leaves
  EXPECT_EQ(tree.node_count(), 1u + 4 + 16 + 64 + 256);
  const Aabb leaf = tree.node_box(static_cast<std::uint32_t>(tree.node_count() - 1));
  EXPECT_DOUBLE_EQ(leaf.max[0] - leaf.min[0], 5);
  EXPECT_DOUBLE_EQ(leaf.max[2] - leaf.min[2], 5);
  EXPECT_DOUBLE_EQ(leaf.max[1] - leaf.min[1], 10);  // Y is not subdivided
}

TEST(SceneTree, PutsEachObjectInTheTightestNode) {
  SceneTree tree(scene_bounds(), 5);
  const auto boxes = random_boxes(7, 300);
  for (const auto& box : boxes) {
    const auto handle = tree.insert(box);
    const std::uint32_t node = tree.node_of(handle);
    EXPECT_TRUE(tree.node_box(node).contains(box));
    EXPECT_EQ(tree.descend(node, box), node);  // no child fits it
  }
  // A box over the centre lines fits only the root.
  EXPECT_EQ(tree.node_of(tree.insert(box_at(39, 1, 39, 2))), 0u);
}

TEST(SceneTree, QueriesMatchBruteForceThroughRemovalsAndMoves) {
  SceneTree tree(scene_bounds(), 5);
  auto boxes = random_boxes(11, 400);
  std::vector<bool> alive(boxes.size(), true);
  for (const auto& box : boxes) tree.insert(box);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> position(0, 76);
  for (SceneTree::Handle h = 0; h < boxes.size(); h += 3) {
    tree.remove(h);
    alive[h] = false;
  }
  for (SceneTree::Handle h = 1; h < boxes.size(); h += 3) {
    boxes[h] = box_at(position(random), 1, position(random), 1.5);
    tree.update(h, boxes[h]);
    EXPECT_TRUE(tree.node_box(tree.node_of(h)).contains(boxes[h]));
    EXPECT_EQ(tree.descend(0, boxes[h]), tree.node_of(h));  // same node as a fresh insert
  }
  for (int q = 0; q < 20; ++q) {
    const Sphere sphere{{position(random), 3, position(random)}, 2.0 + q};
    EXPECT_EQ(tree.query(sphere), brute_force(boxes, alive, sphere));
    const Aabb box = box_at(position(random), 0, position(random), 1.0 + q);
    EXPECT_EQ(tree.query(box), brute_force(boxes, alive, box));
    // A frustum-like wedge: four planes through a point, facing +x, and a far plane.
    const double x0 = position(random), z0 = position(random);
    const Frustum frustum = {{{1, 0, 0.5}, -(x0 + 0.5 * z0)},
                             {{1, 0, -0.5}, -(x0 - 0.5 * z0)},
                             {{0, 1, 0}, 0},
                             {{0, -1, 0}, 10},
                             {{-1, 0, 0}, x0 + 20.0}};
    EXPECT_EQ(tree.query(frustum), brute_force(boxes, alive, frustum));
  }
}

TEST(ShadowBounds, HoldEveryExtrudedVertexOfTheShadowMesh) {
  const TriangleMesh torus = testing::torus_mesh(1.5, 0.4, 16, 8);
  const ShadowMeshData shadow = build_shadow_mesh(torus, build_adjacency(torus, "torus"));
  Aabb caster;
  for (const auto& p : shadow.positions) caster.add(std::array<double, 3>{p[0], p[1], p[2]});
  for (const std::array<double, 3>& light :
       std::vector<std::array<double, 3>>{{0, 0, 4}, {3, 1, 0.2}, {0.1, 0, 0}, {-5, 2, 2}}) {
    const double range = 12;
    const Aabb bounds = extruded_shadow_bounds(caster, light, range);
    // Not much larger than needed either: within the box of the range sphere.
    for (int a = 0; a < 3; ++a) EXPECT_LE(bounds.max[a] - bounds.min[a], 2 * range + 1e-3);
    for (const auto& p : extrude_shadow_mesh(shadow, light, range)) {
      for (int a = 0; a < 3; ++a) {
        EXPECT_GE(p[a], bounds.min[a]);
        EXPECT_LE(p[a], bounds.max[a]);
      }
    }
  }
}

// Why the bound is not the thesis's: the box of the eight extruded corners (5.2) misses
// the extruded pole of a sphere straight below the light.
TEST(ShadowBounds, ThesisEightCornerBoxMissesTheRangeSphereBulge) {
  const TriangleMesh ball = testing::sphere_mesh({0, 0, 0}, 2, 12, 16);
  const ShadowMeshData shadow = build_shadow_mesh(ball, build_adjacency(ball, "ball"));
  const std::array<double, 3> light = {0, 0, 5};
  const double range = 10;
  double corner_low = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const std::array<double, 3> p = {corner & 1 ? 2.0 : -2.0, corner & 2 ? 2.0 : -2.0,
                                     corner & 4 ? 2.0 : -2.0};
    const auto d = testing::sub(p, light);
    corner_low = std::min(corner_low, light[2] + d[2] * range / testing::norm3(d));
  }
  double lowest = 0;
  for (const auto& p : extrude_shadow_mesh(shadow, light, range)) lowest = std::min(lowest, p[2]);
  EXPECT_NEAR(lowest, light[2] - range, 1e-5);  // the pole moves straight down
  EXPECT_LT(lowest, corner_low - 0.5);          // the thesis box is too small by over 0.5 m
  Aabb caster;
  caster.add(std::array<double, 3>{-2, -2, -2});
  caster.add(std::array<double, 3>{2, 2, 2});
  EXPECT_LE(extruded_shadow_bounds(caster, light, range).min[2], lowest);
}

TEST(ShadowBounds, UnlimitedRangeExtrudesPastTheScene) {
  const Aabb scene = scene_bounds();
  const std::array<double, 3> light = {10, 8, 10};
  const double range = effective_range(scene, light, 0);
  for (int corner = 0; corner < 8; ++corner) {
    // Any point of the scene, pushed along its ray from the light by the extrusion,
    // ends at least a scene diagonal beyond the farthest corner.
    const std::array<double, 3> p = {corner & 1 ? 80.0 : 0.0, corner & 2 ? 10.0 : 0.0,
                                     corner & 4 ? 80.0 : 0.0};
    EXPECT_GT(range, testing::norm3(testing::sub(p, light)));
  }
  EXPECT_EQ(effective_range(scene, light, 7.5), 7.5);
}

TEST(LightCulling, SkipsLightsAndShadowsOutsideTheFrustum) {
  SceneTree tree(scene_bounds(), 5);
  const std::vector<Aabb> boxes = {box_at(10, 0, 10, 1), box_at(30, 0, 10, 1),
                                   box_at(70, 0, 70, 1)};
  for (const auto& box : boxes) tree.insert(box);
  // The view looks at the slab x in [0, 20] only.
  const Frustum view = {{{1, 0, 0}, 0}, {{-1, 0, 0}, 20}};
  const CullingLight near{{12, 5, 10}, 25, 0, std::nullopt};
  EXPECT_TRUE(light_affects_frustum(near, view));
  EXPECT_EQ(casters_in_range(tree, near), (std::vector<SceneTree::Handle>{0, 1}));
  // Caster 1 at x = 30 throws its shadow away from the light, out of the view.
  EXPECT_EQ(visible_shadow_casters(tree, boxes, near, view), (std::vector<SceneTree::Handle>{0}));
  const CullingLight far_light{{70, 5, 70}, 10, 0, std::nullopt};
  EXPECT_FALSE(light_affects_frustum(far_light, view));
  EXPECT_TRUE(visible_shadow_casters(tree, boxes, far_light, view).empty());
  // A light beyond x = 20 whose shadow of caster 1 is cast back into the view.
  const CullingLight behind{{40, 1, 10.5}, 40, 0, std::nullopt};
  EXPECT_EQ(visible_shadow_casters(tree, boxes, behind, view),
            (std::vector<SceneTree::Handle>{0, 1}));
}

// A planar light (docs/scenes.md section 9) culls with its bounding sphere and its lit
// half-space: a caster wholly behind its plane gets no loops; one that crosses it does.
TEST(LightCulling, PlanarLightsCullBehindTheirPlaneAndReachWithTheirOutline) {
  SceneTree tree(scene_bounds(), 5);
  // Below the light (lit), above it (behind), straddling its plane, and one just past the
  // range from the centre but within range plus the outline's radius.
  const std::vector<Aabb> boxes = {box_at(10, 0, 10, 1), box_at(10, 8, 10, 1),
                                   box_at(14, 4.5, 10, 1), box_at(10, 0, 25, 1)};
  for (const auto& box : boxes) tree.insert(box);
  AssetLight light;
  light.shape = AssetLightShape::rect;
  light.position = {10, 5, 10};
  light.axis_u = {1, 0, 0};
  light.axis_v = {0, 0, -1};  // -(u x v) = (0, -1, 0): it emits down
  light.half_size = {1.5, 2};
  light.radius = 2.5;
  const CullingLight culling = culling_light(light, 14);
  EXPECT_EQ(culling.radius, 2.5);
  ASSERT_TRUE(culling.lit_side.has_value());
  EXPECT_EQ(culling.lit_side->normal, (std::array<double, 3>{0, -1, 0}));
  EXPECT_EQ(casters_in_range(tree, culling), (std::vector<SceneTree::Handle>{0, 2, 3}));
  // A sphere light at the same place culls by distance alone.
  AssetLight sphere = light;
  sphere.shape = AssetLightShape::sphere;
  EXPECT_EQ(casters_in_range(tree, culling_light(sphere, 14)),
            (std::vector<SceneTree::Handle>{0, 1, 2}));
}

}  // namespace
}  // namespace wedge::meshprep
