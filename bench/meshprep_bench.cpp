// Speed of meshprep's per-mesh work on an already closed 1M-triangle mesh (a 1000 x 500
// torus), measured with Google Benchmark (`make bench`). Read the results as ratios:
// adjacency against meshoptimizer's meshopt_generateAdjacencyIndexBuffer in the same
// run; the shadow-mesh + adjacency + loops pipeline as input triangles per second; shadow
// LOD's self-shadow rays against that pipeline; soup repair as triangles per second at
// three sizes.
#include <benchmark/benchmark.h>
#include <meshoptimizer.h>

#include "meshprep/adjacency.h"
#include "meshprep/repair.h"
#include "meshprep/self_shadow.h"
#include "meshprep/shadow_mesh.h"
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
