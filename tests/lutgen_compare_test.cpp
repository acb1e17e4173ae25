// Scenes, ground truth and the methods of `lutgen compare` against docs/accuracy.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <glm/common.hpp>
#include <glm/vector_relational.hpp>

#include "core/errors.h"
#include "lutgen/compare.h"
#include "scratch_folder.h"

namespace wedge {
namespace {

Scene square_scene(double occluder_height, double radius, int n) {
  Scene scene;
  scene.light = {{0, 0, 4}, radius};
  const double h = occluder_height;
  scene.loops = {{{-1, -1, h}, {1, -1, h}, {1, 1, h}, {-1, 1, h}}};
  const double extent = 1 + (1 + radius) * h / (4 - h) + 0.5;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      scene.receivers.emplace_back(-extent + 2 * extent * i / (n - 1),
                                   -extent + 2 * extent * j / (n - 1), 0);
  return scene;
}

const MethodErrors& errors_of(const CompareResult& result, const std::string& name) {
  for (const MethodErrors& e : result.errors)
    if (e.name == name) return e;
  throw std::runtime_error("no method " + name);
}

TEST(SceneFile, ParsesGridWithXSlowestAndEndsIncluded) {
  const Scene scene = parse_scene(R"({"light": {"center": [0, 0, 4], "radius": 0.5},
      "loops": [[[-1, -1, 2], [1, -1, 2], [0, 1, 2]]],
      "receivers": {"grid": {"z": 0.25, "min": [-2, -1], "max": [2, 1], "n": 3}}})",
                                  "s.json");
  ASSERT_EQ(scene.receivers.size(), 9u);
  EXPECT_EQ(scene.receivers[0], glm::dvec3(-2, -1, 0.25));
  EXPECT_EQ(scene.receivers[1], glm::dvec3(-2, 0, 0.25));
  EXPECT_EQ(scene.receivers[8], glm::dvec3(2, 1, 0.25));
  EXPECT_EQ(scene.loops[0].size(), 3u);
}

void expect_scene_error(const std::string& text, const std::string& needle) {
  try {
    parse_scene(text, "bad.json");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("bad.json"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find(needle), std::string::npos) << error.what();
  }
}

TEST(SceneFile, RejectsMalformedScenesNamingThePlace) {
  const std::string loops = R"("loops": [[[0,0,1],[1,0,1],[0,1,1]]])";
  const std::string receivers = R"("receivers": {"points": [[0,0,0]]})";
  expect_scene_error("{" + loops + "," + receivers + "}", "/light");
  expect_scene_error(R"({"light": {"center": [0,0], "radius": 1},)" + loops + "," + receivers + "}",
                     "/light/center");
  expect_scene_error(
      R"({"light": {"center": [0,0,4], "radius": -1},)" + loops + "," + receivers + "}",
      "/light/radius");
  expect_scene_error(
      R"({"light": {"center": [0,0,4], "radius": 1}, "loops": [[[0,0,1],[1,0,1]]],)" + receivers +
          "}",
      "/loops/0");
  expect_scene_error(
      R"({"light": {"center": [0,0,4], "radius": 1},)" + loops +
          R"(, "receivers": {"grid": {"z": 0, "min": [0,0], "max": [1,1], "n": 0}}})",
      "/receivers/grid/n");
  expect_scene_error(
      R"({"light": {"center": [0,0,4], "radius": 1},)" + loops + R"(, "receivers": 3})",
      "/receivers");
  expect_scene_error(R"({"light": )", "byte");
  expect_scene_error("", "byte");
}

TEST(GroundTruth, ClosedFormCases) {
  const SphereLight light{{0, 0, 4}, 1.0};
  EXPECT_EQ(ground_truth_visibility({0, 0, 0}, light, {}, 16, 1).visible, 1.0);
  // A huge occluder plane between: nothing visible.
  const std::vector<Triangle> wall = {{{-100, -100, 2}, {100, -100, 2}, {0, 100, 2}}};
  EXPECT_EQ(ground_truth_visibility({0, 0, 0}, light, wall, 16, 1).visible, 0.0);
  // A half-plane occluder through the light's axis hides exactly half of the cone.
  const std::vector<Triangle> half = {{{0, -100, 2}, {100, -100, 2}, {100, 100, 2}},
                                      {{0, -100, 2}, {100, 100, 2}, {0, 100, 2}}};
  const VisibilityEstimate estimate = ground_truth_visibility({0, 0, 0}, light, half, 64, 7);
  EXPECT_NEAR(estimate.visible, 0.5, 4 * estimate.standard_error + 1e-3);
  EXPECT_NEAR(estimate.standard_error, std::sqrt(0.25 / 4096), 1e-4);
  // An occluder behind the light does not shadow.
  const std::vector<Triangle> behind = {{{-100, -100, 6}, {100, -100, 6}, {0, 100, 6}}};
  EXPECT_EQ(ground_truth_visibility({0, 0, 0}, light, behind, 16, 1).visible, 1.0);
  // Deterministic per seed.
  EXPECT_EQ(ground_truth_visibility({0.3, 0, 0}, light, half, 16, 5).visible,
            ground_truth_visibility({0.3, 0, 0}, light, half, 16, 5).visible);
}

