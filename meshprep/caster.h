// One caster through the pipeline: repair (or refusal), verification, adjacency and the
// shadow mesh, with a report of every step.
#pragma once

#include <string>
#include <vector>

#include "formats/shadow_asset.h"
#include "meshprep/repair.h"

namespace wedge::meshprep {

/// How strictly casters are treated (the meshprep build flags).
struct CasterOptions {
  bool repair = true;                     ///< false: --no-repair, fail instead
  bool strict = false;                    ///< --strict: fail when any repair would be needed
  bool allow_open = false;                ///< --allow-open: keep meshes that cannot be closed
  bool check_self_intersections = false;  ///< --check-self-intersections
};

/// What happened to one caster.
struct CasterReport {
  std::string name;
  size_t triangles_in = 0;
  RepairReport repairs;
  ClosureCheck check;
  size_t shadow_triangles = 0, shadow_vertices = 0, edges = 0;
  std::vector<std::string> warnings;
};

/// Runs a caster through repair, verification, adjacency and shadow-mesh building.
/// Throws InputError (exit 2) naming the mesh and the reason when it cannot be closed
/// (unless allow_open), when --strict or --no-repair finds a defect, or when
/// self-intersections remain and were asked about. Fills `report` as it goes.
AssetMesh prepare_caster(const std::string& name, const TriangleMesh& input,
                         const CasterOptions& options, CasterReport& report);

}  // namespace wedge::meshprep
