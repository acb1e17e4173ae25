// `lutgen compare`: every method against ray-traced ground truth on one scene
// (docs/scenes.md section 7), with per-method error statistics and per-point CSV.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lutgen/error_stats.h"
#include "lutgen/ground_truth.h"
#include "lutgen/methods.h"
#include "lutgen/planar_methods.h"

namespace wedge {

/// The methods compared: common/thesis x exact/alu/each table, owning their edge terms.
struct MethodSet {
  std::vector<std::unique_ptr<EdgeTerm>> terms;
  std::vector<CoverageEstimator> methods;
};

/// Builds common-exact, thesis-exact, common-alu, thesis-alu, common-solid,
/// thesis-solid, common-solid-alu, thesis-solid-alu, then common-<stem> and
/// thesis-<stem> for each table file, then common-union (the exact union of the loops
/// with the exact term). Throws InputError for an unusable table.
MethodSet build_method_set(const std::vector<std::filesystem::path>& table_files);

/// Appends `common-fused` with `fused_samples` samples (lutgen/fused_coverage.h), prepared
/// for `scene`, which must outlive `methods`.
void add_fused_method(std::vector<ComparedMethod>& methods, const Scene& scene, int fused_samples);

/// The compare columns for a sphere-light scene: `set`'s methods (which must outlive the
/// result), then `common-fused` (add_fused_method).
std::vector<ComparedMethod> sphere_light_methods(const Scene& scene, const MethodSet& set,
                                                 int fused_samples);

/// Per-method errors against the truth.
struct MethodErrors {
  std::string name;
  ErrorStats all;       ///< over every receiver point
  ErrorStats penumbra;  ///< over points with 0.001 < truth < 0.999 (docs/accuracy.md)
};

/// All results of one comparison.
struct CompareResult {
  std::vector<glm::dvec3> points;
  std::vector<VisibilityEstimate> truth;
  std::vector<std::string> method_names;
  std::vector<std::vector<double>> values;  ///< values[method][point]
  std::vector<MethodErrors> errors;
  size_t penumbra_points = 0;
  double mean_truth_stderr = 0;  ///< over penumbra points
  int samples_per_point = 0;

  /// The per-point CSV: x,y,z,truth,truth_stderr, then one column per method.
  std::string csv() const;
  /// Summary as stable JSON.
  nlohmann::json to_json() const;
  /// A table for a terminal.
  std::string to_text() const;
};

/// Evaluates every method and the truth at every receiver: strata x strata cone samples
/// for a sphere light, strata x strata stratified, texture-weighted samples of the area
/// for a planar one. Parallel over points; results do not depend on the thread count.
CompareResult run_compare(const Scene& scene, const std::vector<ComparedMethod>& methods,
                          int strata);

/// The same for sphere-light estimators.
CompareResult run_compare(const Scene& scene, const std::vector<CoverageEstimator>& methods,
                          int strata);

}  // namespace wedge
