// `wedgeview bench`: every method on one scene against a high-sample reference, charted as
// error against frame time (the speed-against-accuracy chart of the mission), with the
// data as CSV beside the PNG.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "formats/shadow_asset.h"
#include "viewer/camera.h"

namespace wedge::viewer {

/// What the bench renders.
struct BenchOptions {
  int width = 320, height = 240;
  int frames = 5;            ///< timed frames per GPU method (median reported)
  int truth_samples = 1024;  ///< reference rays per pixel for the ground truth
  std::filesystem::path output;
  Camera camera;
  /// sphere3d tables: each adds a wedge-batched run with that table's coverage.
  std::vector<std::filesystem::path> tables;
};

/// Runs the bench and writes `speed_vs_accuracy.csv` and `.png` into `options.output`.
/// Returns the JSON report (one entry per method). Needs a current GL context.
nlohmann::json run_bench(const ShadowAsset& asset, const BenchOptions& options);

}  // namespace wedge::viewer
