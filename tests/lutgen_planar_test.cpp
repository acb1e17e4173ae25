// Planar lights in `lutgen compare` (docs/scenes.md section 9): the scene format, the
// texture-weighted sampler, the ground truth against an exact visible fraction computed
// here by polygon clipping, and the light-plane methods against the truth.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "core/errors.h"
#include "core/sha256.h"
#include "lutgen/compare.h"
#include "lutgen/planar_light_sampler.h"
#include "scratch_folder.h"

namespace wedge {
namespace {

const std::string kSoftbox = WEDGE_DATA_DIR "/textures/softbox.png";

PlanarLight rect_light() {
  PlanarLight light;
  light.center = {0, 0, 4};
  light.half_size = {0.6, 0.4};
  return light;  // u = x, v = y: emits towards -z
}

// The square occluder of side 2 at height 2, receivers on a grid at z = 0.
Scene square_scene(const PlanarLight& light, int n) {
  Scene scene;
  scene.planar_light = light;
  scene.loops = {{{-1, -1, 2}, {1, -1, 2}, {1, 1, 2}, {-1, 1, 2}}};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      scene.receivers.emplace_back(-2.6 + 5.2 * i / (n - 1), -2.6 + 5.2 * j / (n - 1), 0);
  return scene;
}

// The exact visible fraction of the uniform rectangle from p under the square occluder:
// the light's area minus its overlap with the occluder's shadow on the light's plane (the
// square scaled about p by 4/2 = 2, both axis-aligned), done here in closed form.
double exact_uniform_visibility(glm::dvec3 p) {
  const double scale = 2.0;  // light height / occluder height, from the receiver
  const auto overlap = [&](double p_coord, double half_light) {
    const double lo = p_coord + scale * (-1 - p_coord), hi = p_coord + scale * (1 - p_coord);
    return std::max(0.0, std::min(hi, half_light) - std::max(lo, -half_light));
  };
  return 1.0 - overlap(p.x, 0.6) * overlap(p.y, 0.4) / (1.2 * 0.8);
}

TEST(PlanarScene, ParsesARectLightAndRefusesBadAxes) {
  const std::string rest = R"(, "loops": [[[0,0,1],[1,0,1],[0,1,1]]],
      "receivers": {"points": [[0,0,0]]}})";
  const Scene scene = parse_scene(R"({"light": {"shape": "rect", "center": [0, 0, 4],
      "u": [1, 0, 0], "v": [0, 1, 0], "halfSize": [0.6, 0.4]})" +
                                      rest,
                                  "s.json");
  ASSERT_TRUE(scene.planar_light.has_value());
  EXPECT_EQ(scene.planar_light->half_size, glm::dvec2(0.6, 0.4));
  EXPECT_EQ(scene.planar_light->emission(), glm::dvec3(0, 0, -1));
  EXPECT_EQ(scene.planar_light->shape_name(), "rect");
  const auto refused = [&](const std::string& light, const std::string& needle) {
    try {
      parse_scene(R"({"light": )" + light + rest, "bad.json");
      ADD_FAILURE() << "accepted " << light;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(needle), std::string::npos) << error.what();
    }
  };
  const std::string head = R"({"shape": "rect", "center": [0, 0, 4], )";
  refused(head + R"("u": [1, 0, 0.1], "v": [0, 1, 0], "halfSize": [1, 1]})", "/light/u");
  refused(head + R"("u": [1, 0, 0], "v": [0.6, 0.8, 0], "halfSize": [1, 1]})", "/light/v");
  refused(head + R"("u": [1, 0, 0], "v": [0, 1, 0], "halfSize": [1, 0]})", "/light/halfSize");
  refused(head + R"("u": [1, 0, 0], "v": [0, 1, 0], "halfSize": [1, 1], "texture": 3})",
          "/light/texture");
  refused(head + R"("u": [1, 0, 0], "v": [0, 1, 0], "halfSize": [1, 1], "texture": "no.png"})",
          "no.png");
  refused(R"({"shape": "tube", "center": [0, 0, 4]})", "/light/shape");
}

// Stratified inputs land in each texel in proportion to its weight, up to the strata
// that straddle texel lines.
TEST(PlanarSampler, SamplesInProportionToTheTexture) {
  PlanarLight light = rect_light();
  light.texture = std::make_shared<const LightTexture>(
      LightTexture{3, 2, {1, 0, 3, 2, 0.5, 1.5}});  // a dark texel included
  const PlanarLightSampler sampler(light);
  const int strata = 300;
  std::vector<double> count(6, 0);
  for (int i = 0; i < strata; ++i) {
    for (int j = 0; j < strata; ++j) {
      const glm::dvec2 xy = sampler.sample({(i + 0.5) / strata, (j + 0.5) / strata});
      ASSERT_LE(std::abs(xy.x), 1.0);
      ASSERT_LE(std::abs(xy.y), 1.0);
      const int column = std::min(2, int((xy.x + 1) / 2 * 3));
      const int row = std::min(1, int((1 - xy.y) / 2 * 2));  // row 0 at the top
      count[size_t(row * 3 + column)] += 1.0 / (strata * strata);
    }
  }
  const double total = 8.0;
  for (size_t t = 0; t < 6; ++t)
    EXPECT_NEAR(count[t], light.texture->texels[t] / total, 2.0 / strata) << "texel " << t;
  EXPECT_EQ(count[1], 0.0);
  // Uniform: the identity map onto [-1, 1]^2.
  EXPECT_EQ(PlanarLightSampler(rect_light()).sample({0.25, 0.75}), glm::dvec2(-0.5, 0.5));
}

