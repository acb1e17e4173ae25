// Linear-time checks of a triangle mesh's surface: which edges are borders, non-manifold
// or inconsistently oriented, which vertices are non-manifold, which faces degenerate.
// They decide whether a mesh is already a closed, consistently oriented 2-manifold, in
// which case the CGAL repair (whose soup and halfedge copies cost about 2 KB and several
// seconds per million triangles) has nothing to do and is skipped.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "formats/mesh_import.h"

namespace wedge::meshprep {

/// The counts of each kind of defect (all zero for a closed, oriented 2-manifold without
/// degenerate faces).
struct SurfaceDefects {
  size_t boundary_edges = 0;         ///< edges with one face
  size_t non_manifold_edges = 0;     ///< edges with three or more faces
  size_t inconsistent_edges = 0;     ///< edges whose two faces run them the same way
  size_t non_manifold_vertices = 0;  ///< vertices whose faces form more than one fan
  size_t repeated_index_faces = 0;   ///< faces that name one vertex twice
  size_t zero_area_faces = 0;        ///< faces of exactly zero area (double arithmetic)

  /// A valid halfedge mesh: no non-manifold edge or vertex, no inconsistent edge, no
  /// face with a repeated vertex (what CGAL's is_polygon_soup_a_polygon_mesh checks).
  bool polygon_mesh() const {
    return non_manifold_edges == 0 && inconsistent_edges == 0 && non_manifold_vertices == 0 &&
           repeated_index_faces == 0;
  }
  /// A closed polygon mesh with no degenerate face: nothing for repair to do.
  bool sound() const { return polygon_mesh() && boundary_edges == 0 && zero_area_faces == 0; }
};

/// True when face `t` of `mesh` has exactly zero area in double arithmetic.
bool zero_area(const TriangleMesh& mesh, const std::array<std::uint32_t, 3>& t);

/// Checks `mesh` in time and memory linear in its size. Vertex fans are only counted
/// when every edge has at most two faces.
SurfaceDefects check_surface(const TriangleMesh& mesh);

}  // namespace wedge::meshprep
