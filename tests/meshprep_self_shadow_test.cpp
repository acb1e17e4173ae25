// The caster's shadow on itself (meshprep/self_shadow.h) and the tolerance rule with it
// (lod_tolerance.h): ray-cast gaps against the closed form of a box above a plate, one
// caster of two solids, and the rule's bound at the measured gap.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "meshprep/lod_tolerance.h"
#include "meshprep/self_shadow.h"
#include "tests/fixtures/mesh_fixtures.h"

namespace wedge::meshprep {
namespace {

using testing::Vec3;

// One caster of two solids: a plate whose top is y = 0 and a cube over it, 1 <= y <= 2.
TriangleMesh cube_over_plate() {
  TriangleMesh caster = testing::box_mesh({-2, -0.2, -2}, {2, 0, 2});
  const TriangleMesh cube = testing::box_mesh({-0.5, 1, -0.5}, {0.5, 2, 0.5});
  const auto offset = static_cast<std::uint32_t>(caster.positions.size());
  caster.positions.insert(caster.positions.end(), cube.positions.begin(), cube.positions.end());
  for (const auto& t : cube.triangles)
    caster.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return caster;
}

size_t vertex_at(const TriangleMesh& mesh, const Vec3& p) {
  for (size_t v = 0; v < mesh.positions.size(); ++v)
    if (mesh.positions[v] == p) return v;
  ADD_FAILURE() << "no vertex at " << p[0] << "," << p[1] << "," << p[2];
  return 0;
}

// From `p` along the ray from `light` through it, the distance to the plane y = 0.
double drop_to_plate(const Vec3& p, const Vec3& light) {
  return p[1] * testing::norm3(testing::sub(p, light)) / (light[1] - p[1]);
}

TEST(SelfShadowGaps, AreTheDropToTheLitFaceBehind) {
  const TriangleMesh caster = cube_over_plate();
  // A light of no size: all five rays are the centre's.
  const Vec3 light{0.6, 10, 0.6};
  const std::vector<double> gaps = self_shadow_gaps(caster, {{light, 1e-12}});
  ASSERT_EQ(gaps.size(), caster.positions.size());
  // The bottom corner's ray falls past the cube onto the plate.
  const Vec3 bottom{-0.5, 1, -0.5};
  EXPECT_NEAR(gaps[vertex_at(caster, bottom)], drop_to_plate(bottom, light), 1e-9);
  // The top corner's ray goes through the cube: its way out through the cube's bottom is
  // in the umbra and does not count; the plate's top, where it enters, does.
  const Vec3 top{0.5, 2, 0.5};
  EXPECT_NEAR(gaps[vertex_at(caster, top)], drop_to_plate(top, light), 1e-9);
  EXPECT_GT(gaps[vertex_at(caster, top)], 1.5) << "the cube's own bottom was taken";
  // The plate's corners shadow nothing of the caster.
  for (const Vec3& corner : {Vec3{2, 0, 2}, Vec3{-2, -0.2, 2}})
    EXPECT_EQ(gaps[vertex_at(caster, corner)], std::numeric_limits<double>::infinity());
}

TEST(SelfShadowGaps, TakeTheNearestRayOfTheLightsRim) {
  const TriangleMesh caster = cube_over_plate();
  const Vec3 light{0, 10, 0};
  const Vec3 bottom{0.5, 1, 0.5};
  const double centre_drop = drop_to_plate(bottom, light);
  const std::vector<double> gaps = self_shadow_gaps(caster, {{light, 1e-12}, {light, 0.5}});
  const size_t v = vertex_at(caster, bottom);
  EXPECT_NEAR(gaps[2 * v], centre_drop, 1e-9);
  // A rim ray tilted towards the axis falls more steeply, so reaches the plate sooner; no
  // ray reaches it sooner than straight down, 1 m.
  EXPECT_LT(gaps[2 * v + 1], centre_drop - 1e-4);
  EXPECT_GE(gaps[2 * v + 1], 1.0);
}

TEST(ShadowLodTolerance, TheCastersOwnGapBoundsItLikeABox) {
  const LodLight light{{0, 5, 0}, 0.5};
  const LodTolerance field = LodTolerance::from_lights({light}, {}, 0.1);
  const std::array<double, 3> p{0, 1, 0};
  const double d_o = 4, g = 1;
  EXPECT_TRUE(field.bounds_self_shadow());
  EXPECT_NEAR(field.at(p, std::vector<double>{g}),
              0.1 * std::sqrt(d_o / g) * 2 * 0.5 * g / (g + d_o), 1e-12);
  const double far = std::numeric_limits<double>::infinity();
  EXPECT_EQ(field.at(p, std::vector<double>{far}), field.at(p));
  // A box nearer than the caster's own gap is the one that holds.
  const LodTolerance boxed =
      LodTolerance::from_lights({light}, {Aabb{{-1, -1, -1}, {1, 0.9, 1}}}, 0.1);
  EXPECT_NEAR(boxed.at(p, std::vector<double>{g}), 0.25 * 2 * 0.5 * 0.1 / (0.1 + d_o), 1e-12)
      << "sqrt(d_o / 0.1) = 6.3, so e is 1/4";
  // --shadow-lod METRES is what the user asked for, everywhere.
  const LodTolerance uniform = LodTolerance::uniform(0.03, {light});
  EXPECT_FALSE(uniform.bounds_self_shadow());
  EXPECT_EQ(uniform.at(p, std::vector<double>{g}), 0.03);
}

}  // namespace
}  // namespace wedge::meshprep
