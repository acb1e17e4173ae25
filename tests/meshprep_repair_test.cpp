// Repair with CGAL's Polygon Mesh Processing: each defect a model export can have is
// planted in a known closed mesh; the repair must report it by count and give back a
// closed, outward mesh that the independent O(n) adjacency accepts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/errors.h"
#include "formats/adjacency.h"
#include "meshprep/detail/linear_repair.h"
#include "meshprep/detail/planar_hole.h"
#include "meshprep/detail/sheet_slab.h"
#include "meshprep/detail/sliver_zip.h"
#include "meshprep/detail/surface_check.h"
#include "meshprep/repair.h"
#include "tests/fixtures/mesh_fixtures.h"

namespace wedge::meshprep {
namespace {

double signed_volume(const TriangleMesh& mesh) {
  double volume = 0;
  for (const auto& t : mesh.triangles)
    volume += testing::dot3(mesh.positions[t[0]],
                            testing::cross3(mesh.positions[t[1]], mesh.positions[t[2]])) /
              6;
  return volume;
}

void expect_sound(const TriangleMesh& mesh, double volume) {
  const ClosureCheck check = check_closure(mesh, true);
  EXPECT_TRUE(check.polygon_mesh);
  EXPECT_TRUE(check.closed);
  EXPECT_EQ(check.boundary_edges, 0u);
  EXPECT_TRUE(check.bounds_volume);
  EXPECT_EQ(check.self_intersections, 0u);
  EXPECT_NO_THROW(build_adjacency(mesh, "repaired"));
  EXPECT_NEAR(signed_volume(mesh), volume, 1e-9);
}

TEST(Repair, LeavesASoundMeshAlone) {
  const TriangleMesh sphere = testing::sphere_mesh({0, 0, 0}, 1, 8, 12);
  const RepairResult result = repair_mesh(sphere);
  EXPECT_FALSE(result.report.changed());
  EXPECT_EQ(result.mesh.triangles.size(), sphere.triangles.size());
  expect_sound(result.mesh, signed_volume(sphere));
}

TEST(Repair, FillsAHoleWithTheConstrainedDelaunayTriangulation) {
  TriangleMesh box = testing::box_mesh({0, 0, 0}, {2, 1, 1});
  box.triangles.erase(box.triangles.begin(), box.triangles.begin() + 2);  // the -z face
  const RepairResult result = repair_mesh(box);
  EXPECT_EQ(result.report.holes_filled, 1u);
  EXPECT_EQ(result.report.hole_triangles_added, 2u);
  EXPECT_EQ(result.report.holes_unfilled, 0u);
  expect_sound(result.mesh, 2.0);
}

TEST(Repair, FillsLongHolesWithoutTheCubicSearch) {
  // An open cylinder: two planar holes of 300 border edges each, past the cubic limit.
  TriangleMesh tube;
  const int n = 300;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    tube.positions.push_back({std::cos(a), std::sin(a), 0});
    tube.positions.push_back({std::cos(a), std::sin(a), 1});
  }
  for (std::uint32_t i = 0; i < std::uint32_t(n); ++i) {
    const std::uint32_t j = (i + 1) % n;
    tube.triangles.push_back({2 * i, 2 * j, 2 * j + 1});
    tube.triangles.push_back({2 * i, 2 * j + 1, 2 * i + 1});
  }
  const RepairResult result = repair_mesh(tube);
  EXPECT_EQ(result.report.holes_filled, 2u);
  EXPECT_EQ(result.report.hole_triangles_added, 2u * (n - 2));
  const double volume = 0.5 * n * std::sin(2 * std::numbers::pi / n);  // the prism's volume
  expect_sound(result.mesh, volume);
}

// Twice the signed area of triangle (a, b, c) about `axis`.
double twice_area_about(const std::array<double, 3>& a, const std::array<double, 3>& b,
                        const std::array<double, 3>& c, const std::array<double, 3>& axis) {
  const std::array<double, 3> u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const std::array<double, 3> v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  return testing::dot3(testing::cross3(u, v), axis);
}

TEST(PlanarHole, TriangulatesNonConvexBordersFacingAnyWayInTheirOwnOrder) {
  // An L-shaped border (area 3) in the plane y = 1, its normal +y as wound, -y reversed:
  // CGAL's average normal, which flips each fan normal into +x, cancels on such holes.
  std::vector<std::array<double, 3>> ring = {{0, 1, 0}, {0, 1, 2}, {1, 1, 2},
                                             {1, 1, 1}, {2, 1, 1}, {2, 1, 0}};
  for (const double normal_y : {1.0, -1.0}) {
    const auto triangles = triangulate_planar_hole(ring);
    ASSERT_EQ(triangles.size(), ring.size() - 2);
    double area = 0;
    for (const auto& t : triangles) {
      const double twice = twice_area_about(ring[t[0]], ring[t[1]], ring[t[2]], {0, normal_y, 0});
      EXPECT_GT(twice, 0) << "a face turned against the border";
      area += twice / 2;
    }
    // Positive faces summing to the polygon's area cover it once: none lies outside it.
    EXPECT_NEAR(area, 3.0, 1e-12);
    EXPECT_EQ(triangulate_planar_hole(ring), triangles) << "not a function of the input";
    std::reverse(ring.begin(), ring.end());
  }
}

TEST(PlanarHole, RefusesBordersFarFromPlanarOrCrossingThemselves) {
  // A bow tie crosses itself on its plane.
  EXPECT_TRUE(triangulate_planar_hole({{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}}).empty());
  // A saddle whose corners lie 1 above and below the plane of a 1-wide square.
  EXPECT_TRUE(triangulate_planar_hole({{0, 0, 0}, {1, 0, 1}, {1, 1, 0}, {0, 1, 1}}).empty());
  // Too few points, and all points on one line.
  EXPECT_TRUE(triangulate_planar_hole({{0, 0, 0}, {1, 0, 0}}).empty());
  EXPECT_TRUE(triangulate_planar_hole({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}).empty());
}

TEST(Repair, ClosesARandomSoupIntoFlatSlabsThatNeedNoNesting) {
  // 20000 unconnected triangles: each is a hole of three edges, capped by its own
  // reverse, so every component is a flat slab and none can hold another. Repairing this
  // took minutes at 100k before nesting skipped flat parts and used a box tree (the
  // speed itself is in bench/meshprep_bench.cpp).
  const TriangleMesh soup = testing::random_soup(20000, 3);
  const RepairResult result = repair_mesh(soup);
  EXPECT_EQ(result.report.holes_filled, 20000u);
  EXPECT_EQ(result.report.holes_fanned, 0u);
  const ClosureCheck check = check_closure(result.mesh, false);
  EXPECT_TRUE(check.closed);
  EXPECT_TRUE(check.bounds_volume);
  EXPECT_TRUE(check.nesting_tested);
  EXPECT_EQ(check.components, 20000u);
  EXPECT_EQ(check.flat_components, 20000u);
}

TEST(Repair, TurnsAnInsideOutMeshAndAFlippedFaceOutward) {
  TriangleMesh box = testing::box_mesh({0, 0, 0}, {1, 1, 1});
  for (auto& t : box.triangles) std::swap(t[1], t[2]);
  std::swap(box.triangles[3][1], box.triangles[3][2]);  // and one face back the right way
  const RepairResult result = repair_mesh(box);
  EXPECT_EQ(result.report.polygons_reoriented, 1u);  // made to agree with its neighbours
  EXPECT_EQ(result.report.faces_flipped_outward, 12u);
  expect_sound(result.mesh, 1.0);
}

TEST(Repair, RemovesDuplicateAndDegenerateFaces) {
  TriangleMesh box = testing::box_mesh({0, 0, 0}, {1, 1, 1});
  box.triangles.push_back(box.triangles[4]);  // duplicate
  box.triangles.push_back(
      {box.triangles[5][0], box.triangles[5][2], box.triangles[5][1]});  // reversed duplicate
  box.triangles.push_back({0, 0, 1});                                    // repeated vertex
  const RepairResult result = repair_mesh(box);
  EXPECT_EQ(result.report.polygons_removed, 3u);
  expect_sound(result.mesh, 1.0);
}

TEST(Repair, StitchesBordersOfUnweldedCopies) {
  // Two halves of a box whose shared seam vertices are separate copies, as exporters
  // write at material seams: the seam must be stitched (or merged) to close the box.
  TriangleMesh box = testing::box_mesh({0, 0, 0}, {1, 1, 1});
  TriangleMesh split = box;
  for (size_t f = 6; f < split.triangles.size(); ++f) {
    for (auto& v : split.triangles[f]) {
      split.positions.push_back(box.positions[v]);
      v = static_cast<std::uint32_t>(split.positions.size() - 1);
    }
  }
  const RepairResult result = repair_mesh(split);
  EXPECT_GT(result.report.points_merged + result.report.border_edges_stitched, 0u);
  expect_sound(result.mesh, 1.0);
}

// Two unit boxes sharing the edge x = y = 1, welded there: that edge has four faces.
TriangleMesh boxes_sharing_an_edge() {
  TriangleMesh pair = testing::box_mesh({0, 0, 0}, {1, 1, 1});
  const TriangleMesh second = testing::box_mesh({1, 1, 0}, {2, 2, 1});
  std::vector<std::uint32_t> remap;
  for (const auto& p : second.positions) {
    const auto it = std::find(pair.positions.begin(), pair.positions.end(), p);
    remap.push_back(static_cast<std::uint32_t>(it - pair.positions.begin()));
    if (it == pair.positions.end()) pair.positions.push_back(p);
  }
  for (const auto& t : second.triangles)
    pair.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
  return pair;
}

TEST(Repair, SplitsANonManifoldEdgeIntoClosedPieces) {
  const TriangleMesh pair = boxes_sharing_an_edge();
  EXPECT_THROW(build_adjacency(pair, "pair"), InputError);
  const RepairResult result = repair_mesh(pair);
  EXPECT_GT(result.report.points_split + result.report.non_manifold_vertices_split, 0u);
  const ClosureCheck check = check_closure(result.mesh, false);
  EXPECT_TRUE(check.closed);
  EXPECT_TRUE(check.bounds_volume);
  EXPECT_NO_THROW(build_adjacency(result.mesh, "repaired"));
  EXPECT_NEAR(signed_volume(result.mesh), 2.0, 1e-9);
}

// A hole search that finds nothing.
const HoleSearch kNoSearch = [](const auto&, const auto&) {
  return std::vector<std::array<std::uint32_t, 3>>{};
};

// An export's usual defects on a torus: every 13th face wound the wrong way and every
// 97th dropped, holes apart from each other. The linear repair turns back exactly the
// faces turned (the minority), fills each hole with the triangle that was there, and
// CGAL's own checks accept the result as a closed, outward, self-intersection-free solid.
TEST(LinearRepair, TurnsStrayFacesAndFillsPlanarHolesAsCgalWould) {
  const TriangleMesh torus = testing::torus_mesh(3, 1, 48, 24);
  TriangleMesh messy;
  messy.positions = torus.positions;
  size_t turned = 0, dropped = 0;
  for (size_t f = 0; f < torus.triangles.size(); ++f) {
    auto t = torus.triangles[f];
    if ((f + 1) % 97 == 0) {
      ++dropped;
      continue;
    }
    if ((f + 1) % 13 == 0) {
      std::swap(t[1], t[2]);
      ++turned;
    }
    messy.triangles.push_back(t);
  }
  const std::optional<RepairResult> result = repair_linear(messy, kNoSearch);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->report.polygons_reoriented, turned);
  EXPECT_EQ(result->report.holes_filled, dropped);
  EXPECT_EQ(result->report.hole_triangles_added, dropped);
  EXPECT_EQ(result->report.faces_flipped_outward, 0u);
  EXPECT_EQ(result->mesh.triangles.size(), torus.triangles.size());
  expect_sound(result->mesh, signed_volume(torus));
  const CgalClosure cgal = check_closure_with_cgal(result->mesh);
  EXPECT_TRUE(cgal.polygon_mesh);
  EXPECT_TRUE(cgal.closed);
  EXPECT_FALSE(cgal.self_intersects);
  EXPECT_TRUE(cgal.bounds_volume);
  // repair_mesh takes this path: the same counts.
  EXPECT_EQ(repair_mesh(messy).report.polygons_reoriented, turned);
}

