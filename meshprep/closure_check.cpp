#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include "meshprep/cgal_mesh.h"
#include "meshprep/repair.h"
#include "meshprep/solid_orientation.h"

namespace wedge::meshprep {

namespace PMP = CGAL::Polygon_mesh_processing;

ClosureCheck check_closure(const TriangleMesh& input, bool check_self_intersections) {
  ClosureCheck check;
  check.boundary_edges = input.boundary_edges();
  const PolygonSoup soup = to_soup(input);
  if (!PMP::is_polygon_soup_a_polygon_mesh(soup.polygons)) return check;
  check.polygon_mesh = true;
  SurfaceMesh mesh;
  PMP::polygon_soup_to_polygon_mesh(soup.points, soup.polygons, mesh);
  check.closed = CGAL::is_closed(mesh);
  if (check.closed) {
    const SolidOrientation orientation = analyze_orientation(input);
    check.bounds_volume = orientation.outward();
    check.components = orientation.components.size();
    for (const SolidComponent& component : orientation.components)
      check.flat_components += component.flat ? 1 : 0;
    check.volume = orientation.volume;
    check.area = orientation.area;
  }
  if (check_self_intersections) {
    std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
    PMP::self_intersections(mesh.faces(), mesh, std::back_inserter(pairs));
    check.self_intersections = pairs.size();
  }
  return check;
}

}  // namespace wedge::meshprep
