// `wedgeview bench`: every method on every coverage evaluation on one scene against a
// high-sample reference, charted as error against frame time (the speed-against-accuracy
// chart of the mission), with the data as CSV beside the PNG and the cost
// targets measured in the same run; and frame time against wedge count as the scene
// grows (thesis 4.5), original against per-loop.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "formats/shadow_asset.h"
#include "viewer/bench/limits.h"
#include "viewer/camera.h"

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

/// wedge-batched's speed-ups over one reference run. The reference starts from the
/// positions of the GL geometry pass, so the two consistent ratios either leave that
/// pass out on both sides or count it on both.
struct ReferenceSpeedup {
  double shadow_work = 0;  ///< tracing time over the wedge method's shadow pass
  double whole_frame = 0;  ///< (tracing + geometry pass) over the wedge method's frame
};

/// The speed-ups of a method whose frame takes `frame_ms`, of which `shadow_ms` is its
/// shadow pass (the rest, clamped at 0, is the geometry pass), over a reference whose
/// tracing took `tracing_ms`. whole_frame always lies between 1 and shadow_work.
ReferenceSpeedup reference_speedup(double frame_ms, double shadow_ms, double tracing_ms);

/// The cost targets that `targets` (run_bench's "targets") misses, each as "what:
/// measured against limit": the wedge pass at most `limit` (3x) the hard pass, and
/// wedge-batched at least `limit` (100x) faster than the reference at equal error, in
/// shadow work and in whole frames (the interpolated equal-error point, else the series
/// run; nothing to
/// compare when wedge-batched is more accurate than every reference run); and the
/// planar-light targets, when "planarLights" is there.
std::vector<std::string> missed_bench_targets(const nlohmann::json& targets);

/// The reference at RMS `target`, read off the error curve of `runs` (run_bench's rows;
/// the reference series steps by 4x in samples): between the two series runs that bracket
/// that error, the sample count where log RMS, interpolated linearly in log samples, meets
/// it, and the tracing time there, interpolated linearly in samples. {"samples", "rms",
/// "tracingMilliseconds", "interpolated": {"between", "how"}}, or {"skipped": why} when no
/// two series runs bracket the error.
nlohmann::json reference_at_error(const nlohmann::json& runs, double target);

/// The reference at wedge-batched's error (reference_at_error), with wedge-batched's
/// speed-ups over its tracing time.
nlohmann::json reference_at_equal_error(const nlohmann::json& runs);

/// Runs the speed-against-accuracy bench and writes `speed_vs_accuracy.csv` and `.png`
/// into `options.output`: every run on `asset`, then the planar-light runs
/// (viewer/bench/planar.h), each light its own series. Returns the JSON report: one entry
/// per run, and the targets (wedge pass against hard pass, wedge-batched against the
/// reference at equal error, and "planarLights").
/// Needs a current GL context.
nlohmann::json run_bench(const ShadowAsset& asset, const BenchOptions& options);

/// Renders the first 1, 2, 4 ... casters of `asset` (all its receivers each time) with
/// hard, wedge-thesis, wedge-loop and wedge-batched, and writes `frame_time_vs_wedges.csv`
/// and `.png` into `options.output`: thesis 4.5's table of the original algorithm against
/// the per-loop one as the wedge count grows. With `lod` (the same scene built with
/// `meshprep build --shadow-lod`), its prefixes are rendered with every penumbra-wedge
/// method too, each as the series lod_series(method) at its own wedge counts: where LOD
/// puts the same scene, in wedges and in shadow-pass time. Returns the JSON rows.
nlohmann::json run_growth_bench(const ShadowAsset& asset, const BenchOptions& options,
                                const ShadowAsset* lod = nullptr);

/// The series name of run_growth_bench's LOD rows of `method`: "wedge-batched+lod".
inline std::string lod_series(std::string_view method) { return std::string(method) + "+lod"; }

}  // namespace wedge::viewer
