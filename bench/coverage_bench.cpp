// Speed of the per-edge coverage paths, measured with Google Benchmark. Read the results
// as ratios against BM_EdgeTerm_ThesisTable32, the thesis's own method, run in the
// same process (`make bench`).
#include <benchmark/benchmark.h>

#include <random>

#include "lutgen/ama4d.h"
#include "lutgen/disk_edge_term.h"
#include "lutgen/ground_truth.h"
#include "lutgen/light_shape.h"
#include "lutgen/loop_coverage.h"
#include "lutgen/methods.h"
#include "lutgen/sphere3d.h"

namespace wedge {
namespace {

struct Edges {
  std::vector<glm::dvec2> a, b;
  Edges() {
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> unit(-1.2, 1.2);
    for (int i = 0; i < 4096; ++i) {
      a.emplace_back(unit(random), unit(random));
      b.emplace_back(unit(random), unit(random));
    }
  }
};

const Edges& edges() {
  static const Edges instance;
  return instance;
}

void run_term(benchmark::State& state, const EdgeTerm& term) {
  const Edges& e = edges();
  const CommonPlaneFrame frame = *common_plane_frame({0, 0, 0}, {{0, 0, 4}, 0.5});
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(term.evaluate(e.a[i], e.b[i], frame));
    i = (i + 1) & 4095;
  }
}

std::unique_ptr<EdgeTerm> table_term(AnyTable table) {
  return make_table_edge_term(std::move(table), "table");
}

void BM_EdgeTerm_ThesisTable32(benchmark::State& state) {
  static const auto term = table_term(
      bake_sphere3d(sphere3d_parameterization("thesis"), {32, 32, 32}, PixelStorage::half));
  run_term(state, *term);
}
BENCHMARK(BM_EdgeTerm_ThesisTable32);

void BM_EdgeTerm_AngleSortedTable32(benchmark::State& state) {
  static const auto term = table_term(
      bake_sphere3d(sphere3d_parameterization("angle-sorted"), {32, 32, 32}, PixelStorage::half));
  run_term(state, *term);
}
BENCHMARK(BM_EdgeTerm_AngleSortedTable32);

void BM_EdgeTerm_Ama4dDisk32(benchmark::State& state) {
  static const auto term = table_term(bake_ama4d(DiskLight(), 32, PixelStorage::half));
  run_term(state, *term);
}
BENCHMARK(BM_EdgeTerm_Ama4dDisk32);

void BM_EdgeTerm_Ama4dSectorTriangleDisk8(benchmark::State& state) {
  static const auto term =
      table_term(bake_ama4d(DiskLight(), 8, PixelStorage::half, Ama4dLayout::sector_triangle));
  run_term(state, *term);
}
BENCHMARK(BM_EdgeTerm_Ama4dSectorTriangleDisk8);

void BM_EdgeTerm_AnalyticFloat(benchmark::State& state) {
  static const auto term = make_alu_edge_term();
  run_term(state, *term);
}
BENCHMARK(BM_EdgeTerm_AnalyticFloat);

void BM_EdgeTerm_SolidAngleFloat(benchmark::State& state) {
  static const auto term = make_solid_angle_alu_edge_term();
  run_term(state, *term);
}
BENCHMARK(BM_EdgeTerm_SolidAngleFloat);

void BM_EdgeTerm_ExactPerturbed(benchmark::State& state) {
  static const auto term = make_exact_edge_term();
  run_term(state, *term);
}
BENCHMARK(BM_EdgeTerm_ExactPerturbed);

// A light shape's exact E over the shared edges.
void run_shape(benchmark::State& state, const LightShape& shape) {
  const Edges& e = edges();
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(shape.edge_term(e.a[i], e.b[i]));
    i = (i + 1) & 4095;
  }
}

void BM_EdgeTerm_RectExactClipping(benchmark::State& state) { run_shape(state, RectLight()); }
BENCHMARK(BM_EdgeTerm_RectExactClipping);

// The softbox-like texture of the bundled scenes: 32 x 32, a bright centre falling off.
LightTexture softbox_texture() {
  LightTexture texture;
  texture.width = texture.height = 32;
  for (int r = 0; r < 32; ++r)
    for (int c = 0; c < 32; ++c)
      texture.texels.push_back(1.0 /
                               (1.0 + 0.01 * ((c - 15.5) * (c - 15.5) + (r - 15.5) * (r - 15.5))));
  return texture;
}

// The textured exact term (Green's theorem over the texel grid), to read as a ratio
// against BM_EdgeTerm_RectExactClipping: the same clipping plus the texture's integral.
void BM_EdgeTerm_TexturedExact(benchmark::State& state) {
  run_shape(state, TexturedLight(softbox_texture()));
}
BENCHMARK(BM_EdgeTerm_TexturedExact);

void BM_GroundTruth_SquarePoint(benchmark::State& state) {
  const SphereLight light{{0, 0, 4}, 0.5};
  const std::vector<Triangle> square = {{{-1, -1, 2}, {1, -1, 2}, {1, 1, 2}},
                                        {{-1, -1, 2}, {1, 1, 2}, {-1, 1, 2}}};
  std::uint64_t seed = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ground_truth_visibility({1.9, 0.3, 0}, light, square,
                                                     static_cast<int>(state.range(0)), seed++));
  }
}
BENCHMARK(BM_GroundTruth_SquarePoint)->Arg(16)->Arg(48);

void BM_Bake_Sphere3dAngleSorted32(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        bake_sphere3d(sphere3d_parameterization("angle-sorted"), {32, 32, 32}, PixelStorage::half));
  }
}
BENCHMARK(BM_Bake_Sphere3dAngleSorted32)->Unit(benchmark::kMillisecond);

// The 32^4 ama4d bakes: textured against disk, the target ratio (about 23x before the
// Green's-theorem measure), in both layouts (argument 0: light, 1: layout).
void BM_Bake_Ama4d32(benchmark::State& state) {
  const LightTexture texture = softbox_texture();
  const std::unique_ptr<LightShape> shape = make_light_shape(state.range(0) == 0   ? "disk"
                                                             : state.range(0) == 1 ? "rect"
                                                                                   : "textured",
                                                             &texture);
  const Ama4dLayout layout =
      state.range(1) == 0 ? Ama4dLayout::endpoints : Ama4dLayout::sector_triangle;
  for (auto _ : state) benchmark::DoNotOptimize(bake_ama4d(*shape, 32, PixelStorage::half, layout));
  state.SetLabel(shape->name() + " " + ama4d_layout_name(layout));
}
BENCHMARK(BM_Bake_Ama4d32)
    ->ArgsProduct({{0, 1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace wedge

BENCHMARK_MAIN();
