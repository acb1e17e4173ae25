#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>

#include "meshprep/detail/cgal_mesh.h"
#include "meshprep/detail/solid_orientation.h"
#include "meshprep/detail/surface_check.h"
#include "meshprep/repair.h"

namespace wedge::meshprep {

namespace PMP = CGAL::Polygon_mesh_processing;

std::vector<std::uint32_t> enclosed_shell_faces(const TriangleMesh& mesh,
                                                const SolidOrientation& orientation,
                                                size_t& shells) {
  shells = 0;
  if (!orientation.nesting_tested) return {};
  const std::vector<SolidComponent>& components = orientation.components;
  std::vector<std::uint32_t> component_of(mesh.triangles.size());
  std::vector<bool> candidate(components.size(), false);
  for (std::uint32_t c = 0; c < components.size(); ++c) {
    for (std::uint32_t f : components[c].faces) component_of[f] = c;
    candidate[c] = components[c].nesting > 0;
  }
  if (std::none_of(candidate.begin(), candidate.end(), [](bool b) { return b; })) return {};
  // Every face of a candidate against every face of the mesh whose box meets its box: a
  // candidate that crosses another shell pokes out of it, and stays.
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t>;
  const auto triangle = [&](std::uint32_t f) {
    const auto& t = mesh.triangles[f];
    const auto point = [&](std::uint32_t v) {
      const auto& p = mesh.positions[v];
      return Point(p[0], p[1], p[2]);
    };
    return Kernel::Triangle_3(point(t[0]), point(t[1]), point(t[2]));
  };
  std::vector<Box> nested_boxes, all_boxes;
  for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const Box box(triangle(f).bbox(), f);
    all_boxes.push_back(box);
    if (candidate[component_of[f]]) nested_boxes.push_back(box);
  }
  std::vector<bool> crosses(components.size(), false);
  CGAL::box_intersection_d(nested_boxes.begin(), nested_boxes.end(), all_boxes.begin(),
                           all_boxes.end(), [&](const Box& a, const Box& b) {
                             const std::uint32_t ca = component_of[a.info()],
                                                 cb = component_of[b.info()];
                             if (ca == cb || crosses[ca]) return;
                             if (CGAL::do_intersect(triangle(a.info()), triangle(b.info())))
                               crosses[ca] = crosses[cb] = true;
                           });
  std::vector<std::uint32_t> faces;
  for (std::uint32_t c = 0; c < components.size(); ++c) {
    if (!candidate[c] || crosses[c]) continue;
    ++shells;
    faces.insert(faces.end(), components[c].faces.begin(), components[c].faces.end());
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

ClosureCheck check_closure(const TriangleMesh& input, bool check_self_intersections,
                           SolidOrientation* kept) {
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
    if (kept != nullptr) *kept = orientation;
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
