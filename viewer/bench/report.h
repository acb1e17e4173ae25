// `wedgeview bench`'s report as data: every run of the speed-against-accuracy chart, the
// targets measured in the same run, the growth rows and the shadow-LOD comparison.
// run_bench, run_planar_bench and run_growth_bench fill it; missed_bench_targets and the
// CLI's summary (viewer/bench/report_text.h) read it; to_json writes it, and is the one
// place where the report's JSON fields are named. The limits are viewer/bench/limits.h's.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "viewer/frame/metrics.h"

namespace wedge::viewer {

/// A measurement that can be missing: `value`, or else `skipped`, which says why.
template <class Value>
struct Measured {
  std::optional<Value> value;
  std::string skipped;
};

/// One timed run: a row of the speed-against-accuracy chart and of the report's "runs".
struct BenchRun {
  std::string label;     ///< "wedge-batched sphere3d_thesis_32", "reference-16", ...
  std::string kind;      ///< method_kind of its method: "gpu" or "reference"
  std::string method;    ///< its registry method's name
  std::string light;     ///< the planar bench's series, "wedge-batched(rect)"; else empty
  std::string coverage;  ///< the chart's marker: "analytic", "solid", a table, or "own"
  int samples = 0;       ///< rays per pixel of a reference run; light samples of wedge-fused
  Spread frame_ms;       ///< whole frames, over the timed frames
  std::optional<Spread> shadow_pass_ms;          ///< the shadow pass alone, for GPU runs
  double rms = 0, max = 0, share_over_0_05 = 0;  ///< against the truth (ErrorMetrics)
  size_t draw_calls = 0, wedges = 0;
  /// The chart's colour: a planar bench run's light series, else its method.
  const std::string& series() const { return light.empty() ? method : light; }
};

/// A point on the reference's error curve (reference_at_error): its interpolated sample
/// count and tracing time at an RMS, between the two series runs that bracket it.
struct ReferencePoint {
  double samples = 0, rms = 0, tracing_ms = 0;
  std::array<std::string, 2> between;  ///< the labels of the bracketing series runs
};

/// wedge-batched's speed-ups over one reference run. The reference starts from the
/// positions of the GL geometry pass, so the two consistent ratios either leave that
/// pass out on both sides or count it on both.
struct ReferenceSpeedup {
  double shadow_work = 0;  ///< tracing time over the wedge method's shadow pass
  double whole_frame = 0;  ///< (tracing + geometry pass) over the wedge method's frame
};

/// wedge-batched against one reference: a series run, or the point on the error curve.
struct ReferenceComparison {
  std::string reference;  ///< "reference-256", "reference at wedge-batched's error"
  double samples = 0, rms = 0, tracing_ms = 0;
  ReferenceSpeedup speedup;
  /// The bracketing series runs, for a point read off the error curve.
  std::optional<std::array<std::string, 2>> interpolated_between;
};

/// wedge-batched's shadow pass over the hard pass (limit kWedgePassOverHardPassLimit).
struct HardPassTarget {
  double hard_pass_ms = 0, wedge_pass_ms = 0;  ///< medians
  double ratio() const { return wedge_pass_ms / hard_pass_ms; }
};

/// wedge-batched against the reference at no larger error (limit kReferenceSpeedupLimit).
struct ReferenceTarget {
  double batched_rms = 0, batched_frame_ms = 0, batched_shadow_ms = 0;
  /// The cheapest series run with no larger error; none when wedge-batched is more
  /// accurate than every one.
  std::optional<ReferenceComparison> series;
  /// The reference at wedge-batched's own error (reference_at_equal_error).
  Measured<ReferenceComparison> equal_error;
  /// The comparison that decides the target: the equal-error point, else the series run,
  /// else none.
  const ReferenceComparison* deciding() const {
    if (equal_error.value) return &*equal_error.value;
    return series ? &*series : nullptr;
  }
};

/// wedge-fused at one light sample count against wedge-batched.
struct FusedSampleRow {
  int samples = 0;
  double rms = 0, shadow_pass_ms = 0;
  double pass_over_batched = 0;           ///< frame by frame in pairs: the target's figure
  double pass_over_batched_separate = 0;  ///< between the two separate runs
  double rms_over_batched = 0;            ///< wedge-fused's RMS minus wedge-batched's
  /// The reference at this row's error, with its tracing time over this shadow pass;
  /// none when no two series runs bracket the error.
  std::optional<ReferencePoint> reference;
  double reference_speedup = 0;
};

/// wedge-fused's targets (kFusedPassOverBatchedLimit, kFusedRmsRiseLimit,
/// kFusedReferenceSpeedupLimit), measured at every bench sample count; the default
/// sample count's row decides.
struct FusedTargets {
  double batched_shadow_pass_ms = 0, batched_rms = 0;
  std::vector<FusedSampleRow> by_samples;
  int default_samples = 0;
};

/// The planar-light targets (viewer/bench/planar.h).
struct PlanarTargets {
  /// RMS by light name and coverage (limit kPlanarRmsLimit for every rectangle's
  /// coverage but the endpoints tables).
  std::map<std::string, std::map<std::string, double>> rms;
  /// The last light's wedge pass with its sector-triangle table over the sphere light's
  /// (limit kPlanarTablePassLimit).
  struct TablePass {
    std::string light;
    double table_ms = 0, sphere_ms = 0;
    double ratio = 0;               ///< frame by frame in pairs: the target's figure
    double ratio_between_runs = 0;  ///< between the two separate runs
  } table_pass;
  /// The last light's own analytic E over its sector-triangle table, in pairs.
  struct AnalyticPass {
    std::string light, coverage;
    double ratio = 0;
  } analytic_pass;
};

/// Every target of one bench run.
struct BenchTargets {
  HardPassTarget hard_pass;
  ReferenceTarget reference;
  PlanarTargets planar;
  FusedTargets fused;
};

/// One point of the growth chart: a method on the first `casters` casters.
struct GrowthRow {
  std::string method;  ///< a GPU method, or lod_series of one
  size_t casters = 0, wedges = 0, draw_calls = 0;
  double frame_ms = 0, shadow_pass_ms = 0;  ///< medians
};

/// LOD off against auto for one method, on the growth scene's largest caster count.
struct LodComparison {
  std::string method;
  GrowthRow off, on;
  /// How many times fewer wedges auto leaves (auto's count taken as at least 1).
  double wedges_off_over_auto() const {
    return double(off.wedges) / std::max(1.0, double(on.wedges));
  }
  /// How many times faster auto's shadow pass is.
  double shadow_pass_off_over_auto() const { return off.shadow_pass_ms / on.shadow_pass_ms; }
};

/// LOD off against auto for the bench's target method, and for every penumbra-wedge
/// method (limit kLodWedgesTarget).
struct ShadowLodSummary {
  LodComparison target;
  std::vector<LodComparison> methods;
};

/// A table that `--tables` held but no light can use.
struct SkippedTable {
  std::string file, reason;
};

/// The whole report of `wedgeview bench`.
struct BenchReport {
  int truth_samples = 0, width = 0, height = 0;
  std::string renderer;  ///< the GL renderer string
  std::vector<BenchRun> runs;
  BenchTargets targets;
  std::vector<SkippedTable> skipped_tables;
  std::vector<GrowthRow> growth;
  std::optional<ShadowLodSummary> shadow_lod;  ///< with a --growth-lod scene
};

/// The report as JSON. Timings are in milliseconds, as fields named "...Milliseconds";
/// each target carries its limit; an optional part that is missing is left out, and an
/// equal-error point that could not be read is {"skipped": why}.
nlohmann::json to_json(const BenchReport& report);

/// The cost targets that `targets` misses, each as "what: measured against limit": the
/// wedge pass at most kWedgePassOverHardPassLimit the hard pass; wedge-batched at least
/// kReferenceSpeedupLimit faster than the reference at equal error, in shadow work and in
/// whole frames (ReferenceTarget::deciding; nothing to compare when wedge-batched is more
/// accurate than every reference run); wedge-fused's default row within its cost and RMS
/// limits; and the planar-light targets.
std::vector<std::string> missed_bench_targets(const BenchTargets& targets);

}  // namespace wedge::viewer
