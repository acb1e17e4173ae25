// Edge adjacency and the degenerate-quad shadow mesh (thesis 3.3.3, 6.5), checked against
// OpenMesh's half-edge structure and against ray-traced occlusion.
#include <gtest/gtest.h>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <map>
#include <random>

#include "core/errors.h"
#include "formats/adjacency.h"
#include "formats/shadow_mesh.h"
#include "tests/fixtures/mesh_fixtures.h"

namespace wedge::meshprep {
namespace {

using testing::Vec3;

TEST(Adjacency, MatchesOpenMeshHalfedgeStructure) {
  const TriangleMesh torus = testing::torus_mesh(2, 0.6, 24, 12);
  const Adjacency adjacency = build_adjacency(torus, "torus");
  ASSERT_EQ(adjacency.edges.size(), torus.triangles.size() * 3 / 2);

  OpenMesh::TriMesh_ArrayKernelT<> reference;
  for (const auto& p : torus.positions)
    reference.add_vertex({float(p[0]), float(p[1]), float(p[2])});
  for (const auto& t : torus.triangles)
    reference.add_face(reference.vertex_handle(t[0]), reference.vertex_handle(t[1]),
                       reference.vertex_handle(t[2]));
  ASSERT_EQ(reference.n_edges(), adjacency.edges.size());
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<int, int>> faces_of_edge;
  for (const auto edge : reference.edges()) {
    const auto h0 = reference.halfedge_handle(edge, 0), h1 = reference.halfedge_handle(edge, 1);
    auto a = std::uint32_t(reference.from_vertex_handle(h0).idx()),
         b = std::uint32_t(reference.to_vertex_handle(h0).idx());
    int fa = reference.face_handle(h0).idx(), fb = reference.face_handle(h1).idx();
    if (a > b) std::swap(a, b), std::swap(fa, fb);  // fa runs low -> high
    faces_of_edge[{a, b}] = {fa, fb};
  }
  for (std::uint32_t e = 0; e < adjacency.edges.size(); ++e) {
    const EdgeRecord& edge = adjacency.edges[e];
    ASSERT_LT(edge.v0, edge.v1);
    const auto [forward_face, backward_face] = faces_of_edge.at({edge.v0, edge.v1});
    EXPECT_EQ(int(edge.f0_forward ? edge.f0 : edge.f1), forward_face);
    EXPECT_EQ(int(edge.f0_forward ? edge.f1 : edge.f0), backward_face);
    for (std::uint32_t f : {edge.f0, edge.f1}) {
      const auto& fe = adjacency.face_edges[f];
      EXPECT_TRUE(fe[0] == e || fe[1] == e || fe[2] == e);
    }
  }
  // Each face's edge k joins its corners k and k + 1.
  for (size_t f = 0; f < torus.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const EdgeRecord& edge = adjacency.edges[adjacency.face_edges[f][k]];
      const auto a = torus.triangles[f][k], b = torus.triangles[f][(k + 1) % 3];
      EXPECT_EQ(std::min(a, b), edge.v0);
      EXPECT_EQ(std::max(a, b), edge.v1);
    }
  }
}

TEST(Adjacency, IsDeterministicAndInFirstUseOrder) {
  const TriangleMesh sphere = testing::sphere_mesh({0, 0, 0}, 1, 8, 12);
  const Adjacency first = build_adjacency(sphere, "sphere");
  const Adjacency second = build_adjacency(sphere, "sphere");
  EXPECT_EQ(first.edges, second.edges);
  EXPECT_EQ(first.face_edges, second.face_edges);
  EXPECT_EQ(first.face_edges[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
}

TEST(Adjacency, RefusesOpenNonManifoldAndInconsistentMeshes) {
  TriangleMesh open = testing::box_mesh({0, 0, 0}, {1, 1, 1});
  open.triangles.pop_back();
  EXPECT_THROW(
      {
        try {
          build_adjacency(open, "box");
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("has 1 face; the mesh is not closed"),
                    std::string::npos);
          throw;
        }
      },
      InputError);
  const Adjacency with_open = build_adjacency(open, "box", true);
  EXPECT_EQ(std::count_if(with_open.edges.begin(), with_open.edges.end(),
                          [](const EdgeRecord& e) { return e.f1 == kNoFace; }),
            3);

  TriangleMesh flipped = testing::box_mesh({0, 0, 0}, {1, 1, 1});
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_THROW(build_adjacency(flipped, "box"), InputError);

  TriangleMesh fin = testing::box_mesh({0, 0, 0}, {1, 1, 1});
  fin.positions.push_back({0.5, 0.5, 3});
  fin.triangles.push_back({0, 1, 8});  // a third face on edge (0, 1)
  try {
    build_adjacency(fin, "fin");
    FAIL() << "a non-manifold edge was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has 3 faces"), std::string::npos) << e.what();
  }
}