TEST(Compare, ReproducesTheSquareOccluderBaselines) {
  // docs/accuracy.md: common plane RMS 0.0013 - 0.0069, thesis lightPlane 0.028 - 0.128
  // (on its own grids; on these, 0.015 - 0.055): the projection, not E, is the error.
  const MethodSet set = build_method_set({});
  for (const auto& [height, radius] :
       {std::pair{2.0, 0.5}, std::pair{1.0, 1.5}, std::pair{3.0, 0.5}}) {
    const CompareResult result = run_compare(square_scene(height, radius, 41), set.methods, 40);
    const MethodErrors& common = errors_of(result, "common-exact");
    const MethodErrors& thesis = errors_of(result, "thesis-exact");
    ASSERT_GT(result.penumbra_points, 100u);
    // The truth's own noise adds in quadrature: allow for it.
    const double noise = result.mean_truth_stderr;
    EXPECT_LT(common.penumbra.rms, std::hypot(0.0075, 1.2 * noise)) << height << " " << radius;
    EXPECT_GT(thesis.penumbra.rms, 0.01) << height << " " << radius;
    EXPECT_GT(thesis.penumbra.rms, 3 * common.penumbra.rms) << height << " " << radius;
    // The float ALU form (with the fixed tie-break) matches the exact term closely.
    EXPECT_NEAR(errors_of(result, "common-alu").penumbra.rms, common.penumbra.rms, 2e-4);
  }
}

TEST(Compare, SolidAngleTermRemovesTheCommonPlaneError) {
  // With a large light the flat disk's area measure is visibly off; the cap's solid-angle
  // measure leaves only the truth's noise, measured here with 128^2 samples per point.
  const MethodSet set = build_method_set({});
  const CompareResult result = run_compare(square_scene(2.0, 1.5, 17), set.methods, 128);
  const double flat = errors_of(result, "common-exact").penumbra.rms;
  const double solid = errors_of(result, "common-solid").penumbra.rms;
  EXPECT_GT(flat, 0.003);
  EXPECT_LT(solid, 0.4 * flat);
  EXPECT_LT(solid, 0.0015);
  EXPECT_NEAR(errors_of(result, "common-solid-alu").penumbra.rms, solid, 1e-4);
}

TEST(Compare, ExactTiesOnAConvexAndANonConvexOccluder) {
  // Receivers on x = 0 and y = 0 see occluder edges through the light's centre; (0,0,0)
  // sees the corner (or the reflex vertex) exactly on it (docs/accuracy.md, stability).
  const MethodSet set = build_method_set({});
  for (const Loop3& loop :
       {Loop3{{0, 0, 2}, {2, 0, 2}, {2, 2, 2}, {0, 2, 2}}, Loop3{{-1.5, -1.5, 2},
                                                                 {1.5, -1.5, 2},
                                                                 {1.5, 0, 2},
                                                                 {0, 0, 2},
                                                                 {0, 1.5, 2},
                                                                 {-1.5, 1.5, 2}}}) {
    Scene scene;
    scene.light = {{0, 0, 4}, 0.5};
    scene.loops = {loop};
    for (double t : {-0.5, -0.25, 0.0, 0.25, 0.5}) {
      scene.receivers.emplace_back(0, t, 0);
      scene.receivers.emplace_back(t, 0, 0);
    }
    const CompareResult result = run_compare(scene, set.methods, 96);
    for (const char* name : {"common-exact", "common-alu"}) {
      // Error bounded by the method's own small error plus the truth's noise.
      EXPECT_LT(errors_of(result, name).all.max, 0.012 + 4 * std::sqrt(0.25 / (96 * 96))) << name;
    }
    // The thesis projection keeps its own error (about 0.15) but not the 0.72 tie fault.
    EXPECT_LT(errors_of(result, "thesis-exact").all.max, 0.2);
    EXPECT_LT(errors_of(result, "thesis-alu").all.max, 0.2);
  }
}