// What the linear repair leaves to CGAL's, each of which repair_mesh still closes: an
// edge with four faces, a duplicate face and a Moebius strip (no consistent orientation
// exists). A hole whose border is a saddle goes to the search it is given.
TEST(LinearRepair, LeavesToCgalWhatItCannotRepairInLinearTime) {
  EXPECT_FALSE(repair_linear(boxes_sharing_an_edge(), kNoSearch).has_value());

  TriangleMesh duplicate = testing::box_mesh({0, 0, 0}, {1, 1, 1});
  duplicate.triangles.push_back(duplicate.triangles[4]);
  EXPECT_FALSE(repair_linear(duplicate, kNoSearch).has_value());
  expect_sound(repair_mesh(duplicate).mesh, 1.0);

  // A regular tetrahedron without two faces: its border is the saddle that
  // triangulate_planar_hole refuses; CGAL's search closes it again.
  TriangleMesh saddle;
  saddle.positions = {{0, 0, 0}, {1, 0, 1}, {1, 1, 0}, {0, 1, 1}};
  saddle.triangles = {{0, 2, 1}, {0, 3, 2}};
  EXPECT_TRUE(triangulate_planar_hole({saddle.positions[0], saddle.positions[1],
                                       saddle.positions[2], saddle.positions[3]})
                  .empty());
  // Without a search it gets a fan about the tetrahedron's centre: the two pyramids on
  // the lost faces, a quarter of the volume each, are missing.
  const std::optional<RepairResult> fanned = repair_linear(saddle, kNoSearch);
  ASSERT_TRUE(fanned.has_value());
  EXPECT_EQ(fanned->report.holes_fanned, 1u);
  EXPECT_EQ(fanned->report.hole_triangles_added, 4u);
  expect_sound(fanned->mesh, 1.0 / 6);
  const RepairResult closed = repair_mesh(saddle);
  EXPECT_EQ(closed.report.holes_filled, 1u);
  expect_sound(closed.mesh, 1.0 / 3);

  // A band of 12 quads whose ends join with a half twist.
  TriangleMesh moebius;
  constexpr int kQuads = 12;
  for (int i = 0; i < kQuads; ++i) {
    const double u = 2 * std::numbers::pi * i / kQuads;
    for (double w : {-0.3, 0.3})
      moebius.positions.push_back({(2 + w * std::cos(u / 2)) * std::cos(u),
                                   (2 + w * std::cos(u / 2)) * std::sin(u), w * std::sin(u / 2)});
  }
  for (std::uint32_t i = 0; i < kQuads; ++i) {
    const std::uint32_t a = 2 * i, b = 2 * i + 1;
    const bool last = i + 1 == kQuads;
    const std::uint32_t c = last ? 1 : 2 * i + 2, d = last ? 0 : 2 * i + 3;
    moebius.triangles.push_back({a, c, d});
    moebius.triangles.push_back({a, d, b});
  }
  EXPECT_FALSE(repair_linear(moebius, kNoSearch).has_value());
}

