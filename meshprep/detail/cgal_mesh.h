// The CGAL types meshprep uses, and conversions between them and TriangleMesh. Included
// only by the few translation units that run CGAL (repair, checks, predicates), so the
// template-heavy headers stay out of the rest of the build.
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <vector>

#include "formats/mesh_import.h"

namespace wedge::meshprep {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

/// A polygon soup: CGAL's repair functions work on this before a halfedge mesh exists.
struct PolygonSoup {
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
};

/// The soup of `mesh`'s triangles over its positions.
PolygonSoup to_soup(const TriangleMesh& mesh);

/// `mesh` as a halfedge mesh (vertices and faces in the same order).
SurfaceMesh halfedge_mesh(const TriangleMesh& mesh);

/// The triangles of a (garbage-free) triangle Surface_mesh, vertices in index order.
TriangleMesh to_triangle_mesh(const SurfaceMesh& mesh);

}  // namespace wedge::meshprep