TEST(ShadowMesh, HasFourTimesTheTrianglesAndZeroAreaQuads) {
  const TriangleMesh torus = testing::torus_mesh(2, 0.6, 20, 10);
  const size_t t = torus.triangles.size();
  const ShadowMeshData shadow = build_shadow_mesh(torus, build_adjacency(torus, "torus"));
  EXPECT_EQ(shadow.positions.size(), 3 * t);
  EXPECT_EQ(shadow.face_normals.size(), 3 * t);
  EXPECT_EQ(shadow.indices.size(), 3 * 4 * t);
  for (size_t q = 3 * t; q < shadow.indices.size(); q += 6) {
    // (b0, a0, a1), (b0, a1, b1): a0 and a1 coincide, and so do b0 and b1.
    EXPECT_EQ(shadow.positions[shadow.indices[q + 1]], shadow.positions[shadow.indices[q + 2]]);
    EXPECT_EQ(shadow.positions[shadow.indices[q]], shadow.positions[shadow.indices[q + 5]]);
    EXPECT_NE(shadow.positions[shadow.indices[q]], shadow.positions[shadow.indices[q + 1]]);
  }
  for (size_t f = 0; f < t; ++f) {
    const auto& n = shadow.face_normals[3 * f];
    EXPECT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0, 1e-6);
  }
}

// The extruded shadow mesh of the 6.5 vertex shader must bound exactly the shadow: at a
// point within range, its winding number is an integer equal to the number of times the
// segment from the light enters the caster (one per lit-face crossing).
void expect_extrusion_is_the_shadow(const TriangleMesh& caster, const Vec3& light, double range,
                                    unsigned seed) {
  const ShadowMeshData shadow = build_shadow_mesh(caster, build_adjacency(caster, "caster"));
  const std::vector<Vec3> extruded = extrude_shadow_mesh(shadow, light, range);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> coordinate(-4, 4);
  int shadowed = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Vec3 p = {coordinate(random), coordinate(random), coordinate(random)};
    if (testing::norm3(testing::sub(p, light)) > 0.9 * range) continue;
    int entries = 0;
    for (const auto& t : caster.triangles) {
      if (testing::segment_crossing(light, p, caster.positions[t[0]], caster.positions[t[1]],
                                    caster.positions[t[2]]) == 1)
        ++entries;
    }
    const double winding = testing::winding_number(extruded, shadow.indices, p);
    ASSERT_NEAR(winding, entries, 1e-6) << "at (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
    shadowed += entries > 0;
  }
  EXPECT_GT(shadowed, 10);  // the test looked at shadowed points, not only lit ones
}

TEST(ShadowMesh, ExtrusionBoundsTheShadowOfABox) {
  expect_extrusion_is_the_shadow(testing::box_mesh({-1, -0.5, -1}, {1, 0.5, 0.5}), {0.3, 5, 0.2},
                                 20, 1);
}

TEST(ShadowMesh, ExtrusionBoundsTheShadowOfATorusWithOverlappingLayers) {
  expect_extrusion_is_the_shadow(testing::torus_mesh(1.5, 0.5, 24, 12), {4, 0.5, 1.2}, 20, 2);
}

TEST(ShadowMesh, ExtrusionStaysClosedWhenTheLightGrazesFaces) {
  // The light lies in the planes of the box's top and side faces.
  expect_extrusion_is_the_shadow(testing::box_mesh({-1, -1, -1}, {1, 1, 1}), {3, 1, 1}, 20, 3);
}

}  // namespace
}  // namespace wedge::meshprep
