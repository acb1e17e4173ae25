// `meshprep build --ground`: a receiver plane under a scene that has nothing to cast on
// (a single model), sized to catch the shadows of its lights.
#pragma once

#include <string>
#include <vector>

#include "formats/scene_import.h"

namespace wedge::meshprep {

/// A horizontal receiver (casts_shadows false) facing +Y, glTF's up, just below the lowest
/// point of `meshes` (1e-4 of their box's diagonal, so resting faces do not z-fight with
/// it). It covers the meshes' footprint and, for each light above them, the projection
/// of their box from that light grown by the light's radius (the outer penumbra), with a margin
/// of a quarter of its side; a light no higher than the meshes' top casts shadows to the horizon,
/// so the plane is cut at 10 box diagonals from the centre (and at each light's range). `name`
/// names the mesh. `meshes` must hold at least one triangle.
ImportedMesh ground_plane(const std::vector<ImportedMesh>& meshes,
                          const std::vector<ImportedLight>& lights, const std::string& name);

}  // namespace wedge::meshprep
