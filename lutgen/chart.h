// `lutgen chart`: speed against accuracy, as PNG plots with their data as CSV beside them.
//  - error (max, RMS) against table bytes, per parameterization and table kind;
//  - error against CPU cost in ns per lookup: analytic ALU form, 3D table, 4D table;
//  - method error against cost per receiver point on the square-occluder scene;
//  - common-fused's error against its sample count where two casters overlap.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "formats/light_texture.h"

namespace wedge {

/// Chart settings.
struct ChartOptions {
  std::filesystem::path output = "out/charts";
  size_t verify_points = 100000;        ///< random points per table
  int strata = 48;                      ///< ground-truth samples per axis for the method chart
  std::optional<LightTexture> texture;  ///< adds the textured ama4d series when set
};

/// Writes error_vs_bytes.{csv,png}, error_vs_cost.{csv,png}, method_error_vs_cost.{csv,png}
/// and fused_error_vs_samples.{csv,png} into `options.output` and returns a JSON index of what was
/// written.
nlohmann::json write_charts(const ChartOptions& options);

}  // namespace wedge