// Receivers where a corner of the mesh, the light's centre and the receiver are exactly
// collinear: R = C + t (C - L) with small binary t, so R is exact in floating point.
std::vector<glm::dvec3> corner_tie_receivers(const Scene& scene, glm::dvec3 box_min,
                                             glm::dvec3 box_max) {
  std::vector<glm::dvec3> receivers;
  for (const Triangle& t : scene.mesh_triangles) {
    for (const glm::dvec3& corner : {t.a, t.b, t.c}) {
      for (double along : {0.5, 1.0, 2.0}) {
        const glm::dvec3 r = corner + along * (corner - scene.light.center);
        // Outside the box by a margin, and each tie once.
        const bool outside = glm::any(glm::lessThan(r, box_min - 0.1)) ||
                             glm::any(glm::greaterThan(r, box_max + 0.1));
        if (outside && std::find(receivers.begin(), receivers.end(), r) == receivers.end())
          receivers.push_back(r);
      }
    }
  }
  return receivers;
}

TEST(Compare, ExactTiesOnClosedMeshesAreContinuous) {
  // The visible fraction is continuous, so at each corner tie the exact methods must
  // agree with points 1e-7 away. Before the fix, rounding left the tied corner ~1e-16
  // off O, E was not symmetric in its endpoints, and faces sharing an edge stopped
  // cancelling: 0.1 to 0.5 off at ties, and up to 0.03 off beside them where a clipped
  // vertex projected to 1e9 (exact ties on loops taken from meshes).
  const MethodSet set = build_method_set({});
  struct Case {
    glm::dvec3 light;
    double radius, scale;
    glm::dvec3 translate;
    const char* mesh;
  };
  const Case cases[] = {{{-2, 1, 7}, 1.0, 1, {0, -1, 3}, "cube.obj"},
                        {{1, 1, 7}, 0.5, 0.5, {-1, 0, 2}, "cube.obj"},
                        {{1, 0, 6}, 1.0, 2, {0.5, 0, 3}, "cube.obj"},
                        {{-1, 2, 6}, 1.5, 0.5, {0.5, 0, 2.5}, "cube.obj"},
                        {{2, -1, 8}, 1.0, 1, {0, 0, 3}, "l_prism.off"}};
  const glm::dvec3 offsets[] = {{1e-7, 2e-7, 0}, {-1e-7, 1e-7, 0}, {0, 0, 1e-7}};
  size_t ties = 0;
  for (const Case& c : cases) {
    const std::string json =
        R"({"light": {"center": [)" + std::to_string(c.light.x) + "," + std::to_string(c.light.y) +
        "," + std::to_string(c.light.z) + R"(], "radius": )" + std::to_string(c.radius) +
        R"(}, "loops": [], "meshes": [{"file": ")" + c.mesh + R"(", "scale": )" +
        std::to_string(c.scale) + R"(, "translate": [)" + std::to_string(c.translate.x) + "," +
        std::to_string(c.translate.y) + "," + std::to_string(c.translate.z) +
        R"(]}], "receivers": {"points": [[0, 0, 0]]}})";
    const Scene scene = parse_scene(json, "ties.json", std::string(WEDGE_DATA_DIR) + "/meshes");
    glm::dvec3 lo(1e30), hi(-1e30);
    for (const Triangle& t : scene.mesh_triangles) {
      for (const glm::dvec3& p : {t.a, t.b, t.c}) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
    }
    for (const glm::dvec3& tie : corner_tie_receivers(scene, lo, hi)) {
      ++ties;
      for (const char* name : {"common-exact", "common-solid"}) {
        const CoverageEstimator& method =
            *std::find_if(set.methods.begin(), set.methods.end(),
                          [&](const CoverageEstimator& m) { return m.name() == name; });
        const double at_tie = method.visible_fraction(scene, tie);
        for (const glm::dvec3& offset : offsets) {
          EXPECT_NEAR(at_tie, method.visible_fraction(scene, tie + offset), 1e-4)
              << name << " at (" << tie.x << ", " << tie.y << ", " << tie.z << "), light ("
              << c.light.x << ", " << c.light.y << ", " << c.light.z << "), " << c.mesh;
        }
      }
    }
  }
  EXPECT_GT(ties, 60u);
}

TEST(Compare, AdditiveRuleOverDarkensWhereLoopsOverlapAndSaysSo) {
  Scene scene;
  scene.light = {{0, 0, 4}, 1.0};
  scene.loops = {{{-1.5, -1, 2}, {0.3, -1, 2}, {0.3, 1, 2}, {-1.5, 1, 2}},
                 {{-0.3, -1, 2.5}, {1.5, -1, 2.5}, {1.5, 1, 2.5}, {-0.3, 1, 2.5}}};
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) scene.receivers.emplace_back(-3 + 0.3 * i, -3 + 0.3 * j, 0);
  const MethodSet set = build_method_set({});
  const CompareResult result = run_compare(scene, set.methods, 48);
  double worst_darkening = 0;
  for (size_t i = 0; i < result.points.size(); ++i) {
    worst_darkening = std::max(worst_darkening, result.truth[i].visible - result.values[0][i]);
  }
  EXPECT_GT(worst_darkening, 0.05);
  EXPECT_GT(errors_of(result, "common-exact").all.max, 0.05);
}

