// Orientation by enclosed volume and nesting (meshprep/detail/solid_orientation.h), the test
// that holds for self-intersecting CAD parts where CGAL's does_bound_a_volume assumes
// none: nested shells, crossing parts, inside-out parts, and flat slabs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "meshprep/caster.h"
#include "meshprep/detail/box_tree.h"
#include "meshprep/detail/solid_orientation.h"
#include "meshprep/repair.h"
#include "tests/fixtures/mesh_fixtures.h"

namespace wedge::meshprep {
namespace {

// `a` and `b` in one mesh, as separate components.
TriangleMesh joined(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh mesh = a;
  const auto base = static_cast<std::uint32_t>(a.positions.size());
  mesh.positions.insert(mesh.positions.end(), b.positions.begin(), b.positions.end());
  for (auto t : b.triangles) mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return mesh;
}

TriangleMesh reversed(TriangleMesh mesh) {
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  return mesh;
}

std::vector<std::uint32_t> all_faces(const TriangleMesh& mesh) {
  std::vector<std::uint32_t> faces(mesh.triangles.size());
  for (std::uint32_t f = 0; f < faces.size(); ++f) faces[f] = f;
  return faces;
}

TEST(SolidOrientation, WindingNumberIsOneInsideZeroOutsideAndSignedByOrientation) {
  const TriangleMesh box = testing::box_mesh({0, 0, 0}, {2, 1, 1});
  EXPECT_NEAR(winding_number(box, all_faces(box), {1, 0.5, 0.5}), 1, 1e-12);
  EXPECT_NEAR(winding_number(box, all_faces(box), {3, 0.5, 0.5}), 0, 1e-12);
  const TriangleMesh inside_out = reversed(box);
  EXPECT_NEAR(winding_number(inside_out, all_faces(inside_out), {1, 0.5, 0.5}), -1, 1e-12);
}

TEST(SolidOrientation, ACavityMustFaceInwardAndAShellOutward) {
  const TriangleMesh outer = testing::box_mesh({0, 0, 0}, {4, 4, 4});
  const TriangleMesh inner = testing::box_mesh({1, 1, 1}, {3, 3, 3});
  // A hollow box: the inner shell faces into the cavity.
  const SolidOrientation hollow = analyze_orientation(joined(outer, reversed(inner)));
  ASSERT_EQ(hollow.components.size(), 2u);
  EXPECT_EQ(hollow.components[1].nesting, 1u);
  EXPECT_TRUE(hollow.outward());
  EXPECT_NEAR(hollow.volume, 64 - 8, 1e-9);
  // The same with the cavity facing outward is wrong, and orient_outward turns it.
  TriangleMesh wrong = joined(outer, inner);
  EXPECT_FALSE(analyze_orientation(wrong).outward());
  EXPECT_EQ(orient_outward(wrong), 12u);
  EXPECT_TRUE(analyze_orientation(wrong).outward());
  EXPECT_LT(analyze_orientation(wrong).components[1].signed_volume, 0);
}

TEST(SolidOrientation, CrossingPartsAreEachOutwardNotACavity) {
  // Two boxes that cross: a self-intersecting mesh of two parts. Some points of the
  // second lie inside the first, but not all of them: it is a part of its own, not a
  // cavity, so it must enclose positive volume.
  // A box across a torus's tube: its box lies inside the torus's box, half of it in the
  // tube, half in the hole.
  const TriangleMesh ring = testing::torus_mesh(2, 0.5, 48, 24);
  const TriangleMesh crossing = testing::box_mesh({1.2, -0.2, -0.2}, {1.8, 0.2, 0.2});
  ASSERT_GT(analyze_orientation(ring).components[0].signed_volume, 0);
  TriangleMesh mesh = joined(ring, reversed(crossing));  // the part exported inside out
  EXPECT_FALSE(analyze_orientation(mesh).outward());
  EXPECT_EQ(orient_outward(mesh), 12u);
  const SolidOrientation fixed = analyze_orientation(mesh);
  EXPECT_TRUE(fixed.outward());
  EXPECT_EQ(fixed.components[1].nesting, 0u);
  EXPECT_GT(fixed.components[1].signed_volume, 0);
  // A part wholly inside another (every point inside) is a cavity by this rule, which is
  // what does_bound_a_volume decides too.
  const TriangleMesh plate = testing::box_mesh({0, 0, 0}, {4, 4, 1});
  const TriangleMesh bolt = testing::box_mesh({1.5, 1.5, 0.2}, {2.5, 2.5, 0.8});
  EXPECT_EQ(analyze_orientation(joined(plate, bolt)).components[1].nesting, 1u);
}

TEST(SolidOrientation, AFlatSlabHasNoOutsideAndIsNotTurned) {
  // A square sheet closed into a zero-thickness slab: both sides, opposite windings.
  TriangleMesh slab;
  slab.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  slab.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 2, 1}, {0, 3, 2}};
  const SolidOrientation orientation = analyze_orientation(slab);
  ASSERT_EQ(orientation.components.size(), 1u);
  EXPECT_TRUE(orientation.components[0].flat);
  EXPECT_TRUE(orientation.outward());
  EXPECT_EQ(orientation.volume, 0);
  EXPECT_NEAR(orientation.area, 2, 1e-12);
  EXPECT_EQ(orient_outward(slab), 0u);
  // A thin but real box is not flat.
  EXPECT_FALSE(analyze_orientation(testing::box_mesh({0, 0, 0}, {1, 1, 1e-3})).components[0].flat);
}