// A CAD T-junction: the unit box [1, 2]^3 whose front face meets the top face's edge at
// two extra vertices on that edge, bridged by a chain of two caps whose corners are
// collinear. No flip removes the chain (each flip leaves a cap on the line); zipping
// splits the top face at the two vertices and leaves a closed box of volume 1.
TEST(SliverZip, ZipsAChainOfCapsAlongOneEdge) {
  TriangleMesh mesh;
  mesh.positions = {{1, 1, 1}, {2, 1, 1}, {2, 2, 1}, {1, 2, 1},    {1, 1, 2},
                    {2, 1, 2}, {2, 2, 2}, {1, 2, 2}, {1.25, 2, 1}, {1.75, 2, 1}};
  mesh.triangles = {{0, 2, 1}, {0, 3, 8}, {0, 8, 9}, {0, 9, 2},  // front, to the edge's vertices
                    {3, 2, 9}, {3, 9, 8},                        // the caps
                    {3, 7, 6}, {3, 6, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5},
                    {0, 5, 4}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
  ASSERT_EQ(zero_area_face_count(mesh), 2u);
  ASSERT_EQ(check_surface(mesh).boundary_edges, 0u);
  EXPECT_EQ(zip_collinear_slivers(mesh), 2u);
  EXPECT_EQ(mesh.triangles.size(), 16u);
  EXPECT_EQ(mesh.positions.size(), 10u);
  EXPECT_EQ(zero_area_face_count(mesh), 0u);
  expect_sound(mesh, 1.0);
  // remove_zero_area_faces reaches the same end, CGAL's flips first.
  TriangleMesh again = mesh;
  EXPECT_EQ(remove_zero_area_faces(again), 0u) << "nothing left to remove";
}

// An open sheet thickened into a slab: a 2 m square pane becomes a closed, outward box
// of exactly its area times the thickness (its vertex normals all agree), with no face of
// zero area; a closed part beside it stays one layer, as it was.
TEST(SheetSlab, ThickensOpenPartsAndKeepsClosedOnes) {
  TriangleMesh sheet;
  sheet.positions = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  const TriangleMesh box = testing::box_mesh({5, 0, 0}, {6, 1, 1});
  for (const auto& t : box.triangles) sheet.triangles.push_back({t[0] + 4, t[1] + 4, t[2] + 4});
  sheet.positions.insert(sheet.positions.end(), box.positions.begin(), box.positions.end());
  const double thickness = sheet_slab_thickness(sheet);
  EXPECT_DOUBLE_EQ(thickness, std::hypot(6.0, 2.0, 1.0) / 2000);
  const TriangleMesh slab = sheet_slab(sheet, thickness);
  EXPECT_EQ(slab.triangles.size(), 2u + 12u + 2u + 4u * 2u);
  EXPECT_EQ(slab.positions.size(), 4u + 8u + 4u);
  expect_sound(slab, 4 * thickness + 1);
  EXPECT_EQ(zero_area_face_count(slab), 0u);
  for (size_t v = 0; v < 4; ++v) {
    EXPECT_DOUBLE_EQ(slab.positions[v][2], thickness / 2);
    EXPECT_DOUBLE_EQ(slab.positions[12 + v][2], -thickness / 2);
  }
  // Far from the origin the floats' step sets the floor: 2^-12 of the largest coordinate.
  TriangleMesh far = sheet;
  for (auto& p : far.positions) p[0] += 4096;
  EXPECT_DOUBLE_EQ(sheet_slab_thickness(far), 4102.0 / 4096);
}

// oriented_sheet turns a soup that repair cannot close into one sheet: a double-sided
// card's two copies become one, faces agree in orientation, and a zero-area face goes.
TEST(SheetSlab, OrientedSheetMergesCopiesAndDropsLines) {
  TriangleMesh card;
  card.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 2, 0}, {0, 0, 0}};
  card.triangles = {{0, 1, 2}, {2, 1, 5}, {1, 3, 2}, {2, 3, 1}, {0, 3, 4}};
  const TriangleMesh sheet = oriented_sheet(card);
  EXPECT_EQ(sheet.triangles.size(), 2u);
  EXPECT_EQ(sheet.positions.size(), 4u);
  EXPECT_EQ(zero_area_face_count(sheet), 0u);
  const TriangleMesh slab = sheet_slab(sheet, sheet_slab_thickness(sheet));
  expect_sound(slab, 1.0 * sheet_slab_thickness(sheet));
}

TEST(ClosureCheck, CountsSelfIntersections) {
  TriangleMesh pair = testing::box_mesh({0, 0, 0}, {1, 1, 1});
  const TriangleMesh second = testing::box_mesh({0.5, 0.5, 0.5}, {1.5, 1.5, 1.5});
  const auto base = static_cast<std::uint32_t>(pair.positions.size());
  pair.positions.insert(pair.positions.end(), second.positions.begin(), second.positions.end());
  for (const auto& t : second.triangles)
    pair.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  const ClosureCheck check = check_closure(pair, true);
  EXPECT_TRUE(check.closed);
  EXPECT_GT(check.self_intersections, 0u);
}

}  // namespace
}  // namespace wedge::meshprep
