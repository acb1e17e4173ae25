// The last step of a shadow proxy (docs/shadow-lod.md section 2): its vertices sink a
// little below the render surface, so that no shadow-volume cap ties with the lit render
// surface in the depth test.
#pragma once

#include <vector>

#include "formats/mesh_import.h"

namespace wedge::meshprep {

/// `proxy` with every vertex moved `depth` metres inward along its area-weighted normal,
/// rounded to float, except:
/// - the vertices flagged in `held` (one flag per vertex; the caller holds those whose
///   sinking would push a face over a render sample, as at a twisted saddle, where the
///   mean normal can point into the solid);
/// - vertices where one of their faces would move out: at a spike or a knife edge the
///   mean normal may face away from a face (cosine 0.1 or less).
TriangleMesh sunk(TriangleMesh proxy, double depth, const std::vector<bool>& held);

}  // namespace wedge::meshprep