TEST(Compare, ClosedMeshesMatchTheirLoopsAndTheTruth) {
  // A box of thickness 1e-7 under the light: its faces turned to the receiver cancel to
  // the silhouette, so it must shade exactly like the square loop it bounds.
  const std::string dir = WEDGE_DATA_DIR;
  const std::filesystem::path scratch = testing::scratch_folder("wedge_compare");
  std::ofstream(scratch / "thin.obj")
      << "v -1 -1 2\nv 1 -1 2\nv 1 1 2\nv -1 1 2\nv -1 -1 2.0000001\nv 1 -1 2.0000001\n"
         "v 1 1 2.0000001\nv -1 1 2.0000001\nf 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 "
         "7\nf 4 1 5 8\n";
  const std::string receivers =
      R"("receivers": {"grid": {"z": 0, "min": [-3, -3], "max": [3, 3], "n": 13}})";
  const Scene mesh = parse_scene(R"({"light": {"center": [0, 0, 4], "radius": 0.5}, "loops": [],
      "meshes": [{"file": "thin.obj"}], )" +
                                     receivers + "}",
                                 "mesh.json", scratch);
  const Scene loop = parse_scene(R"({"light": {"center": [0, 0, 4], "radius": 0.5},
      "loops": [[[-1, -1, 2], [1, -1, 2], [1, 1, 2], [-1, 1, 2]]], )" +
                                     receivers + "}",
                                 "loop.json");
  const MethodSet set = build_method_set({});
  for (const CoverageEstimator& method : set.methods) {
    // The float ALU form rounds the 1e-7 side faces' slivers differently per face, and
    // the thesis projection puts each edge in its own plane, so the side faces' edges
    // cancel only to about 1.2e-4 there.
    const bool loose = method.name().find("alu") != std::string::npos ||
                       method.name().find("thesis") != std::string::npos;
    const double tolerance = loose ? 2e-4 : 1e-5;
    for (const glm::dvec3& p : mesh.receivers) {
      EXPECT_NEAR(method.visible_fraction(mesh, p), method.visible_fraction(loop, p), tolerance)
          << method.name();
    }
  }
  // Convex and non-convex closed meshes against ray-traced truth.
  for (const char* name : {"cube_mesh.json", "l_prism_mesh.json"}) {
    Scene scene = load_scene(dir + "/scenes/" + name);
    ASSERT_FALSE(scene.mesh_triangles.empty());
    std::vector<glm::dvec3> every_fifth;
    for (size_t i = 0; i < scene.receivers.size(); i += 5)
      every_fifth.push_back(scene.receivers[i]);
    scene.receivers = every_fifth;
    const CompareResult result = run_compare(scene, set.methods, 40);
    ASSERT_GT(result.penumbra_points, 50u) << name;
    EXPECT_LT(errors_of(result, "common-exact").penumbra.rms, 0.006) << name;
    EXPECT_LT(errors_of(result, "common-exact").all.max, 0.03) << name;
  }
  // An open mesh is refused with the reason.
  std::ofstream(scratch / "open.obj") << "v 0 0 2\nv 1 0 2\nv 0 1 2\nf 1 2 3\n";
  try {
    parse_scene(R"({"light": {"center": [0, 0, 4], "radius": 0.5}, "loops": [],
        "meshes": [{"file": "open.obj"}], )" +
                    receivers + "}",
                "open.json", scratch);
    ADD_FAILURE() << "open mesh accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("not closed"), std::string::npos) << error.what();
  }
}

TEST(Compare, CsvHasTheContractColumns) {
  Scene scene = square_scene(2, 0.5, 3);
  const MethodSet set = build_method_set({});
  const CompareResult result = run_compare(scene, set.methods, 4);
  const std::string csv = result.csv();
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "x,y,z,truth,truth_stderr,common-exact,thesis-exact,common-alu,thesis-alu,common-solid,"
            "thesis-solid,common-solid-alu,thesis-solid-alu,common-union");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 10);
  // Orientation of a loop does not matter.
  Scene reversed = scene;
  std::reverse(reversed.loops[0].begin(), reversed.loops[0].end());
  const CompareResult again = run_compare(reversed, set.methods, 4);
  for (size_t m = 0; m < result.values.size(); ++m)
    for (size_t i = 0; i < result.points.size(); ++i)
      EXPECT_NEAR(again.values[m][i], result.values[m][i], 1e-12);
}

}  // namespace
}  // namespace wedge
