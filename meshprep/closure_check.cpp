#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include "meshprep/detail/cgal_mesh.h"
#include "meshprep/detail/solid_orientation.h"
#include "meshprep/detail/surface_check.h"
#include "meshprep/repair.h"

namespace wedge::meshprep {

namespace PMP = CGAL::Polygon_mesh_processing;

ClosureCheck check_closure(const TriangleMesh& input, bool check_self_intersections) {
  ClosureCheck check;
  const SurfaceDefects defects = check_surface(input);
  check.boundary_edges = defects.boundary_edges;
  if (!defects.polygon_mesh()) return check;
  check.polygon_mesh = true;
  check.closed = defects.boundary_edges == 0;
  if (check.closed) {
    const SolidOrientation orientation = analyze_orientation(input);
    check.bounds_volume = orientation.outward();
    check.components = orientation.components.size();
    check.nesting_tested = orientation.nesting_tested;
    for (const SolidComponent& component : orientation.components)
      check.flat_components += component.flat ? 1 : 0;
    check.volume = orientation.volume;
    check.area = orientation.area;
  }
  if (check_self_intersections) {
    const SurfaceMesh mesh = halfedge_mesh(input);
    std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
    PMP::self_intersections(mesh.faces(), mesh, std::back_inserter(pairs));
    check.self_intersections = pairs.size();
  }
  return check;
}

CgalClosure check_closure_with_cgal(const TriangleMesh& input) {
  CgalClosure result;
  if (!PMP::is_polygon_soup_a_polygon_mesh(to_soup(input).polygons)) return result;
  result.polygon_mesh = true;
  const SurfaceMesh mesh = halfedge_mesh(input);
  result.closed = CGAL::is_closed(mesh);
  if (result.closed) {
    result.self_intersects = PMP::does_self_intersect(mesh);
    if (!result.self_intersects) result.bounds_volume = PMP::does_bound_a_volume(mesh);
  }
  return result;
}

}  // namespace wedge::meshprep
