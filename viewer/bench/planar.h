// The planar-light part of `wedgeview bench` (docs/scenes.md section 9): one box over a
// ground plane, the same view, under a sphere light, a uniform rectangle and a textured
// one of the same size and place. wedge-batched runs with the analytic term, the
// sector-triangle 4D table and the AAM03 endpoints table, each against a 1024-sample
// Embree reference of its own light; the targets (RMS, and the 4D table's wedge
// pass against the sphere light's) are measured in the same run.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "formats/shadow_asset.h"

namespace wedge::viewer {

/// The planar bench's scene: the box [-1, 1] x [1, 2] x [-1, 1] over a 16 m ground square
/// under `light` (effective range 40 m), with the box's loops from the light's centre.
ShadowAsset planar_bench_scene(AssetLight light);

/// The planar bench's rectangle: 1.2 x 0.8 m, centred at (0.3, 5, 0.2) over the box's top
/// (so one silhouette serves all of it), emitting down (u = x, v = -z); textured by the
/// PNG bytes `png`, called `name`, unless `png` is empty.
AssetLight planar_bench_panel(const std::vector<std::uint8_t>& png, const std::string& name);

/// One planar bench run, as a row of the bench's chart and report.
struct PlanarBenchRow {
  std::string label;     ///< e.g. "wedge-batched softbox sector-triangle-31"
  std::string series;    ///< the chart's colour: "wedge-batched (sphere)", "(rect)", "(softbox)"
  std::string coverage;  ///< the chart's marker
  double frame_ms = 0, shadow_ms = 0, rms = 0, max = 0, share_over_0_05 = 0;
  size_t draw_calls = 0, wedges = 0;
};

/// Runs the planar bench at `width` x `height` with `frames` timed frames per run. The
/// textured light uses `texture_png` (a PNG's bytes, called `texture_name`); when it is
/// empty the textured runs are left out. Fills `rows` and returns the targets:
/// {"rms": per light and coverage, "limit": 0.02}, {"wedgePassWith4dTable": ratio to the
/// sphere light's, "limit": 1.5}. Needs a current GL context.
nlohmann::json run_planar_bench(int width, int height, int frames,
                                const std::vector<std::uint8_t>& texture_png,
                                const std::string& texture_name, std::vector<PlanarBenchRow>& rows);

/// The planar targets that `targets` (run_planar_bench's) misses, as "what: measured
/// against limit".
std::vector<std::string> missed_planar_targets(const nlohmann::json& targets);

}  // namespace wedge::viewer
