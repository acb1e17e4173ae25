// The analyzer beside the builder (docs/architecture.md, after meshoptimizer): re-derives
// every table of an asset from its stored triangles and compares, and checks the
// invariants the shadow volume needs (closed, zero-area quads, tight tree nodes, and a
// shadow proxy that lies inside its render mesh).
#pragma once

#include <string>
#include <vector>

#include "formats/shadow_asset.h"

namespace wedge::meshprep {

/// The outcome of check_asset: empty `failures` means every check passed.
struct AssetCheck {
  std::vector<std::string> failures;
  size_t meshes = 0, quads = 0, loop_tables = 0;
};

/// Checks `asset` (see the file comment). Never throws for a readable asset.
AssetCheck check_asset(const ShadowAsset& asset);

}  // namespace wedge::meshprep
