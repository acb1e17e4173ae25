// Silhouette loops (thesis 3.2.1, 4.4): closed, lit faces on the left, every contour edge
// once, the same on every run, and convexity as seen from the light.
#include <gtest/gtest.h>

#include <map>
#include <numbers>
#include <set>

#include "formats/adjacency.h"
#include "formats/mesh_import.h"
#include "meshprep/detail/facing.h"
#include "meshprep/silhouette.h"
#include "tests/fixtures/mesh_fixtures.h"

namespace wedge::meshprep {
namespace {

using testing::Vec3;

// Checks every structural promise of find_silhouette against the facing it reports.
void expect_valid_loops(const TriangleMesh& mesh, const Adjacency& adjacency, const Silhouette& s) {
  std::set<std::uint32_t> contour;
  for (std::uint32_t e = 0; e < adjacency.edges.size(); ++e)
    if (s.front[adjacency.edges[e].f0] != s.front[adjacency.edges[e].f1]) contour.insert(e);
  std::multiset<std::uint32_t> used;
  for (const SilhouetteLoop& loop : s.loops) {
    ASSERT_GE(loop.edges.size(), 3u);
    ASSERT_EQ(loop.edges.size(), loop.vertices.size());
    for (size_t i = 0; i < loop.edges.size(); ++i) {
      used.insert(loop.edges[i]);
      const EdgeRecord& edge = adjacency.edges[loop.edges[i]];
      const std::uint32_t from = loop.vertices[i],
                          to = loop.vertices[(i + 1) % loop.vertices.size()];
      ASSERT_EQ(std::min(from, to), edge.v0);  // consecutive vertices are this edge's ends
      ASSERT_EQ(std::max(from, to), edge.v1);
      // The lit face runs the edge from -> to: the lit region is on the loop's left.
      const std::uint32_t lit = s.front[edge.f0] ? edge.f0 : edge.f1;
      const auto& t = mesh.triangles[lit];
      const int k = edge_corner(adjacency, lit, loop.edges[i]);
      EXPECT_EQ(t[k], from);
      EXPECT_EQ(t[(k + 1) % 3], to);
    }
  }
  EXPECT_EQ(used.size(), contour.size());
  EXPECT_EQ(std::set<std::uint32_t>(used.begin(), used.end()), contour);
}

TEST(Facing, AgreesWithTheFaceNormalAndCountsGrazingAsBack) {
  const TriangleMesh box = testing::box_mesh({0, 0, 0}, {1, 1, 1});
  const auto front = front_facing_faces(box, {0.5, 0.5, 5});  // above the +z face
  int lit = 0;
  for (size_t f = 0; f < box.triangles.size(); ++f) {
    const auto& t = box.triangles[f];
    const Vec3 n = testing::cross3(testing::sub(box.positions[t[1]], box.positions[t[0]]),
                                   testing::sub(box.positions[t[2]], box.positions[t[0]]));
    EXPECT_EQ(front[f] != 0, n[2] > 0);
    lit += front[f];
  }
  EXPECT_EQ(lit, 2);
  // In the plane of the top face: the top counts as unlit; only the +x side is lit.
  const auto grazing = front_facing_faces(box, {5, 0.5, 1});
  EXPECT_EQ(std::count(grazing.begin(), grazing.end(), 1), 2);
  EXPECT_EQ(orientation_sign({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}), 1);
}

TEST(Silhouette, BoxSeenFromACornerIsOneConvexHexagon) {
  const TriangleMesh box = testing::box_mesh({-1, -1, -1}, {1, 1, 1});
  const Adjacency adjacency = build_adjacency(box, "box");
  const Silhouette s = find_silhouette(box, adjacency, {5, 6, 7});
  ASSERT_EQ(s.loops.size(), 1u);
  EXPECT_EQ(s.loops[0].edges.size(), 6u);
  EXPECT_TRUE(s.loops[0].convex);
  expect_valid_loops(box, adjacency, s);
}

TEST(Silhouette, LPrismFromAboveIsOneNonConvexLoop) {
  const TriangleMesh prism = load_triangle_mesh(WEDGE_DATA_DIR "/meshes/l_prism.off");
  const Adjacency adjacency = build_adjacency(prism, "l_prism");
  const Silhouette s = find_silhouette(prism, adjacency, {0.1, 0.2, 5});
  ASSERT_EQ(s.loops.size(), 1u);
  EXPECT_FALSE(s.loops[0].convex);  // the L's reflex corner
  expect_valid_loops(prism, adjacency, s);
}

TEST(Silhouette, TorusOnItsAxisHasTwoConvexCircles) {
  const TriangleMesh torus = testing::torus_mesh(2, 0.5, 32, 16);
  const Adjacency adjacency = build_adjacency(torus, "torus");
  const Silhouette s = find_silhouette(torus, adjacency, {0, 0, 6});
  ASSERT_EQ(s.loops.size(), 2u);
  EXPECT_TRUE(s.loops[0].convex);
  EXPECT_TRUE(s.loops[1].convex);
  expect_valid_loops(torus, adjacency, s);
}

TEST(Silhouette, StaysValidForManyLightsIncludingGrazingOnes) {
  const TriangleMesh torus = testing::torus_mesh(2, 0.5, 16, 8);
  const Adjacency adjacency = build_adjacency(torus, "torus");
  for (const Vec3& light : std::vector<Vec3>{
           {5, 0, 0}, {5, 0, 0.5}, {2, 0, 3}, {0.3, 0.2, 0.1}, {3, 3, 0}, {2.5, 0, 0}}) {
    SCOPED_TRACE(light[0]);
    expect_valid_loops(torus, adjacency, find_silhouette(torus, adjacency, light));
  }
  const TriangleMesh box = testing::box_mesh({-1, -1, -1}, {1, 1, 1});
  const Adjacency box_adjacency = build_adjacency(box, "box");
  for (const Vec3& light : std::vector<Vec3>{{3, 1, 1}, {1, 1, 1}, {3, 0, 1}, {1, 3, -1}}) {
    const Silhouette s = find_silhouette(box, box_adjacency, light);
    expect_valid_loops(box, box_adjacency, s);
  }
}

// A vertex whose fan alternates lit and unlit faces four times: a monkey saddle of six
// ring points, closed by a cone below. Some light then puts four contour edges on the
// centre, and the documented rule must still give valid, touching, repeatable loops.
TEST(Silhouette, ResolvesFourContourEdgesAtAVertexTheSameWayEveryRun) {
  TriangleMesh saddle;
  saddle.positions.push_back({0, 0, 0});
  for (int i = 0; i < 6; ++i) {
    const double a = std::numbers::pi * i / 3;
    saddle.positions.push_back({std::cos(a), std::sin(a), i % 2 ? -0.8 : 0.8});
  }
  saddle.positions.push_back({0, 0, -4});
  for (std::uint32_t i = 0; i < 6; ++i) {
    saddle.triangles.push_back({0, 1 + i, 1 + (i + 1) % 6});
    saddle.triangles.push_back({7, 1 + (i + 1) % 6, 1 + i});
  }
  const Adjacency adjacency = build_adjacency(saddle, "saddle");
  bool found = false;
  for (int step = 0; step < 72 && !found; ++step) {
    const double a = 2 * std::numbers::pi * step / 72;
    const Vec3 light = {10 * std::cos(a), 10 * std::sin(a), 0.5};
    const Silhouette s = find_silhouette(saddle, adjacency, light);
    int at_centre = 0;
    for (const auto& loop : s.loops)
      at_centre += int(std::count(loop.vertices.begin(), loop.vertices.end(), 0u));
    if (at_centre < 2) continue;  // the centre is passed twice: four contour edges
    found = true;
    expect_valid_loops(saddle, adjacency, s);
    const Silhouette again = find_silhouette(saddle, adjacency, light);
    ASSERT_EQ(again.loops.size(), s.loops.size());
    for (size_t i = 0; i < s.loops.size(); ++i) EXPECT_EQ(again.loops[i].edges, s.loops[i].edges);
  }
  EXPECT_TRUE(found) << "no light put four contour edges on the saddle's centre";
}

TEST(LoopConvexity, RejectsStarsAndAcceptsSquares) {
  const Vec3 light = {0, 0, 0};
  std::vector<Vec3> square = {{-1, -1, 5}, {1, -1, 5}, {1, 1, 5}, {-1, 1, 5}};
  EXPECT_TRUE(loop_is_convex(square, light));
  std::reverse(square.begin(), square.end());
  EXPECT_TRUE(loop_is_convex(square, light));
  std::vector<Vec3> star;  // a pentagram: every turn the same way, but it winds twice
  for (int i = 0; i < 5; ++i) {
    const double a = 4 * std::numbers::pi * i / 5;
    star.push_back({std::cos(a), std::sin(a), 3});
  }
  EXPECT_FALSE(loop_is_convex(star, light));
  // The same square seen edge-on from a light in its plane is not a polygon at all.
  EXPECT_FALSE(loop_is_convex({{-1, -1, 5}, {1, -1, 5}, {1, 1, 5}, {-1, 1, 5}}, {0, 0, 5}));
}

}  // namespace
}  // namespace wedge::meshprep