TEST(SolidOrientation, ASliverThinnerThanFloatsResolveIsFlat) {
  // A 1 cm tetrahedron 1 m from the origin, 6e-8 m high (mean thickness 3e-8, twice the
  // 1e-6 share of its size): storing it as float moves each vertex by up to 6e-8, which
  // can turn its volume's sign, so it must count as flat.
  TriangleMesh sliver;
  sliver.positions = {{1, 1, 1}, {1.01, 1, 1}, {1, 1.01, 1}, {1.003, 1.003, 1 + 6e-8}};
  sliver.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  EXPECT_TRUE(analyze_orientation(sliver).components[0].flat);
  // Fifty times higher it is a solid, well above what floats at 1 m resolve.
  sliver.positions[3][2] = 1 + 3e-6;
  EXPECT_FALSE(analyze_orientation(sliver).components[0].flat);
}

// Many small cubes inside one finely tessellated sphere: each is nested, and every cube's
// nine samples cost one pass over the sphere's triangles.
TriangleMesh cubes_in_a_sphere(int cubes, int sphere_rings) {
  TriangleMesh mesh = testing::sphere_mesh({0, 0, 0}, 10, sphere_rings, 2 * sphere_rings);
  for (int i = 0; i < cubes; ++i) {
    const double x = -4 + 8.0 * (i % 20) / 19, y = -4 + 8.0 * (i / 20 % 20) / 19;
    mesh = joined(mesh, reversed(testing::box_mesh({x, y, 0}, {x + 0.1, y + 0.1, 0.1})));
  }
  return mesh;
}

TEST(SolidOrientation, NestingStopsAtItsBudgetAndThenOrientsEachPartAlone) {
  // Within budget: 20 cubes as cavities of the sphere (inward, as built), all outward.
  const SolidOrientation within = analyze_orientation(cubes_in_a_sphere(20, 60));
  EXPECT_TRUE(within.nesting_tested);
  EXPECT_TRUE(within.outward());
  for (size_t c = 1; c < within.components.size(); ++c) EXPECT_EQ(within.components[c].nesting, 1u);
  // 400 cubes x 9 samples x 7200 sphere triangles = 26M visits, past the 2^24 floor
  // (and 64 per triangle of the 12000): no nesting, so the inward cubes are not outward.
  const SolidOrientation past = analyze_orientation(cubes_in_a_sphere(400, 60));
  EXPECT_FALSE(past.nesting_tested);
  for (const SolidComponent& component : past.components) EXPECT_EQ(component.nesting, 0u);
  EXPECT_FALSE(past.outward());
  const ClosureCheck check = check_closure(cubes_in_a_sphere(400, 60), false);
  EXPECT_FALSE(check.nesting_tested);
}

