// Zipping collinear slivers out of a closed mesh: the faces of zero area that CAD
// tessellators leave at T-junctions (a vertex of one face lying on another face's edge,
// bridged by "cap" triangles whose three corners are collinear), and that edge flips
// cannot remove when caps are chained along one line.
#pragma once

#include <cstddef>

#include "formats/mesh_import.h"

namespace wedge::meshprep {

/// Removes every cluster of edge-connected zero-area faces whose corners are distinct and
/// collinear: the cluster's border runs along its line from one end to the other and back,
/// so the faces outside it along one run are split at the vertices of the other run (each
/// fanned from its corner off the line) and the two runs are stitched vertex for vertex.
/// Vertices keep their positions; no new vertex is made. Returns the number of zero-area
/// faces removed, with `mesh` still closed and consistently oriented, or 0 with `mesh`
/// unchanged when some cluster cannot be zipped (a needle, two coincident vertices; a
/// border that turns back on itself along the line; a split that would repeat an edge).
size_t zip_collinear_slivers(TriangleMesh& mesh);

}  // namespace wedge::meshprep