TEST(PlanarCompare, TruthAndExactEMatchTheClosedFormForAUniformRectangle) {
  const Scene scene = square_scene(rect_light(), 41);
  const CompareResult result =
      run_compare(scene, build_planar_methods(*scene.planar_light, {}), 32);
  ASSERT_EQ(result.method_names, std::vector<std::string>{"common-exact"});
  double truth_square = 0;
  for (size_t i = 0; i < result.points.size(); ++i) {
    const double expected = exact_uniform_visibility(result.points[i]);
    // Stratified sampling is far tighter than the binomial bound; 4 sigma of it holds.
    EXPECT_NEAR(result.truth[i].visible, expected, 4 * result.truth[i].standard_error + 1e-9);
    truth_square += std::pow(result.truth[i].visible - expected, 2);
    // The central projection of a planar occluder onto a planar light is exact.
    EXPECT_NEAR(result.values[0][i], expected, 1e-9)
        << result.points[i].x << " " << result.points[i].y;
  }
  EXPECT_LT(std::sqrt(truth_square / double(result.points.size())), 0.01);
  EXPECT_GT(result.penumbra_points, 500u);
  EXPECT_LT(result.errors[0].penumbra.rms, 0.01);  // the target
}

TEST(PlanarCompare, SoftboxExactAndTableWithinOnePercentOfTruth) {
  const std::filesystem::path folder = testing::scratch_folder("wedge_planar_test");
  PlanarLight light = rect_light();
  light.texture_file = kSoftbox;
  light.texture = std::make_shared<const LightTexture>(load_light_texture(kSoftbox));
  Ama4dTable table =
      bake_ama4d(*light.shape(), 31, PixelStorage::half, Ama4dLayout::sector_triangle);
  table.texture_file = "softbox.png";
  table.texture_sha256 = sha256_of_file(kSoftbox);
  write_exr_table(folder / "softbox31.exr", ama4d_to_exr(table));
  Ama4dTable baseline = bake_ama4d(*light.shape(), 32, PixelStorage::half);
  baseline.texture_file = table.texture_file;
  baseline.texture_sha256 = table.texture_sha256;
  write_exr_table(folder / "endpoints32.exr", ama4d_to_exr(baseline));
  const Scene scene = square_scene(light, 41);
  const CompareResult result = run_compare(
      scene, build_planar_methods(light, {folder / "softbox31.exr", folder / "endpoints32.exr"}),
      32);
  ASSERT_EQ(result.method_names.size(), 3u);
  EXPECT_EQ(result.method_names[1], "common-softbox31");
  EXPECT_LT(result.errors[0].penumbra.rms, 0.01);
  EXPECT_LT(result.errors[1].penumbra.rms, 0.01);
  // The textured light is lopsided enough that a uniform one would miss: the truth here
  // differs from the uniform rectangle's closed form.
  double difference = 0;
  for (size_t i = 0; i < result.points.size(); ++i)
    difference = std::max(
        difference, std::abs(result.truth[i].visible - exact_uniform_visibility(result.points[i])));
  EXPECT_GT(difference, 0.05);
  // The endpoints layout does measurably worse than the new one.
  EXPECT_GT(result.errors[2].penumbra.max, 2 * result.errors[1].penumbra.max);
}

TEST(PlanarCompare, RefusesATableForAnotherShapeOrTexture) {
  const std::filesystem::path folder = testing::scratch_folder("wedge_planar_test");
  write_exr_table(folder / "disk.exr",
                  ama4d_to_exr(bake_ama4d(DiskLight(), 4, PixelStorage::half)));
  try {
    build_planar_methods(rect_light(), {folder / "disk.exr"});
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("'disk'"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("'rect'"), std::string::npos) << error.what();
  }
  PlanarLight textured = rect_light();
  textured.texture_file = kSoftbox;
  textured.texture = std::make_shared<const LightTexture>(LightTexture{1, 1, {1}});
  Ama4dTable other = bake_ama4d(*textured.shape(), 4, PixelStorage::half);
  other.texture_file = "other.png";
  other.texture_sha256 = std::string(64, '0');
  write_exr_table(folder / "other.exr", ama4d_to_exr(other));
  EXPECT_THROW(build_planar_methods(textured, {folder / "other.exr"}), InputError);
}

// Receivers behind the light's plane see nothing; a caster that crosses the plane
// occludes only with the part in front of it (the part behind cannot block any segment
// from a lit receiver to the light).
TEST(PlanarCompare, UnlitSideAndCastersCrossingTheLightPlane) {
  Scene scene;
  scene.planar_light = rect_light();
  // A vertical wall through the light's plane, from z = 3 to z = 5 at x = 0.9 (beyond the
  // light's half width 0.6), seen from receivers on both sides of it.
  scene.loops = {{{0.9, -2, 3}, {0.9, 2, 3}, {0.9, 2, 5}, {0.9, -2, 5}}};
  scene.receivers = {{2.5, 0, 0}, {-1, 0, 0}, {0, 0, 4.5}, {3, 0, 3.9}, {1.2, 0.2, 3.5}};
  const CompareResult result =
      run_compare(scene, build_planar_methods(*scene.planar_light, {}), 32);
  EXPECT_EQ(result.truth[2].visible, 0.0);  // above the light: the unlit side
  EXPECT_EQ(result.values[0][2], 0.0);
  for (size_t i = 0; i < scene.receivers.size(); ++i) {
    EXPECT_NEAR(result.values[0][i], result.truth[i].visible,
                4 * result.truth[i].standard_error + 0.01)
        << i;
  }
  EXPECT_EQ(result.values[0][1], 1.0);  // the wall is behind this receiver's view
  EXPECT_LT(result.values[0][0], 0.9);  // partly behind the wall
  EXPECT_GT(result.values[0][0], 0.1);
}

}  // namespace
}  // namespace wedge