TEST(BoxTree, FindsExactlyTheBoxesThatContainAQuery) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto random_box = [&](double size) {
    Aabb box;
    const std::array<double, 3> corner{unit(random), unit(random), unit(random)};
    box.add(corner);
    box.add(std::array<double, 3>{corner[0] + size * unit(random), corner[1] + size * unit(random),
                                  corner[2] + size * unit(random)});
    return box;
  };
  std::vector<Aabb> boxes;
  for (int i = 0; i < 500; ++i) boxes.push_back(random_box(i % 5 == 0 ? 1.0 : 0.1));
  boxes.push_back(boxes[3]);  // an equal box contains its twin
  const BoxTree tree(boxes);
  for (int q = 0; q < 300; ++q) {
    const Aabb query = q < 50 ? boxes[static_cast<size_t>(q)] : random_box(0.05);
    std::vector<std::uint32_t> expected;
    for (std::uint32_t i = 0; i < boxes.size(); ++i)
      if (boxes[i].contains(query)) expected.push_back(i);
    EXPECT_EQ(tree.containing(query), expected) << "query " << q;
  }
  EXPECT_TRUE(BoxTree({}).containing(boxes[0]).empty());
}

TEST(SolidOrientation, ClosureCheckAndRepairUseTheVolumeRule) {
  const TriangleMesh outer = testing::box_mesh({0, 0, 0}, {4, 4, 4});
  const TriangleMesh inner = testing::box_mesh({1, 1, 1}, {3, 3, 3});
  const ClosureCheck wrong = check_closure(joined(outer, inner), false);
  EXPECT_TRUE(wrong.closed);
  EXPECT_FALSE(wrong.bounds_volume);
  const RepairResult repaired = repair_mesh(joined(outer, inner));
  EXPECT_EQ(repaired.report.faces_flipped_outward, 12u);
  const ClosureCheck right = check_closure(repaired.mesh, false);
  EXPECT_TRUE(right.bounds_volume);
  EXPECT_EQ(right.components, 2u);
  EXPECT_NEAR(right.volume, 56, 1e-9);
}

// The receiver rule: an open ground plane closes into a slab of no thickness; an open
// crate (one face missing) is capped by a sixth of its area and is a solid.
TEST(ReceiverRule, FlagsSheetsClosedIntoSlabsAndNotOpenSolids) {
  EXPECT_TRUE(looks_like_receiver(0.6, 1.0, 10));    // mostly cap
  EXPECT_TRUE(looks_like_receiver(0.0, 0.009, 10));  // thinner than 1/1000 of the diagonal
  EXPECT_FALSE(looks_like_receiver(0.5, 0.5, 10));   // half cap: a tube's two ends
  EXPECT_FALSE(looks_like_receiver(0.0, 0.011, 10));

  TriangleMesh ground;
  ground.positions = {{-5, 0, -5}, {5, 0, -5}, {5, 0, 5}, {-5, 0, 5}};
  ground.triangles = {{0, 2, 1}, {0, 3, 2}};
  CasterReport plane;
  prepare_caster("ground", ground, {}, plane);
  ASSERT_EQ(plane.warnings.size(), 1u);
  EXPECT_NE(plane.warnings[0].find("mesh 'ground' looks like a receiver"), std::string::npos)
      << plane.warnings[0];
  EXPECT_NEAR(plane.capped_share, 0.5, 1e-12);
  EXPECT_EQ(plane.mean_thickness, 0);

  TriangleMesh crate = testing::box_mesh({0, 0, 0}, {1, 1, 1});
  crate.triangles.resize(10);
  CasterReport open_crate;
  prepare_caster("crate", crate, {}, open_crate);
  EXPECT_TRUE(open_crate.warnings.empty());
  EXPECT_NEAR(open_crate.capped_share, 1.0 / 6, 1e-12);
  EXPECT_NEAR(open_crate.mean_thickness, 0.5, 1e-12);  // 3 V / A = 3 / 6
}

