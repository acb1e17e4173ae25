// The last step of a shadow proxy (docs/shadow-lod.md section 2): its vertices sink a
// little below the render surface, so that no shadow-volume cap ties with the lit render
// surface in the depth test.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "formats/mesh_import.h"
#include "meshprep/lod_tolerance.h"

namespace wedge::meshprep {

/// `proxy` with every vertex moved `depth` metres inward along its area-weighted normal,
/// rounded to float, except:
/// - the vertices flagged in `held` (one flag per vertex; the caller holds those whose
///   sinking would push a face over a render sample, as at a twisted saddle, where the
///   mean normal can point into the solid);
/// - vertices where one of their faces would move out: at a spike or a knife edge the
///   mean normal may face away from a face (cosine 0.1 or less).
TriangleMesh sunk(TriangleMesh proxy, double depth, const std::vector<bool>& held);

class DefectFinder;

/// A proxy sunk clear of the render surface, or the render samples the proxy covers
/// before it sinks (which only a lock and a new simplification can free).
struct SinkOutcome {
  std::optional<TriangleMesh> sunk;                   ///< set when the sink succeeded
  std::vector<std::array<double, 3>> covered_unsunk;  ///< else the samples already covered
};

/// `proxy` (sound but for covered samples, which this finds with `find_defects`) sunk
/// `depth` inward, each face keeping its facing towards every one of `lights`. A vertex
/// whose sinking covers a render sample is held in place and the proxy sunk again: at a
/// twisted saddle the mean normal can point into the solid, and the vertex, sunk along
/// it, pulls its faces over the render surface. After four tries the proxy is left
/// unsunk; a sample the unsunk proxy covers already ends the sink at once.
SinkOutcome sink_clear(const TriangleMesh& proxy, double depth, DefectFinder& find_defects,
                       const std::vector<LodLight>& lights);

}  // namespace wedge::meshprep
