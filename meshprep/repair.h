// Repair of imported casters into closed, consistently and outward-oriented 2-manifolds
// with CGAL's Polygon Mesh Processing (thesis 3.3.3: the vertex-shader shadow volume needs
// a closed mesh in which every edge joins exactly two triangles).
#pragma once

#include <cstddef>
#include <string>

#include "formats/mesh_import.h"

namespace wedge::meshprep {

struct SolidOrientation;  // detail/solid_orientation.h

/// What each repair step changed, as counts (zero everywhere for a mesh that was sound).
struct RepairReport {
  size_t points_merged = 0;        ///< repair_polygon_soup: duplicate points merged
  size_t polygons_removed = 0;     ///< repair_polygon_soup: degenerate or duplicate polygons
  size_t polygons_reoriented = 0;  ///< orient_polygon_soup: polygons turned to agree
  size_t points_split = 0;         ///< orient_polygon_soup: points duplicated at non-manifold edges
  size_t border_edges_stitched = 0;        ///< stitch_borders: pairs of border halfedges merged
  size_t non_manifold_vertices_split = 0;  ///< duplicate_non_manifold_vertices
  size_t degenerate_faces_removed = 0;     ///< remove_degenerate_faces
  size_t holes_filled = 0;                 ///< planar CDT (planar_hole.h), else CGAL's cubic search
  size_t holes_fanned = 0;                 ///< holes neither of those filled: centroid fans
  size_t hole_triangles_added = 0;
  double hole_area_added = 0;        ///< square metres of the patches of filled holes
  size_t holes_unfilled = 0;         ///< boundary loops that even a fan could not close
  size_t faces_flipped_outward = 0;  ///< components turned outward (solid_orientation.h)

  /// The number of changes made, over all steps.
  size_t total() const;
  /// The non-zero counts in words ("1 holes filled, 12 faces turned outward"); empty
  /// when nothing changed.
  std::string describe() const;
  /// True when any step changed the mesh or found a hole it could not fill.
  bool changed() const { return total() > 0 || holes_unfilled > 0; }
};

/// A repaired mesh with its report.
struct RepairResult {
  TriangleMesh mesh;
  RepairReport report;
};

/// Runs every repair step on `input` and returns the result, closed when the holes could
/// be filled. Never throws for a repairable mesh; the caller verifies the result.
RepairResult repair_mesh(const TriangleMesh& input);

/// The faces of `mesh` whose area is exactly zero in its own coordinates (zero_area).
size_t zero_area_face_count(const TriangleMesh& mesh);

/// Removes the faces of zero area that `mesh` has as its positions stand (the floats an
/// asset stores: a sliver whose apex rounds onto its base's line, a needle whose two
/// vertices round together, a CAD T-junction's caps): CGAL's remove_degenerate_faces
/// flips a cap's base away and collapses a needle's short edge, and chains of caps along
/// one line are zipped (sliver_zip.h), all onto existing vertices, so every face keeps a
/// normal for the shadow volume's extrusion (thesis 3.3.3). Returns the number of
/// zero-area faces removed, with `mesh` left closed and free of them, or 0 with `mesh`
/// unchanged when they cannot all be removed. The caller rounds the result to floats
/// again (a collapse may keep a vertex's double position) and checks it.
size_t remove_zero_area_faces(TriangleMesh& mesh);

/// `input` as a sheet to thicken (sheet_slab.h): points merged, duplicate faces (a
/// double-sided card's two copies) made one, faces oriented consistently, non-manifold
/// edges and vertices split apart, borders stitched, and degenerate faces removed (flipped
/// or collapsed away where CGAL can, dropped where it cannot: a line casts nothing). Its
/// borders stay open. Empty when nothing with area is left.
TriangleMesh oriented_sheet(const TriangleMesh& input);

/// The outcome of the checks a shadow mesh needs (docs/architecture.md, CGAL's PMP).
struct ClosureCheck {
  bool polygon_mesh = false;  ///< the triangles form a valid halfedge mesh
  bool closed = false;        ///< CGAL::is_closed
  size_t boundary_edges = 0;  ///< edges with one face
  /// Every component outward by enclosed volume and nesting (solid_orientation.h): what
  /// CGAL's does_bound_a_volume decides, but also sound for self-intersecting parts.
  bool bounds_volume = false;
  size_t components = 0;       ///< connected components, when closed
  size_t flat_components = 0;  ///< of which enclose no volume (SolidComponent::flat)
  /// False when nesting went past its budget (SolidOrientation::nesting_tested).
  bool nesting_tested = true;
  double volume = 0;              ///< the solid's volume in cubic metres, when closed
  double area = 0;                ///< the surface's area in square metres, when closed
  size_t self_intersections = 0;  ///< face pairs, when asked for
};

/// Checks `mesh` in linear time (surface_check.h, solid_orientation.h): the checks that
/// build runs on what it stores and `meshprep check` runs on what it reads. Self-
/// intersections are counted, with CGAL, only when `check_self_intersections` is set
/// (they cost a box-intersection pass).
/// With `orientation`, the analysis the check made of a closed mesh is kept there.
ClosureCheck check_closure(const TriangleMesh& mesh, bool check_self_intersections,
                           SolidOrientation* orientation = nullptr);

/// The shells of a closed, outward `mesh` that lie wholly inside another of its shells:
/// nested by the generalized winding number (detail/solid_orientation.h, every sample
/// point inside) and crossing no face of any other shell (CGAL's exact triangle
/// intersection tests, over a box-intersection pass). Such a shell (a part sealed inside
/// another, a cavity's wall) casts nothing that the shell around it does not: every ray
/// from outside to it meets the outer shell first. `orientation` is the mesh's analysis
/// (check_closure keeps it). Returns the faces of those shells, in order, and their count
/// in `shells`; none when the nesting tests ran out of budget.
std::vector<std::uint32_t> enclosed_shell_faces(const TriangleMesh& mesh,
                                                const SolidOrientation& orientation,
                                                size_t& shells);

/// CGAL's own verdicts on a mesh, the independent check the tests hold check_closure to.
struct CgalClosure {
  bool polygon_mesh = false;     ///< is_polygon_soup_a_polygon_mesh
  bool closed = false;           ///< is_closed
  bool self_intersects = false;  ///< does_self_intersect, when closed
  /// does_bound_a_volume, when closed and free of self-intersections (its precondition).
  bool bounds_volume = false;
};

/// Runs CGAL's checks on `mesh`.
CgalClosure check_closure_with_cgal(const TriangleMesh& mesh);

}  // namespace wedge::meshprep
