// The shared mesh fixtures (tests/fixtures/mesh_fixtures.h) against closed forms: every
// other test's expectations rest on these meshes being closed, outward and the size they
// claim, and on the winding number and crossing tests being right.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/fixtures/mesh_fixtures.h"

namespace wedge::testing {
namespace {

// The enclosed volume by the divergence theorem: the sum of signed tetrahedra from the
// origin, positive for outward faces.
double signed_volume(const TriangleMesh& mesh) {
  double volume = 0;
  for (const auto& t : mesh.triangles)
    volume += dot3(mesh.positions[t[0]], cross3(mesh.positions[t[1]], mesh.positions[t[2]])) / 6;
  return volume;
}

double winding(const TriangleMesh& mesh, const Vec3& p) {
  std::vector<std::uint32_t> indices;
  for (const auto& t : mesh.triangles) indices.insert(indices.end(), t.begin(), t.end());
  return winding_number(mesh.positions, indices, p);
}

TEST(MeshFixtures, TheBoxIsClosedOutwardAndItsSize) {
  const TriangleMesh box = box_mesh({-1, 0, 2}, {2, 1, 4});
  EXPECT_EQ(box.triangles.size(), 12u);
  EXPECT_NEAR(signed_volume(box), 3 * 1 * 2, 1e-12);
  EXPECT_NEAR(winding(box, {0.5, 0.5, 3}), 1, 1e-9);
  EXPECT_NEAR(winding(box, {5, 0.5, 3}), 0, 1e-9);
}

TEST(MeshFixtures, TheSphereAndTorusInscribeTheirSmoothShapes) {
  // Vertices on the smooth surface, faces chords inside it: a little less volume.
  const double sphere = 4.0 / 3 * std::numbers::pi * 8;
  const TriangleMesh uv = sphere_mesh({1, 1, 1}, 2, 24, 48);
  EXPECT_LT(signed_volume(uv), sphere);
  EXPECT_GT(signed_volume(uv), 0.97 * sphere);
  EXPECT_NEAR(winding(uv, {1, 1, 1}), 1, 1e-9);
  EXPECT_NEAR(winding(uv, {1, 1, 3.5}), 0, 1e-9);
  const double torus = 2 * std::numbers::pi * std::numbers::pi * 2 * 0.5 * 0.5;
  const TriangleMesh ring = torus_mesh(2, 0.5, 48, 24);
  EXPECT_LT(signed_volume(ring), torus);
  EXPECT_GT(signed_volume(ring), 0.97 * torus);
  EXPECT_NEAR(winding(ring, {2, 0, 0}), 1, 1e-9) << "inside the tube";
  EXPECT_NEAR(winding(ring, {0, 0, 0}), 0, 1e-9) << "in the hole";
}

TEST(MeshFixtures, SegmentTestsTellFrontBackAndMiss) {
  // A triangle in z = 0, counter-clockwise from +z: its normal points to +z.
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  EXPECT_EQ(segment_crossing({0.2, 0.2, 1}, {0.2, 0.2, -1}, a, b, c), 1);
  EXPECT_EQ(segment_crossing({0.2, 0.2, -1}, {0.2, 0.2, 1}, a, b, c), -1);
  EXPECT_EQ(segment_crossing({0.8, 0.8, 1}, {0.8, 0.8, -1}, a, b, c), 0);
  EXPECT_EQ(segment_crossing({0.2, 0.2, 1}, {0.2, 0.2, 0.5}, a, b, c), 0) << "stops short";
  EXPECT_TRUE(segment_crosses_box({-1, 0.5, 0.5}, {2, 0.5, 0.5}, {0, 0, 0}, {1, 1, 1}, 0));
  EXPECT_FALSE(segment_crosses_box({-1, 2, 0.5}, {2, 2, 0.5}, {0, 0, 0}, {1, 1, 1}, 0));
  // From a point on the box's face outward: the margin leaves the face out.
  EXPECT_FALSE(segment_crosses_box({1, 0.5, 0.5}, {3, 0.5, 0.5}, {0, 0, 0}, {1, 1, 1}, 1e-6));
}

TEST(MeshFixtures, TheRandomSoupIsDeterministicAndNearTheUnitCube) {
  const TriangleMesh soup = random_soup(200, 7);
  EXPECT_EQ(soup.triangles.size(), 200u);
  EXPECT_EQ(random_soup(200, 7).positions, soup.positions);
  EXPECT_NE(random_soup(200, 8).positions, soup.positions);
  for (const auto& p : soup.positions)
    for (double x : p) {
      EXPECT_GE(x, -0.05);
      EXPECT_LE(x, 1.05);
    }
}

}  // namespace
}  // namespace wedge::testing
