// Speed of meshprep's per-mesh work on an already closed 1M-triangle mesh (a 1000 x 500
// torus), measured with Google Benchmark (`make bench`). Read the results as ratios:
// adjacency against meshoptimizer's meshopt_generateAdjacencyIndexBuffer in the same
// run; the shadow-mesh + adjacency + loops pipeline as input triangles per second; shadow
// LOD's self-shadow rays against that pipeline; an asset's load time in its two layouts;
// soup repair as triangles per second at three sizes.
#include <benchmark/benchmark.h>
#include <meshoptimizer.h>

#include <array>
#include <filesystem>

#include "formats/adjacency.h"
#include "formats/shadow_asset.h"
#include "formats/shadow_mesh.h"
#include "meshprep/repair.h"
#include "meshprep/self_shadow.h"
#include "meshprep/silhouette.h"
#include "tests/fixtures/mesh_fixtures.h"

namespace wedge::meshprep {
namespace {

const TriangleMesh& million() {
  static const TriangleMesh mesh = testing::torus_mesh(10, 3, 1000, 500);
  return mesh;
}

void BM_Adjacency_Meshoptimizer_1M(benchmark::State& state) {
  const TriangleMesh& mesh = million();
  std::vector<float> positions;
  for (const auto& p : mesh.positions)
    positions.insert(positions.end(), {float(p[0]), float(p[1]), float(p[2])});
  std::vector<unsigned int> indices;
  for (const auto& t : mesh.triangles) indices.insert(indices.end(), t.begin(), t.end());
  std::vector<unsigned int> adjacency(indices.size() * 2);
  for (auto _ : state) {
    meshopt_generateAdjacencyIndexBuffer(adjacency.data(), indices.data(), indices.size(),
                                         positions.data(), mesh.positions.size(),
                                         sizeof(float) * 3);
    benchmark::DoNotOptimize(adjacency.data());
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(mesh.triangles.size()));
}
BENCHMARK(BM_Adjacency_Meshoptimizer_1M)->Unit(benchmark::kMillisecond);

void BM_Adjacency_Wedgebake_1M(benchmark::State& state) {
  const TriangleMesh& mesh = million();
  for (auto _ : state) benchmark::DoNotOptimize(build_adjacency(mesh, "torus"));
  state.SetItemsProcessed(state.iterations() * std::int64_t(mesh.triangles.size()));
}
BENCHMARK(BM_Adjacency_Wedgebake_1M)->Unit(benchmark::kMillisecond);

// The target: adjacency, shadow mesh and the loops for one light, one core.
void BM_ShadowMeshAdjacencyLoops_1M(benchmark::State& state) {
  const TriangleMesh& mesh = million();
  for (auto _ : state) {
    const Adjacency adjacency = build_adjacency(mesh, "torus");
    const ShadowMeshData shadow = build_shadow_mesh(mesh, adjacency);
    const Silhouette silhouette = find_silhouette(mesh, adjacency, {4, 30, 2});
    benchmark::DoNotOptimize(shadow.indices.data());
    benchmark::DoNotOptimize(silhouette.loops.data());
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(mesh.triangles.size()));
}
BENCHMARK(BM_ShadowMeshAdjacencyLoops_1M)->Unit(benchmark::kMillisecond);

void BM_ShadowMesh_1M(benchmark::State& state) {
  const TriangleMesh& mesh = million();
  const Adjacency adjacency = build_adjacency(mesh, "torus");
  for (auto _ : state) benchmark::DoNotOptimize(build_shadow_mesh(mesh, adjacency).indices.data());
  state.SetItemsProcessed(state.iterations() * std::int64_t(mesh.triangles.size()));
}
BENCHMARK(BM_ShadowMesh_1M)->Unit(benchmark::kMillisecond);

void BM_Silhouette_1M(benchmark::State& state) {
  const TriangleMesh& mesh = million();
  const Adjacency adjacency = build_adjacency(mesh, "torus");
  for (auto _ : state)
    benchmark::DoNotOptimize(find_silhouette(mesh, adjacency, {4, 30, 2}).loops.data());
  state.SetItemsProcessed(state.iterations() * std::int64_t(mesh.triangles.size()));
}
BENCHMARK(BM_Silhouette_1M)->Unit(benchmark::kMillisecond);

// Shadow LOD's self-shadow rays (docs/shadow-lod.md section 1) on the 1M torus under one
// light, read against BM_ShadowMeshAdjacencyLoops_1M, the plain build's tables of the same
// mesh: --shadow-lod auto's budget is 3x a plain build, and these rays are one part of it.
void BM_SelfShadowGaps_1M(benchmark::State& state) {
  const TriangleMesh& mesh = million();
  const std::vector<LodLight> lights = {{{4, 30, 2}, 0.5}};
  for (auto _ : state) benchmark::DoNotOptimize(self_shadow_gaps(mesh, lights).data());
  state.SetItemsProcessed(state.iterations() * std::int64_t(mesh.triangles.size()));
}
BENCHMARK(BM_SelfShadowGaps_1M)->Unit(benchmark::kMillisecond);

// Loading the 1M torus's asset from a file (the page cache warm): version 4, whose edge
// table and shadow mesh the reader derives from 18 MB, against version 3, which reads
// them stored in 180 MB. Read the two as a ratio: the derived layout's load time.
const std::filesystem::path& asset_file(ShadowMeshLayout layout) {
  static const std::array<std::filesystem::path, 2> files = [] {
    const TriangleMesh& mesh = million();
    ShadowAsset asset;
    AssetMesh caster;
    caster.name = "torus";
    for (const auto& p : mesh.positions) {
      caster.positions.push_back({float(p[0]), float(p[1]), float(p[2])});
      caster.bounds.add(p);
    }
    caster.triangles = mesh.triangles;
    Adjacency adjacency = build_adjacency(mesh, "torus");
    caster.shadow = build_shadow_mesh(mesh, adjacency);
    caster.edges = std::move(adjacency.edges);
    caster.face_edges = std::move(adjacency.face_edges);
    asset.tree.bounds = caster.bounds;
    asset.meshes.push_back(std::move(caster));
    const std::filesystem::path folder = std::filesystem::temp_directory_path();
    std::array<std::filesystem::path, 2> paths = {folder / "wedge_bench_derived.glb",
                                                  folder / "wedge_bench_stored.glb"};
    for (int k = 0; k < 2; ++k) {
      AssetWriteOptions options;
      options.layout = k == 0 ? ShadowMeshLayout::derived : ShadowMeshLayout::stored;
      write_shadow_asset(asset, paths[static_cast<size_t>(k)], options);
    }
    return paths;
  }();
  return files[layout == ShadowMeshLayout::derived ? 0 : 1];
}

void BM_ReadAsset(benchmark::State& state, ShadowMeshLayout layout) {
  const std::filesystem::path& file = asset_file(layout);
  for (auto _ : state) benchmark::DoNotOptimize(read_shadow_asset(file).meshes.data());
  state.SetItemsProcessed(state.iterations() * std::int64_t(million().triangles.size()));
  state.counters["fileBytes"] = double(std::filesystem::file_size(file));
}
BENCHMARK_CAPTURE(BM_ReadAsset, Derived_1M, ShadowMeshLayout::derived)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadAsset, Stored_1M, ShadowMeshLayout::stored)->Unit(benchmark::kMillisecond);

// Repair of unstructured soups: items per second should hold steady from 3k
// to 100k triangles; before nesting used a box tree it fell by 30x over that range.
void BM_RepairRandomSoup(benchmark::State& state) {
  const TriangleMesh soup = testing::random_soup(static_cast<size_t>(state.range(0)), 1);
  for (auto _ : state) benchmark::DoNotOptimize(repair_mesh(soup).mesh.triangles.data());
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_RepairRandomSoup)->Arg(3000)->Arg(30000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace wedge::meshprep
BENCHMARK_MAIN();
