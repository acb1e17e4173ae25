// The planar-light part of `wedgeview bench` (docs/scenes.md section 9): one box over a
// ground plane, the same view, under a sphere light, a uniform rectangle and a textured
// one of the same size and place. wedge-batched runs with the analytic term, the
// sector-triangle 4D table and the AAM03 endpoints table, each against a 1024-sample
// Embree reference of its own light; the targets (RMS, and the 4D table's wedge
// pass against the sphere light's) are measured in the same run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "formats/shadow_asset.h"
#include "viewer/bench/report.h"

namespace wedge::viewer {

/// The planar bench's scene: the box [-1, 1] x [1, 2] x [-1, 1] over a 16 m ground square
/// under `light` (effective range 40 m), with the box's loops from the light's centre.
ShadowAsset planar_bench_scene(AssetLight light);

/// The planar bench's rectangle: 1.2 x 0.8 m, centred at (0.3, 5, 0.2) over the box's top
/// (so one silhouette serves all of it), emitting down (u = x, v = -z); textured by the
/// PNG bytes `png`, called `name`, unless `png` is empty.
AssetLight planar_bench_panel(const std::vector<std::uint8_t>& png, const std::string& name);

/// Runs the planar bench at `width` x `height` with `frames` timed frames per run. The
/// textured light uses `texture_png` (a PNG's bytes, called `texture_name`); when it is
/// empty the textured runs are left out. Appends a row per light and coverage to `rows`
/// (each with its light's series in BenchRun::light) and returns the targets: the RMS per
/// light and coverage, and the wedge pass with the 4D table against the sphere light's.
/// Needs a current GL context.
PlanarTargets run_planar_bench(int width, int height, int frames,
                               const std::vector<std::uint8_t>& texture_png,
                               const std::string& texture_name, std::vector<BenchRun>& rows);

}  // namespace wedge::viewer
