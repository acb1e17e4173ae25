// The caster's shadow on itself (meshprep/self_shadow.h) and the tolerance rule with it
// (lod_tolerance.h): ray-cast gaps against the closed form of a box above a plate, one
// caster of two solids; a receiver in penumbra under an overhang; and the rule's bound at
// the measured gap.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>

#include "meshprep/lod_tolerance.h"
#include "meshprep/self_shadow.h"
#include "tests/fixtures/mesh_fixtures.h"

namespace wedge::meshprep {
namespace {

// The rays are Embree's, in float: a gap of about a metre is good to a few 1e-8.
constexpr double kFloatRay = 1e-6;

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

// The least drop to the plate from vertex `v` and from the centroids of its faces (the
// faces it moves): the closed form of the gap under a point light where every ray
// through the cube leaves it by a face in the umbra and then enters the plate.
double least_drop(const TriangleMesh& caster, size_t v, const Vec3& light) {
  double least = drop_to_plate(caster.positions[v], light);
  for (const auto& t : caster.triangles) {
    if (t[0] != v && t[1] != v && t[2] != v) continue;
    Vec3 centroid{};
    for (std::uint32_t c : t)
      for (size_t a = 0; a < 3; ++a) centroid[a] += caster.positions[c][a] / 3;
    least = std::min(least, drop_to_plate(centroid, light));
  }
  return least;
}

TEST(SelfShadowGaps, AreTheDropToTheLitFaceBehind) {
  const TriangleMesh caster = cube_over_plate();
  // A light of no size: all five rays are the centre's, and no point is in penumbra.
  const Vec3 light{0.6, 10, 0.6};
  const std::vector<double> gaps = self_shadow_gaps(caster, {{light, 1e-12}});
  ASSERT_EQ(gaps.size(), caster.positions.size());
  // A bottom corner's ray, and its faces' centroids' rays, fall past or through the cube
  // onto the plate.
  const Vec3 bottom{-0.5, 1, -0.5};
  EXPECT_NEAR(gaps[vertex_at(caster, bottom)], least_drop(caster, vertex_at(caster, bottom), light),
              kFloatRay);
  // A top corner's rays go through the cube: their way out through the cube's bottom or
  // sides is in the umbra and does not count; the plate's top, where they enter, does.
  // Its lowest face centroid is on a side, a third of the way up.
  const Vec3 top{0.5, 2, 0.5};
  const size_t v = vertex_at(caster, top);
  EXPECT_NEAR(gaps[v], least_drop(caster, v, light), kFloatRay);
  EXPECT_GT(gaps[v], drop_to_plate({0.5, 4.0 / 3, 0.5}, light) - 0.1)
      << "the cube's own bottom was taken";
  // The plate's corners shadow nothing of the caster.
  for (const Vec3& corner : {Vec3{2, 0, 2}, Vec3{-2, -0.2, 2}})
    EXPECT_EQ(gaps[vertex_at(caster, corner)], std::numeric_limits<double>::infinity());
}

TEST(SelfShadowGaps, TakeTheNearestRayOfTheLightsRim) {
  const TriangleMesh caster = cube_over_plate();
  // Off to the side, so that the centre's rays fall obliquely.
  const Vec3 light{-3.5, 10, 0};
  const Vec3 bottom{0.5, 1, 0.5};
  const std::vector<double> gaps = self_shadow_gaps(caster, {{light, 1e-12}, {light, 0.5}});
  const size_t v = vertex_at(caster, bottom);
  const double centre_drop = least_drop(caster, v, light);
  EXPECT_NEAR(gaps[2 * v], centre_drop, kFloatRay);
  // A rim ray from the light's side nearer the cube falls more steeply, so reaches the
  // plate sooner (of four rim points a quarter turn apart, one is at least 0.35 m nearer
  // across); no ray reaches it sooner than straight down, 1 m.
  EXPECT_LT(gaps[2 * v + 1], centre_drop - 1e-4);
  EXPECT_GE(gaps[2 * v + 1], 1.0);
}

// Two faces of one caster: a triangle facing down at y = 1 over the light's side, and a
// small one facing up at y = 0 at `receiver` (x, z). No ray from the light through the
// upper one's corners or centroid meets the lower one: only the lower one's own rays to
// the light find the upper one over it.
TriangleMesh overhang_over(double x, double z) {
  TriangleMesh mesh;
  mesh.positions = {{-1, 1, -1},
                    {0, 1, 1},
                    {1, 1, -1},  // normal -y
                    {x - 0.005, 0, z - 0.005},
                    {x, 0, z + 0.005},
                    {x + 0.005, 0, z - 0.005}};
  mesh.triangles = {{0, 2, 1}, {3, 4, 5}};
  return mesh;
}

TEST(SelfShadowGaps, AReceiverInPenumbraBoundsItsOccluder) {
  const LodLight light{{0, 10, 0}, 2};
  // Under the upper face's edge z = -1: the ray to the light's centre crosses y = 1 at
  // z = -0.9, inside the face, and every rim point is 2 m off the axis, so at least one
  // rim ray crosses y = 1 beyond the edge (0.2 m across it, 0.14 m in z at worst).
  const std::vector<double> gaps = self_shadow_gaps(overhang_over(0, -1), {light});
  // The upper corners are 1 m above it: a blocked ray climbs 1 m in at most
  // sqrt(10^2 + 3^2) / 10 of its length.
  for (std::uint32_t v : {0u, 1u, 2u}) {
    EXPECT_GE(gaps[v], 1.0) << v;
    EXPECT_LE(gaps[v], std::sqrt(109.0) / 10) << v;
  }
  for (std::uint32_t v : {3u, 4u, 5u})
    EXPECT_EQ(gaps[v], std::numeric_limits<double>::infinity()) << "nothing below it, " << v;
  // Deep under the upper face (every ray blocked: umbra) and out beyond its shadow (none
  // blocked), the lower face's light does not change as the upper face moves a little.
  for (const auto& [x, z] : {std::pair{0.0, 0.0}, std::pair{0.0, -3.0}}) {
    const std::vector<double> apart = self_shadow_gaps(overhang_over(x, z), {light});
    for (std::uint32_t v : {0u, 1u, 2u})
      EXPECT_EQ(apart[v], std::numeric_limits<double>::infinity()) << z << " " << v;
  }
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