// A prism 10 m tall over the L of (0,0) (10,0) (10,4) (4,4) (4,10) (0,10), outward.
TriangleMesh l_prism() {
  const double xy[6][2] = {{0, 0}, {10, 0}, {10, 4}, {4, 4}, {4, 10}, {0, 10}};
  TriangleMesh prism;
  for (double z : {0.0, 10.0})
    for (const auto& p : xy) prism.positions.push_back({p[0], p[1], z});
  for (std::uint32_t i = 2; i < 6; ++i) {
    prism.triangles.push_back({0, i, i - 1});      // the floor, facing down
    prism.triangles.push_back({6, i + 5, i + 6});  // the roof, facing up
  }
  for (std::uint32_t i = 0; i < 6; ++i) {
    const std::uint32_t j = (i + 1) % 6;
    prism.triangles.push_back({i, j, j + 6});
    prism.triangles.push_back({i, j + 6, i + 6});
  }
  return prism;
}

// A bar 0.6 m wide and 1 m high along the diagonal from (1, 7) to (7, 1) at z = 5: across
// the L's inner corner (4, 4), so its middle passes out through the notch.
TriangleMesh corner_bar() {
  const double half = std::sqrt(72.0) / 2;
  TriangleMesh bar = testing::box_mesh({-half, -0.3, -0.5}, {half, 0.3, 0.5});
  const double c = std::sqrt(0.5);
  for (auto& p : bar.positions) p = {4 + c * (p[0] + p[1]), 4 + c * (p[1] - p[0]), 5 + p[2]};
  return bar;
}

// Shells sealed inside another cast nothing the outer one does not: a part inside the box
// and the wall of a cavity go, before any table is made; the caster is then the box alone,
// with the box's own tables. A shell that pokes out of the box stays, even when every
// face centroid (the nesting test's sample points) lies inside.
TEST(EnclosedShells, ASealedPartAndACavityWallAreDroppedAndAPokingPartIsKept) {
  const TriangleMesh box = testing::box_mesh({0, 0, 0}, {10, 10, 10});
  const TriangleMesh sealed = joined(joined(box, testing::box_mesh({2, 2, 2}, {4, 4, 4})),
                                     reversed(testing::box_mesh({6, 6, 6}, {8, 8, 8})));
  size_t shells = 0;
  const std::vector<std::uint32_t> faces =
      enclosed_shell_faces(sealed, analyze_orientation(sealed), shells);
  EXPECT_EQ(shells, 2u);
  std::vector<std::uint32_t> expected(24);
  for (std::uint32_t f = 0; f < 24; ++f) expected[f] = 12 + f;
  EXPECT_EQ(faces, expected);

  CasterReport report;
  const AssetMesh built = prepare_caster("sealed", sealed, {}, report);
  EXPECT_EQ(report.enclosed_shells, 2u);
  EXPECT_EQ(report.enclosed_triangles, 24u);
  EXPECT_EQ(built.triangles.size(), 12u);
  EXPECT_EQ(built.positions.size(), 8u);
  EXPECT_EQ(report.check.components, 1u);
  CasterReport alone_report;
  const AssetMesh alone = prepare_caster("sealed", box, {}, alone_report);
  EXPECT_EQ(built.edges, alone.edges);
  EXPECT_EQ(built.shadow, alone.shadow);
  EXPECT_EQ(alone_report.enclosed_shells, 0u);

  // In a concave shell, a part whose box and face centroids are all inside can still pass
  // out through the notch: the crossing test keeps it.
  const TriangleMesh poking = joined(l_prism(), corner_bar());
  const SolidOrientation sampled = analyze_orientation(poking);
  ASSERT_EQ(sampled.components.size(), 2u);
  EXPECT_EQ(sampled.components[1].nesting, 1u) << "the crossing test is what keeps it";
  EXPECT_EQ(enclosed_shell_faces(poking, sampled, shells).size(), 0u);
  EXPECT_EQ(shells, 0u);
  const TriangleMesh in_the_arm = joined(l_prism(), testing::box_mesh({6, 1, 1}, {9, 3, 3}));
  EXPECT_EQ(enclosed_shell_faces(in_the_arm, analyze_orientation(in_the_arm), shells).size(), 12u);
  EXPECT_EQ(shells, 1u);
  // Side by side, nothing is enclosed.
  const TriangleMesh apart = joined(box, testing::box_mesh({20, 0, 0}, {22, 2, 2}));
  EXPECT_TRUE(enclosed_shell_faces(apart, analyze_orientation(apart), shells).empty());
}

}  // namespace
}  // namespace wedge::meshprep
