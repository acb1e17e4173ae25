// Depth-complexity sampling (`common-fused`): the casters and potential
// silhouettes it is built from, its per-sample depth against an independent ray cast, its
// analytic path against the exact union, and the comparison's targets.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <limits>

#include "core/errors.h"
#include "lutgen/compare.h"
#include "lutgen/fused_coverage.h"
#include "lutgen/light_samples.h"

namespace wedge {
namespace {

Scene scene_file(const std::string& name) {
  return load_scene(std::string(WEDGE_DATA_DIR "/scenes/") + name);
}

// Whether segment p -> q meets triangle t (Moeller and Trumbore 1997), strictly inside.
bool segment_hits(glm::dvec3 p, glm::dvec3 q, const Triangle& t) {
  const glm::dvec3 direction = q - p, e1 = t.b - t.a, e2 = t.c - t.a;
  const glm::dvec3 h = glm::cross(direction, e2);
  const double det = glm::dot(e1, h);
  if (std::abs(det) < 1e-15) return false;
  const glm::dvec3 s = p - t.a;
  const double u = glm::dot(s, h) / det;
  const glm::dvec3 qv = glm::cross(s, e1);
  const double v = glm::dot(direction, qv) / det;
  const double along = glm::dot(e2, qv) / det;
  return u > 0 && v > 0 && u + v < 1 && along > 0 && along < 1;
}

TEST(FusedCasters, ComponentsLayersAndPotentialSilhouettes) {
  const Scene crates = scene_file("crates_mesh.json");
  const std::vector<FusedCaster> casters = fused_casters(crates);
  ASSERT_EQ(casters.size(), 4u);  // four cubes, welded into four components
  for (const FusedCaster& caster : casters) {
    EXPECT_TRUE(caster.mesh);
    EXPECT_TRUE(caster.one_layer);        // each a convex solid
    EXPECT_EQ(caster.edges.size(), 18u);  // 12 triangles of a cube: 18 edges
  }
  const std::vector<FusedCaster> prism = fused_casters(scene_file("l_prism_mesh.json"));
  ASSERT_EQ(prism.size(), 1u);
  EXPECT_FALSE(prism[0].one_layer);  // the L's reflex edges
  const std::vector<FusedCaster> loops = fused_casters(scene_file("tie_reflex.json"));
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_TRUE(loops[0].one_layer);  // a planar loop, convex or not
  // Some of a cube's edges are silhouettes of part of the 1.2 m light, not all: the light
  // sees no bottom face, so edges between a bottom face and an unlit side never are.
  int potential = 0;
  for (const FusedEdge& edge : casters[0].edges)
    potential += potential_silhouette(edge, crates.light);
  EXPECT_GT(potential, 4);
  EXPECT_LT(potential, 18);
  SphereLight point_light = crates.light;
  point_light.radius = 0;  // a point light's potential silhouettes are its silhouettes
  for (const FusedEdge& edge : casters[0].edges) {
    const int lit = front_faces(edge, point_light.center);
    EXPECT_EQ(potential_silhouette(edge, point_light), lit == 1 || lit == 2);
  }
}

TEST(FusedCasters, RefusesOpenMeshes) {
  Scene open;
  open.light = {{0, 0, 4}, 0.5};
  add_mesh(open, {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}}, {{0, 1, 2}});
  EXPECT_THROW(fused_casters(open), InputError);
}

// The share rule counts the samples at depth 0; a ray cast from p to each sample's point
// on the light's common plane, through every triangle, counts the unblocked ones. They
// must agree exactly where samples are taken; elsewhere the analytic path must equal the
// exact union.
TEST(FusedEstimator, DepthPerSampleMatchesARayCastAndTheAnalyticPathIsExact) {
  for (const char* name : {"crates_mesh.json", "two_squares.json", "l_prism_mesh.json",
                           "softbox_crates_mesh.json", "rect_crossing_mesh.json"}) {
    const Scene scene = scene_file(name);
    constexpr int kSamples = 32;
    const FusedEstimator share(scene, kSamples, FusedRule::share);
    std::vector<Triangle> occluders = scene.mesh_triangles;
    for (const Loop3& loop : scene.loops) {
      const std::vector<Triangle> triangles = triangulate_polygon(loop);
      occluders.insert(occluders.end(), triangles.begin(), triangles.end());
    }
    const auto exact_term = make_exact_edge_term();
    const CoverageEstimator exact_union(Projection::common_plane, *exact_term,
                                        Combination::exact_union);
    const std::vector<glm::dvec2> samples =
        scene.planar_light ? planar_light_samples(*scene.planar_light, kSamples)
                           : disk_samples(kSamples);
    int sampled = 0, analytic = 0;
    for (size_t i = 0; i < scene.receivers.size(); i += 3) {
      const glm::dvec3 p = scene.receivers[i];
      const FusedEstimate estimate = share.estimate(p);
      if (!estimate.sampled) {
        ++analytic;
        // The union's exactness is for the disk; a planar light's analytic path is checked
        // against common-exact by the comparison test below.
        if (!scene.planar_light) {
          EXPECT_NEAR(estimate.visible, exact_union.visible_fraction(scene, p), 1e-9) << name << i;
        }
        continue;
      }
      ++sampled;
      const auto frame = common_plane_frame(p, scene.light);
      ASSERT_TRUE(scene.planar_light || frame);
      int unblocked = 0;
      for (glm::dvec2 s : samples) {
        const glm::dvec3 q = scene.planar_light
                                 ? scene.planar_light->point_at(s)
                                 : frame->center + frame->rho * (s.x * frame->u + s.y * frame->v);
        bool blocked = false;
        for (const Triangle& t : occluders) blocked = blocked || segment_hits(p, q, t);
        unblocked += !blocked;
      }
      EXPECT_DOUBLE_EQ(estimate.visible, double(unblocked) / kSamples) << name << " at " << i;
    }
    EXPECT_GT(sampled, 50) << name;
    EXPECT_GT(analytic, 50) << name;
  }
}

double penumbra_rms(const CompareResult& result, const std::string& name) {
  for (const MethodErrors& e : result.errors)
    if (e.name == name) return e.penumbra.rms;
  ADD_FAILURE() << "no method " << name;
  return 1.0;
}

// The fusion targets at the default 64 samples: within 0.01 RMS of truth in the
// penumbra where casters overlap (where the additive rule is far off), and no worse than
// common-exact by more than 0.002 on single casters, convex or not.
TEST(FusedEstimator, FusesOverlapsAndKeepsSingleCasters) {
  const MethodSet set = build_method_set({});
  for (const char* name : {"two_squares.json", "crates_mesh.json"}) {
    const Scene scene = scene_file(name);
    const CompareResult result = run_compare(scene, sphere_light_methods(scene, set, 64), 32);
    EXPECT_LT(penumbra_rms(result, "common-fused"), 0.01) << name;
    EXPECT_LT(penumbra_rms(result, "common-union"), 0.01) << name;
    EXPECT_GT(penumbra_rms(result, "common-exact"), 0.03) << name;
  }
  // Under the textured softbox, a planar light: its samples follow the texture.
  const Scene softbox = scene_file("softbox_crates_mesh.json");
  std::vector<ComparedMethod> planar = build_planar_methods(*softbox.planar_light, {});
  add_fused_method(planar, softbox, 64);
  const CompareResult under_softbox = run_compare(softbox, planar, 32);
  EXPECT_LT(penumbra_rms(under_softbox, "common-fused"), 0.01);  // measured 0.0054
  EXPECT_GT(penumbra_rms(under_softbox, "common-exact"), 0.02);  // the additive rule, 0.028
  for (const char* name :
       {"square_h2_r1.5.json", "cube_mesh.json", "l_prism_mesh.json", "tie_reflex.json"}) {
    const Scene scene = scene_file(name);
    const CompareResult result = run_compare(scene, sphere_light_methods(scene, set, 64), 24);
    EXPECT_LE(penumbra_rms(result, "common-fused"), penumbra_rms(result, "common-exact") + 0.002)
        << name;
  }
  for (const char* name : {"rect_square.json", "softbox_tilted_cube.json"}) {
    const Scene scene = scene_file(name);
    std::vector<ComparedMethod> methods = build_planar_methods(*scene.planar_light, {});
    add_fused_method(methods, scene, 64);
    const CompareResult result = run_compare(scene, methods, 24);
    EXPECT_LE(penumbra_rms(result, "common-fused"), penumbra_rms(result, "common-exact") + 0.002)
        << name;
  }
}

// More samples, less error: the control variate converges to the exact union, and beats
// the plain share of samples at every count.
TEST(FusedEstimator, ConvergesToTheUnionWithSamples) {
  const Scene scene = scene_file("two_squares.json");
  const auto exact_term = make_exact_edge_term();
  const CoverageEstimator exact_union(Projection::common_plane, *exact_term,
                                      Combination::exact_union);
  double previous = std::numeric_limits<double>::infinity();
  for (int samples : {8, 32, 128}) {
    const FusedEstimator control(scene, samples), share(scene, samples, FusedRule::share);
    double control_sq = 0, share_sq = 0;
    for (size_t i = 0; i < scene.receivers.size(); i += 2) {
      const double truth = exact_union.visible_fraction(scene, scene.receivers[i]);
      control_sq += std::pow(control.estimate(scene.receivers[i]).visible - truth, 2);
      share_sq += std::pow(share.estimate(scene.receivers[i]).visible - truth, 2);
    }
    EXPECT_LT(control_sq, share_sq) << samples;
    EXPECT_LT(control_sq, previous * 0.5) << samples;
    previous = control_sq;
  }
}

}  // namespace
}  // namespace wedge

