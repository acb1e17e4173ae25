// The repair of the defects real exports have most, in linear time: faces wound against
// their neighbours and holes (an OBJ whose polygons were written in
// mixed order, a scan with a few dropped faces). CGAL's polygon-soup repair handles these
// too, but copies the mesh into a soup of per-polygon vectors and a halfedge mesh: about
// 2 KB and a second or more per million triangles, most of it zeroing fresh pages. Anything
// else (a non-manifold edge or vertex, a duplicate face, a face of zero area, a
// non-orientable part) is left to that repair.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "meshprep/repair.h"

namespace wedge::meshprep {

/// A search for the triangulation of a hole that is not planar: given its border
/// `ring` (points in border order) and, for each border edge (ring[i], ring[i + 1]), the
/// far corner of the face on it, triangles of ring indices in the border's own order, or
/// none when it finds none (repair.cpp runs CGAL's on short holes).
using HoleSearch = std::function<std::vector<std::array<std::uint32_t, 3>>(
    const std::vector<std::array<double, 3>>& ring,
    const std::vector<std::array<double, 3>>& third)>;

/// `input` repaired in linear time when its only defects are faces turned against their
/// neighbours and holes, else nothing:
/// - copies of one position are welded (mesh_import.h);
/// - each connected component (faces joined across manifold edges) is oriented
///   consistently by a breadth-first walk, turning its minority of faces;
/// - each hole's border, walked as CGAL walks a border cycle, gets the planar
///   triangulation (planar_hole.h), else what `search` finds, else a fan about its
///   centroid: the same steps, in the same order, as the CGAL repair;
/// - the result must be a sound closed 2-manifold (surface_check.h), and is then turned
///   outward component by component (solid_orientation.h).
/// The report counts what changed as repair_mesh's does.
std::optional<RepairResult> repair_linear(const TriangleMesh& input, const HoleSearch& search);

}  // namespace wedge::meshprep
