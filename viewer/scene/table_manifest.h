// A `lutgen fit --for` manifest (docs/tables.md section 6) read for the viewer: the tables
// a scene's lights need, each for the lights it serves.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "viewer/scene/coverage_table.h"

namespace wedge::viewer {

/// Whether `folder` holds a manifest, tables.json.
bool has_table_manifest(const std::filesystem::path& folder);

/// The tables that `folder`/tables.json names, loaded (a GL context must be current), in
/// its order; an `exact` entry gives the texels of `asset`'s light with that texture.
/// Throws InputError naming the manifest when it does not parse or lists no table, naming
/// the table when one is missing or does not load, and naming the texture when an exact
/// entry's is no light's of `asset`.
std::vector<std::unique_ptr<CoverageTable>> read_table_manifest(const std::filesystem::path& folder,
                                                                const ShadowAsset& asset);

}  // namespace wedge::viewer
