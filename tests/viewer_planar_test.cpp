// Planar lights in the viewer (docs/scenes.md section 9): a box over the ground under a
// rectangle, uniform and textured by the bundled softbox. Every frame is checked against
// visibility recomputed here, independently, from the frame's own position dump: for each
// surface point, a grid of points over the rectangle weighted by the texture, each
// segment tested against the box by a slab test. Also the wedge-thesis refusal, the
// coverage-table shape check and the dump header.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/file_io.h"
#include "core/sha256.h"
#include "formats/exr_table.h"
#include "formats/image_files.h"
#include "gl_fixture.h"
#include "lutgen/ama4d.h"
#include "lutgen/asset_planar_light.h"
#include "lutgen/planar_methods.h"
#include "meshprep/caster.h"
#include "meshprep/scene_build.h"
#include "scratch_folder.h"
#include "tests/fixtures/asset_fixtures.h"
#include "tests/fixtures/mesh_fixtures.h"
#include "viewer/bench/planar.h"
#include "viewer/frame/frame_files.h"
#include "viewer/frame/metrics.h"
#include "viewer/render.h"
#include "viewer/scene/coverage_table.h"
#include "viewer/scene/table_manifest.h"

namespace wedge::viewer {
namespace {

const std::string kSoftbox = WEDGE_DATA_DIR "/textures/softbox.png";

// The bench's planar scene (viewer/bench/planar.h): the box [-1, 1] x [1, 2] x [-1, 1]
// over a ground square, under a 1.2 x 0.8 m rectangle at height 5 emitting down (u = x,
// v = -z: -(u x v) = -y), its loops from the centre. The rectangle lies over the box's
// top, so every face is lit or unlit alike from all of it: the single silhouette is exact
// here (wedge-fused takes on the rest).
ShadowAsset panel_scene(bool textured) {
  AssetLight light = textured ? planar_bench_panel(read_file_bytes(kSoftbox), "softbox.png")
                              : planar_bench_panel({}, "");
  light.name = "panel";
  return planar_bench_scene(light);
}

RenderOptions panel_view(const std::string& method) {
  RenderOptions options;
  options.width = 128;
  options.height = 96;
  options.camera.eye = {4, 7, 7};
  options.camera.target = {-0.5, 0, -0.5};
  options.method = &find_method(method);
  return options;
}

// Whether the segment from p to q crosses the box's inside; its first and last 1e-5 are
// left out, so a point on the box's own face is not blocked by that face.
bool box_blocks(const glm::dvec3& p, const glm::dvec3& q) {
  return testing::segment_crosses_box({p.x, p.y, p.z}, {q.x, q.y, q.z}, {-1, 1, -1}, {1, 2, 1},
                                      1e-5);
}

// V at every surface pixel of `frame`, from its positions: a 24 x 24 grid of cell
// centres over the light, each weighted by the texture texel it falls in (1 for a
// uniform light). Background pixels get NaN.
std::vector<double> independent_visibility(const FrameResult& frame, const AssetLight& light) {
  const int grid = 24;
  std::optional<LightTexture> texture;
  if (!light.texture.png.empty()) texture = load_light_texture(kSoftbox);
  const glm::dvec3 c(light.position[0], light.position[1], light.position[2]);
  const glm::dvec3 u(light.axis_u[0], light.axis_u[1], light.axis_u[2]);
  const glm::dvec3 v(light.axis_v[0], light.axis_v[1], light.axis_v[2]);
  std::vector<double> visible(frame.positions.size() / 4, std::nan(""));
  for (size_t pixel = 0; pixel < visible.size(); ++pixel) {
    const glm::dvec3 p(frame.positions[4 * pixel], frame.positions[4 * pixel + 1],
                       frame.positions[4 * pixel + 2]);
    if (std::isnan(p.x)) continue;
    double lit = 0, total = 0;
    for (int i = 0; i < grid; ++i) {
      for (int j = 0; j < grid; ++j) {
        const double x = -1 + (2 * i + 1.0) / grid, y = -1 + (2 * j + 1.0) / grid;
        double weight = 1;
        if (texture) {
          const int column = std::min(texture->width - 1, int((x + 1) / 2 * texture->width));
          const int row = std::min(texture->height - 1, int((1 - y) / 2 * texture->height));
          weight = texture->at(column, row);
        }
        const glm::dvec3 q = c + x * light.half_size[0] * u + y * light.half_size[1] * v;
        total += weight;
        if (!box_blocks(p, q)) lit += weight;
      }
    }
    visible[pixel] = lit / total;
  }
  return visible;
}

// RMS of `frame` against the independent visibility over surface pixels.
double rms_against(const FrameResult& frame, const std::vector<double>& truth) {
  double sum = 0;
  size_t count = 0;
  for (size_t pixel = 0; pixel < truth.size(); ++pixel) {
    if (std::isnan(truth[pixel])) continue;
    sum += std::pow(frame.visibility[0][pixel] - truth[pixel], 2);
    ++count;
  }
  EXPECT_GT(count, 3000u);
  return std::sqrt(sum / double(count));
}

using PlanarGl = GlTest;

TEST_F(PlanarGl, WedgeMethodsAndTheReferenceMatchIndependentVisibility) {
  const std::filesystem::path folder = testing::scratch_folder("wedge_viewer_planar");
  for (const bool textured : {false, true}) {
    const ShadowAsset asset = panel_scene(textured);
    const GpuScene scene = upload_scene(asset);
    const FrameResult reference = [&] {
      RenderOptions options = panel_view("reference");
      options.settings.samples = 1024;
      return render_frame(asset, scene, options);
    }();
    const std::vector<double> truth = independent_visibility(reference, asset.lights[0]);
    // The Embree reference samples the rectangle by area and texture.
    EXPECT_LT(rms_against(reference, truth), 0.01) << (textured ? "textured" : "uniform");
    size_t penumbra = 0;
    for (double t : truth) penumbra += t > 0.05 && t < 0.95;
    EXPECT_GT(penumbra, 300u);
    // The new 4D table for the light's shape, and the AAM03 layout beside it.
    const std::unique_ptr<LightShape> shape = planar_light_of(asset.lights[0]).shape();
    Ama4dTable sector =
        bake_ama4d(*shape, textured ? 31 : 8, PixelStorage::half, Ama4dLayout::sector_triangle);
    Ama4dTable endpoints = bake_ama4d(*shape, 32, PixelStorage::half);
    for (Ama4dTable* table : {&sector, &endpoints}) {
      table->texture_file = asset.lights[0].texture.file_name;
      table->texture_sha256 = asset.lights[0].texture.sha256;
    }
    CoverageTable sector_table(std::move(sector), "sector-triangle");
    CoverageTable endpoints_table(std::move(endpoints), "endpoints");
    struct Run {
      std::string method;
      CoverageMode coverage;
      double bound;
    };
    const std::vector<Run> runs = {
        {"wedge-batched", {}, 0.02},
        {"wedge-loop", {}, 0.02},
        {"wedge-batched", {CoverageMode::Kind::table, {&sector_table}}, 0.02},
        {"wedge-batched", {CoverageMode::Kind::table, {&endpoints_table}}, 1.0},  // reported only
    };
    for (const Run& run : runs) {
      RenderOptions options = panel_view(run.method);
      options.settings.coverage = run.coverage;
      const FrameResult frame = render_frame(asset, scene, options);
      const double rms = rms_against(frame, truth);
      std::printf("%s light: %s, coverage %s: RMS %.4f against independent visibility\n",
                  textured ? "textured" : "uniform", run.method.c_str(),
                  run.coverage.name().c_str(), rms);
      EXPECT_LT(rms, run.bound) << run.method << " " << run.coverage.name();
      EXPECT_GT(frame.counters.wedges, 0u);
    }
    // Hard shadows from the centre: 0 or 1, agreeing with a segment to the centre.
    const FrameResult hard = render_frame(asset, scene, panel_view("hard"));
    size_t wrong = 0, surface = 0;
    for (size_t pixel = 0; pixel < truth.size(); ++pixel) {
      if (std::isnan(truth[pixel])) continue;
      ++surface;
      const glm::dvec3 p(hard.positions[4 * pixel], hard.positions[4 * pixel + 1],
                         hard.positions[4 * pixel + 2]);
      const bool blocked = box_blocks(p, {0.3, 5, 0.2});
      wrong += (hard.visibility[0][pixel] < 0.5f) != blocked;
    }
    EXPECT_LT(double(wrong) / double(surface), 0.01);
  }
}

// A window (testing::window_png), whose hard texel edges no 4D table within 2 MiB follows
// to 1/256 (lutgen fit finds 45^4, 8 MB, the smallest). The
// viewer evaluates such a light exactly from its texels (textured_light_term.glsl), so
// wedge-batched and wedge-loop agree at every pixel with lutgen's exact term in double
// (common-exact: the box's faces turned to the point, each projected and summed with
// TexturedLight's E) from the frame's own ground points. The single silhouette is exact
// in this scene, and the rest is float rounding of the projection (4e-7; bound 1e-4). The
// 31^4 sector-triangle table, the largest within 2 MiB, is off by more than 1/256 here.
TEST_F(PlanarGl, AWindowsHardTexelEdgesAreExactWithNoTable) {
  const std::filesystem::path folder = testing::scratch_folder("wedge_viewer_planar_window");
  const AssetLight light = planar_bench_panel(testing::window_png(folder), "window.png");
  const ShadowAsset asset = planar_bench_scene(light);
  const GpuScene scene = upload_scene(asset);
  ASSERT_EQ(scene.light_tables[0]->shader_mode(), gpu::coverage::textured);
  Scene exact_scene;
  exact_scene.planar_light = planar_light_of(asset.lights[0]);
  const AssetMesh& box = asset.meshes[0];
  std::vector<glm::dvec3> vertices;
  for (const auto& p : render_positions(box)) vertices.emplace_back(p[0], p[1], p[2]);
  add_mesh(exact_scene, vertices, render_triangles(box));
  const ComparedMethod exact = build_planar_methods(*exact_scene.planar_light, {})[0];
  Ama4dTable table = bake_ama4d(*exact_scene.planar_light->shape(), 31, PixelStorage::half,
                                Ama4dLayout::sector_triangle);
  table.texture_sha256 = asset.lights[0].texture.sha256;
  CoverageTable sector(std::move(table), "sector-triangle-31");
  struct Run {
    std::string method;
    CoverageMode coverage;
  };
  for (const Run& run : {Run{"wedge-batched", {}}, Run{"wedge-loop", {}},
                         Run{"wedge-batched", {CoverageMode::Kind::table, {&sector}}}}) {
    RenderOptions options = panel_view(run.method);
    options.settings.coverage = run.coverage;
    const FrameResult frame = render_frame(asset, scene, options);
    double worst = 0;
    size_t penumbra = 0, surface = 0;
    for (size_t pixel = 0; pixel < frame.visibility[0].size(); ++pixel) {
      const glm::dvec3 p(frame.positions[4 * pixel], frame.positions[4 * pixel + 1],
                         frame.positions[4 * pixel + 2]);
      // The ground only: lutgen's term leaves out the receiver's own horizon, which hides
      // the whole light from the box's sides.
      if (std::isnan(p.x) || std::abs(p.y) > 1e-4) continue;
      ++surface;
      const double truth = exact.visible_fraction(exact_scene, p);
      penumbra += truth > 0.05 && truth < 0.95;
      worst = std::max(worst, std::abs(double(frame.visibility[0][pixel]) - truth));
    }
    std::printf("window light: %s, coverage %s: largest difference %.2e from the exact term\n",
                run.method.c_str(), run.coverage.name().c_str(), worst);
    EXPECT_GT(penumbra, 300u);
    EXPECT_GT(surface, 3000u);
    if (run.coverage.kind == CoverageMode::Kind::table)
      EXPECT_GT(worst, 1.0 / 256);  // why the exact term is the default
    else
      EXPECT_LT(worst, 1e-4) << run.method;
  }
}

// A textured light's own coverage: its exact texels up to kExactLightTexelsMaxSide texels
// on a side, where the texel walk costs at most about twice the table, and its 31^4
// sector-triangle table beyond.
TEST_F(PlanarGl, ATexturedLightIsExactUnlessItsTextureIsLarge) {
  const std::filesystem::path folder = testing::scratch_folder("wedge_viewer_planar_sizes");
  for (const int width : {kExactLightTexelsMaxSide, kExactLightTexelsMaxSide + 1}) {
    std::vector<std::uint8_t> rgb(size_t(width) * 4 * 3);
    for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = std::uint8_t(i % 251);
    write_rgb_png(folder / "strip.png", width, 4, rgb);
    const AssetLight light = planar_bench_panel(read_file_bytes(folder / "strip.png"), "strip.png");
    EXPECT_EQ(own_coverage_of(light)->shader_mode(), width <= kExactLightTexelsMaxSide
                                                         ? gpu::coverage::textured
                                                         : gpu::coverage::ama4d_sector)
        << width;
  }
}

// A `lutgen fit --for` manifest's exact entry gives the light with that texture its exact
// texels; an entry for a texture no light has is refused, naming the manifest.
TEST_F(PlanarGl, AManifestsExactEntryServesItsLightFromTheTexels) {
  const std::filesystem::path folder = testing::scratch_folder("wedge_viewer_planar_manifest");
  const AssetLight light = planar_bench_panel(testing::window_png(folder), "window.png");
  const ShadowAsset asset = planar_bench_scene(light);
  for (const bool known : {true, false}) {
    std::ofstream(folder / "tables.json") << nlohmann::json{
        {"tables",
         {{{"kind", "exact"},
           {"textureSha256", known ? light.texture.sha256 : std::string(64, '0')},
           {"lights", {light.name}}}}}}.dump();
    if (!known) {
      EXPECT_THROW(read_table_manifest(folder, asset), InputError);
      continue;
    }
    const auto tables = read_table_manifest(folder, asset);
    ASSERT_EQ(tables.size(), 1u);
    EXPECT_EQ(tables[0]->shader_mode(), gpu::coverage::textured);
    EXPECT_TRUE(tables[0]->serves(asset.lights[0]));
  }
}

TEST_F(PlanarGl, TheUnlitSideIsDark) {
  ShadowAsset asset = panel_scene(false);
  // Turn the panel to emit up (v = +z: -(u x v) = +y): the ground and the box are behind it.
  asset.lights[0].axis_v = {0, 0, 1};
  asset.loops.clear();
  const GpuScene scene = upload_scene(asset);
  for (const char* method : {"wedge-batched", "hard", "reference"}) {
    const FrameResult frame = render_frame(asset, scene, panel_view(method));
    size_t surface = 0;
    for (size_t pixel = 0; pixel < frame.visibility[0].size(); ++pixel) {
      if (std::isnan(frame.positions[4 * pixel])) continue;
      ++surface;
      ASSERT_EQ(frame.visibility[0][pixel], 0.0f) << method << " pixel " << pixel;
    }
    EXPECT_GT(surface, 3000u);
  }
}

TEST_F(PlanarGl, TheThesisMethodAndTablesOfAnotherShapeAreRefused) {
  const ShadowAsset asset = panel_scene(true);
  const GpuScene scene = upload_scene(asset);
  try {
    render_frame(asset, scene, panel_view("wedge-thesis"));
    FAIL() << "wedge-thesis rendered a planar light";
  } catch (const UsageError& error) {
    EXPECT_NE(std::string(error.what()).find("no planar lights"), std::string::npos);
  }
  const CoverageTable disk(bake_ama4d(DiskLight(), 4, PixelStorage::half), "disk.exr");
  try {
    require_table_serves_a_light(disk, asset);
    FAIL() << "a disk table was accepted for a textured light";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("'disk'"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("'textured' (panel)"), std::string::npos)
        << error.what();
  }
  // A textured table of another texture does not serve it either.
  Ama4dTable other = textured_light_table(asset.lights[0]);
  other.texture_sha256 = std::string(64, 'f');
  EXPECT_THROW(require_table_serves_a_light(CoverageTable(std::move(other), "other.exr"), asset),
               InputError);
}

TEST_F(PlanarGl, DumpsDescribeTheRectangle) {
  const ShadowAsset asset = panel_scene(true);
  const GpuScene scene = upload_scene(asset);
  const FrameResult frame = render_frame(asset, scene, panel_view("wedge-batched"));
  const std::filesystem::path file =
      testing::scratch_folder("wedge_viewer_planar") / "panel_vis.exr";
  write_visibility_dump(file, frame, asset, "wedge-batched", "panel.glb");
  const auto lights = nlohmann::json::parse(read_float_exr(file).attributes.at("wedge.lights"));
  ASSERT_EQ(lights.size(), 1u);
  EXPECT_EQ(lights[0]["shape"], "rect");
  EXPECT_EQ(lights[0]["center"], nlohmann::json({0.3, 5, 0.2}));
  EXPECT_EQ(lights[0]["u"], nlohmann::json({1, 0, 0}));
  EXPECT_EQ(lights[0]["v"], nlohmann::json({0, 0, -1}));
  EXPECT_EQ(lights[0]["halfSize"], nlohmann::json({0.6, 0.4}));
  EXPECT_EQ(lights[0]["texture"], "softbox.png");
  EXPECT_EQ(lights[0]["textureSha256"], sha256_of_file(kSoftbox));
}

}  // namespace
}  // namespace wedge::viewer
