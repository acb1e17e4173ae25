// A `lutgen fit --for` manifest (docs/tables.md section 6) read for the viewer: the tables
// a scene's lights need, each for the lights it serves.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "viewer/coverage_table.h"

namespace wedge::viewer {

/// Whether `folder` holds a manifest, tables.json.
bool has_table_manifest(const std::filesystem::path& folder);

/// The tables that `folder`/tables.json names, loaded (a GL context must be current), in
/// its order. Throws InputError naming the manifest when it does not parse or lists no
/// table, and naming the table when one is missing or does not load.
std::vector<std::unique_ptr<CoverageTable>> read_table_manifest(
    const std::filesystem::path& folder);

}  // namespace wedge::viewer
