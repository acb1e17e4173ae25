// `wedgeview bench`: every method on every coverage evaluation on one scene against a
// high-sample reference, charted as error against frame time (the speed-against-accuracy
// chart of the mission), with the data as CSV beside the PNG and the cost
// targets measured in the same run; and frame time against wedge count as the scene
// grows (thesis 4.5), original against per-loop.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "formats/shadow_asset.h"
#include "viewer/bench/report.h"
#include "viewer/camera.h"
#include "viewer/frame/metrics.h"
#include "viewer/render.h"

namespace wedge::viewer {

/// What the bench renders.
struct BenchOptions {
  int width = 320, height = 240;
  int frames = 10;           ///< timed frames per GPU method (median reported)
  int truth_samples = 4096;  ///< reference rays per pixel for the ground truth
  std::filesystem::path output;
  Camera camera;
  /// sphere3d or disk ama4d tables: each adds wedge-loop and wedge-batched runs with it.
  std::vector<std::filesystem::path> tables;
  /// The planar-light runs (viewer/bench/planar.h): their textured light's PNG bytes and
  /// name; empty leaves the textured runs out (the uniform rectangle still runs).
  std::vector<std::uint8_t> planar_texture_png;
  std::string planar_texture_name;
};

/// The bench row of a frame rendered with `render` and measured as `metrics` against the
/// truth: its method, kind, coverage marker ("own" for a method without --coverage),
/// sample count, timings, errors and counters, labelled with the method's name (a
/// variant's label and a planar light's series are the caller's).
BenchRun bench_row(const RenderOptions& render, const FrameResult& frame,
                   const ErrorMetrics& metrics);

/// Runs the speed-against-accuracy bench and writes `speed_vs_accuracy.csv` and `.png`
/// into `options.output`: every run on `asset`, then the planar-light runs
/// (viewer/bench/planar.h), each light its own series. Returns the report's size, runs
/// and targets (the renderer, skipped tables and growth rows are the caller's to fill).
/// Needs a current GL context.
BenchReport run_bench(const ShadowAsset& asset, const BenchOptions& options);

/// Renders the first 1, 2, 4 ... casters of `asset` (all its receivers each time) with
/// hard, wedge-thesis, wedge-loop and wedge-batched, and writes `frame_time_vs_wedges.csv`
/// and `.png` into `options.output`: thesis 4.5's table of the original algorithm against
/// the per-loop one as the wedge count grows. With `lod` (the same scene built with
/// `meshprep build --shadow-lod`), its prefixes are rendered with every penumbra-wedge
/// method too, each as the series lod_series(method) at its own wedge counts: where LOD
/// puts the same scene, in wedges and in shadow-pass time. Returns the rows, series by
/// series, each in growing caster counts.
std::vector<GrowthRow> run_growth_bench(const ShadowAsset& asset, const BenchOptions& options,
                                        const ShadowAsset* lod = nullptr);

/// LOD off against auto on the whole growth scene, from run_growth_bench's rows with a
/// `lod` scene: each penumbra-wedge method's largest prefix against its lod_series.
ShadowLodSummary shadow_lod_summary(const std::vector<GrowthRow>& growth);

/// The series name of run_growth_bench's LOD rows of `method`: "wedge-batched+lod".
inline std::string lod_series(std::string_view method) { return std::string(method) + "+lod"; }

}  // namespace wedge::viewer