namespace wedge {
namespace {

// Two unit cubes that touch along the edge x = y = 1, given as one indexed mesh whose
// shared edge has its own vertices in each cube (as repair splits it): by index they are
// two convex casters of 18 edges each. Welded by position, as the casters once were, the
// edge had four faces and the mesh was refused.
TEST(FusedCasters, APinchedEdgeStaysTwoCasters) {
  Scene scene;
  scene.light = {{0, 0, 6}, 0.5};
  for (const double offset : {0.0, 1.0}) {
    std::vector<glm::dvec3> vertices;
    for (int corner = 0; corner < 8; ++corner)
      vertices.emplace_back(offset + (corner & 1), offset + ((corner >> 1) & 1), (corner >> 2) & 1);
    add_mesh(scene, vertices,
             {{0, 2, 1},
              {1, 2, 3},
              {4, 5, 6},
              {5, 7, 6},
              {0, 1, 4},
              {1, 5, 4},
              {2, 6, 3},
              {3, 6, 7},
              {0, 4, 2},
              {2, 4, 6},
              {1, 3, 5},
              {3, 7, 5}});
  }
  const std::vector<FusedCaster> casters = fused_casters(scene);
  ASSERT_EQ(casters.size(), 2u);
  for (const FusedCaster& caster : casters) {
    EXPECT_EQ(caster.edges.size(), 18u);
    EXPECT_TRUE(caster.one_layer);
  }
}

// The regression estimator is exact wherever the samples see at most one layer (the
// slope is -1 and the answer the exact mean's), whatever the samples; over a deep stack,
// where DC spreads far more than the lit share does, it has less error than the control
// variate's fixed slope, and than the plain share of samples.
TEST(FusedEstimator, TheRegressionIsExactInOneLayerAndHoldsOverDeepStacks) {
  EXPECT_DOUBLE_EQ(sampled_visible(FusedRule::regression, {0, 1, 1, 0, 1}, 0.55), 0.45);
  EXPECT_DOUBLE_EQ(sampled_visible(FusedRule::regression, {1, 1, 1, 1}, 0.3), 0.7);
  EXPECT_DOUBLE_EQ(sampled_visible(FusedRule::regression, {0, 0}, 0.1), 0.9);
  EXPECT_DOUBLE_EQ(sampled_visible(FusedRule::regression, {3, 3, 3}, 2.6), 0.0);
  // A light of 4096 points: a quarter lit (DC 0), the rest under 1 to 12 layers.
  std::vector<int> light;
  std::uint32_t state = 12345;
  const auto next = [&] { return (state = state * 1664525u + 1013904223u) >> 8; };
  for (int i = 0; i < 4096; ++i) light.push_back(i % 4 == 0 ? 0 : 1 + int(next() % 12));
  double mean = 0;
  for (int depth : light) mean += depth;
  mean /= double(light.size());
  const double truth = 0.25;
  double squared[3] = {0, 0, 0};
  const FusedRule rules[3] = {FusedRule::regression, FusedRule::control_variate, FusedRule::share};
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<int> depths;
    for (int k = 0; k < 64; ++k) depths.push_back(light[next() % light.size()]);
    for (int r = 0; r < 3; ++r)
      squared[r] +=
          std::pow(std::clamp(sampled_visible(rules[r], depths, mean), 0.0, 1.0) - truth, 2);
  }
  EXPECT_LT(squared[0], squared[2]);
  EXPECT_LT(squared[0], squared[1] / 4);
  std::printf(
      "64 samples over a deep stack, RMS: regression %.4f, control variate %.4f, share %.4f\n",
      std::sqrt(squared[0] / 400), std::sqrt(squared[1] / 400), std::sqrt(squared[2] / 400));
}

}  // namespace
}  // namespace wedge
