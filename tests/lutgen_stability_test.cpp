// Stability sweeps over the known failure points (docs/accuracy.md): every result must
// be finite and inside its documented range, never NaN or inf.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "lutgen/compare.h"
#include "lutgen/disk_edge_term.h"
#include "lutgen/loop_coverage.h"

namespace wedge {
namespace {

const double kTiny[] = {0.0, 1e-12, -1e-12, 1e-300, -1e-300};

void expect_in(double value, double lo, double hi, const std::string& what) {
  EXPECT_TRUE(std::isfinite(value)) << what << " = " << value;
  EXPECT_GE(value, lo) << what;
  EXPECT_LE(value, hi) << what;
}

TEST(Stability, EdgeTermNearDZeroAndOne) {
  const DiskLight disk;
  const RectLight rect;
  for (double d0 : {0.0, 1e-12, -1e-12, 1.0, -1.0, 1 - 1e-16, 1 + 1e-16}) {
    for (double a : {-2.0, -1.0, -1e-12, 0.0, 1e-12, 0.5, 1.0, 3.0}) {
      for (double b : {-1.0, 0.0, 1e-12, 0.7, 1.0, 1e6}) {
        const std::string where =
            "d0=" + std::to_string(d0) + " a=" + std::to_string(a) + " b=" + std::to_string(b);
        expect_in(disk_edge_term(std::abs(d0), a, b), 0, 0.5, "closed form " + where);
        expect_in(disk_edge_term(static_cast<float>(std::abs(d0)), static_cast<float>(a),
                                 static_cast<float>(b)),
                  0, 0.5, "float closed form " + where);
        // The same edge as 2D points: the line y = d0.
        const glm::dvec2 pa(a, d0), pb(b, d0);
        expect_in(disk.edge_term(pa, pb), 0, 0.5, "disk " + where);
        expect_in(perturbed_edge_term(disk, pa, pb), 0, 0.5, "perturbed disk " + where);
        expect_in(rect.edge_term(pa, pb), 0, 0.5, "rect " + where);
        expect_in(perturbed_edge_term(rect, pa, pb), 0, 0.5, "perturbed rect " + where);
      }
    }
  }
  // d0 = 1 is tangent: nothing of the disk lies beyond.
  EXPECT_EQ(disk.edge_term({-5, 1}, {5, 1}), 0.0);
}

TEST(Stability, Sphere3dLookupsAtTheEdgesOfTheDomain) {
  for (const std::string& name : sphere3d_parameterization_names()) {
    const Sphere3dTable table =
        bake_sphere3d(sphere3d_parameterization(name), {16, 16, 16}, PixelStorage::half);
    for (double d0 : {0.0, 1e-12, 0.5, 1 - 1e-12}) {
      for (double d : {0.0, 1e-12, 0.5, 1.0, 1e6}) {
        for (bool same : {true, false}) {
          expect_in(table.lookup(d0, d, d, same), -1e-3, 0.5 + 1e-3, name + " lookup");
          expect_in(table.lookup(d0, 0, d, same), -1e-3, 0.5 + 1e-3, name + " lookup");
        }
      }
    }
  }
}

TEST(Stability, ZeroLengthEdgesAndRepeatedVertices) {
  const DiskLight disk;
  for (double t : kTiny) {
    const glm::dvec2 p(0.3 + t, t);
    EXPECT_EQ(disk.edge_term(p, p), 0.0);
    EXPECT_EQ(perturbed_edge_term(disk, p, p), 0.0);
  }
  const Polygon2 triangle = {{-0.5, -0.5}, {0.8, -0.2}, {0.1, 0.9}};
  const Polygon2 with_repeats = {{-0.5, -0.5}, {-0.5, -0.5}, {0.8, -0.2}, {0.1, 0.9}, {0.1, 0.9}};
  EXPECT_NEAR(exact_loop_coverage(with_repeats, disk), exact_loop_coverage(triangle, disk), 1e-15);
  // A loop collapsed to a point or a segment covers nothing.
  EXPECT_EQ(exact_loop_coverage({{0, 0}, {0, 0}, {0, 0}}, disk), 0.0);
  EXPECT_EQ(exact_loop_coverage({{-1, 0}, {1, 0}, {-1, 0}}, disk), 0.0);
}

// Every method's visible fraction must be finite and in [0, 1].
void expect_all_methods_finite(const Scene& scene, const std::string& what) {
  const MethodSet set = build_method_set({});
  for (const CoverageEstimator& method : set.methods) {
    for (const glm::dvec3& p : scene.receivers) {
      expect_in(method.visible_fraction(scene, p), 0, 1, what + " " + method.name());
    }
  }
  const std::vector<Triangle> triangles = triangulate_polygon(scene.loops[0]);
  for (const glm::dvec3& p : scene.receivers) {
    expect_in(ground_truth_visibility(p, scene.light, triangles, 8, 1).visible, 0, 1,
              what + " truth");
  }
}

Scene one_loop(SphereLight light, Loop3 loop, std::vector<glm::dvec3> receivers) {
  Scene scene;
  scene.light = light;
  scene.loops = {std::move(loop)};
  scene.receivers = std::move(receivers);
  return scene;
}

TEST(Stability, EdgeCollinearWithTheFragment) {
  // The edge from (0,0,1) to (0,0,2) points straight at the fragment at the origin.
  const Scene scene =
      one_loop({{0.2, 0, 4}, 0.5}, {{0, 0, 1}, {0, 0, 2}, {1, 0, 2}}, {{0, 0, 0}, {0, 0, 1e-12}});
  expect_all_methods_finite(scene, "collinear edge");
  const ThesisEdge edge = project_thesis_edge({0, 0, 0}, scene.light, {0, 0, 1}, {0, 0, 2});
  expect_in(edge.d0, -1e9, 1e9, "thesis d0");
  expect_in(edge.d1 + edge.d2, 0, 1e9, "thesis d1 + d2");
}

TEST(Stability, EdgeThroughTheLightsCentre) {
  // From the origin, the edge x = 0 at height 2 lies in line with the light's centre.
  std::vector<glm::dvec3> receivers;
  for (double t : kTiny) receivers.emplace_back(t, 0, 0);
  const Scene scene =
      one_loop({{0, 0, 4}, 0.5}, {{0, -1, 2}, {0, 1, 2}, {-1, 1, 2}, {-1, -1, 2}}, receivers);
  expect_all_methods_finite(scene, "edge through centre");
  const MethodSet set = build_method_set({});
  // Exactly half the light is hidden at the origin.
  EXPECT_NEAR(set.methods[0].visible_fraction(scene, {0, 0, 0}), 0.5, 1e-9);
}

TEST(Stability, FragmentOnTheOccluderPlane) {
  std::vector<glm::dvec3> receivers = {
      {2, 0, 2}, {0, 0, 2}, {1, 0, 2}, {2, 0, 2 + 1e-12}, {2, 0, 2 - 1e-12}};
  const Scene scene =
      one_loop({{0, 0, 4}, 0.5}, {{-1, -1, 2}, {1, -1, 2}, {1, 1, 2}, {-1, 1, 2}}, receivers);
  expect_all_methods_finite(scene, "fragment on occluder plane");
}

TEST(Stability, TinyAndHugeLightRadii) {
  const Loop3 square = {{-1, -1, 2}, {1, -1, 2}, {1, 1, 2}, {-1, 1, 2}};
  std::vector<glm::dvec3> receivers;
  for (double x : {0.0, 0.99, 1.0, 1.01, 3.0}) receivers.emplace_back(x, 0.3, 0);
  expect_all_methods_finite(one_loop({{0, 0, 4}, 1e-6}, square, receivers), "tiny light");
  expect_all_methods_finite(one_loop({{0, 0, 4e6}, 1e6}, square, receivers), "huge light");
  // A point-like light gives the hard shadow.
  const MethodSet set = build_method_set({});
  const Scene tiny = one_loop({{0, 0, 4}, 1e-6}, square, receivers);
  EXPECT_NEAR(set.methods[0].visible_fraction(tiny, {0, 0.3, 0}), 0.0, 1e-9);
  EXPECT_NEAR(set.methods[0].visible_fraction(tiny, {3, 0.3, 0}), 1.0, 1e-9);
  // A fragment inside the light sees it fully, without NaN.
  EXPECT_EQ(set.methods[0].visible_fraction(tiny, {0, 0, 4}), 1.0);
}

}  // namespace
}  // namespace wedge
