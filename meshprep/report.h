// The reports of meshprep: the per-mesh summary of `build` (text and JSON) and the
// description of an asset for `info`.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>

#include "formats/shadow_asset.h"
#include "meshprep/scene_build.h"

namespace wedge::meshprep {

/// Sizes measured around a build, for the memory and size figures of the report.
struct BuildFigures {
  size_t asset_bytes = 0;
  size_t peak_memory_bytes = 0;  ///< the process's peak resident set so far
};

/// The JSON summary of one scene (stable key order).
nlohmann::json scene_report_json(const SceneReport& report, const BuildFigures& figures);

/// The human summary: one line per mesh with triangles in, repairs, shadow triangles,
/// edges and loops per light, then the tree depth. `verbose` adds each repair step's
/// counts and each loop table's convex loops.
void print_scene_summary(std::FILE* out, const SceneReport& report, const BuildFigures& figures,
                         bool verbose);

/// The JSON description of an asset (`meshprep info`).
nlohmann::json asset_info_json(const ShadowAsset& asset);

/// The direction a rectangle light emits towards, -(u x v), a unit vector.
std::array<double, 3> emission_direction(const AssetLight& light);

/// The process's peak resident memory in bytes (getrusage).
size_t peak_memory_bytes();

}  // namespace wedge::meshprep
