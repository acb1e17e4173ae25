#include "meshprep/detail/planar_hole.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Projection_traits_3.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <queue>

#include "core/geometry.h"

namespace wedge::meshprep {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Vector3 = Kernel::Vector_3;
using Projected = CGAL::Projection_traits_3<Kernel>;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Projected>;
using FaceInfo = CGAL::Triangulation_face_base_with_info_2<bool, Projected>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Projected, FaceInfo>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Projected, Tds,
                                                       CGAL::No_constraint_intersection_tag>;

// The hole's Newell normal (core/geometry.h), as a CGAL vector.
Vector3 hole_normal(const std::vector<Point3>& ring) {
  const glm::dvec3 n = newell_normal(
      ring.size(), [&](size_t i) { return glm::dvec3(ring[i].x(), ring[i].y(), ring[i].z()); });
  return {n.x, n.y, n.z};
}

bool near_planar(const std::vector<Point3>& ring, const Vector3& normal) {
  const CGAL::Bbox_3 box = CGAL::bbox_3(ring.begin(), ring.end());
  const double diagonal =
      std::hypot(box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin());
  const Vector3 unit = normal / std::sqrt(normal.squared_length());
  double lo = 0, hi = 0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const double height = (ring[i] - ring[0]) * unit;
    lo = std::min(lo, height);
    hi = std::max(hi, height);
  }
  // CGAL's own bound for its planar step: a quarter of the hole's box diagonal.
  return hi - lo <= 0.25 * diagonal;
}

}  // namespace

std::vector<std::array<std::uint32_t, 3>> triangulate_planar_hole(
    const std::vector<std::array<double, 3>>& points) {
  const size_t n = points.size();
  if (n < 3) return {};
  std::vector<Point3> ring;
  ring.reserve(n);
  for (const auto& p : points) ring.emplace_back(p[0], p[1], p[2]);
  const Vector3 normal = hole_normal(ring);
  if (!(normal.squared_length() > 0) || !near_planar(ring, normal)) return {};
  const Projected traits(normal);
  if (!CGAL::is_simple_2(ring.begin(), ring.end(), traits)) return {};

  Cdt cdt(traits);
  std::vector<Cdt::Vertex_handle> vertices(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    vertices[i] = cdt.insert(ring[i]);
    vertices[i]->info() = i;
  }
  // Two border points on one projected spot (a simple polygon has none, but the
  // projection rounds) would merge into one vertex.
  if (cdt.number_of_vertices() != n || cdt.dimension() != 2) return {};
  for (size_t i = 0; i < n; ++i) cdt.insert_constraint(vertices[i], vertices[(i + 1) % n]);
  // Faces reachable from the infinite one without crossing the border are outside.
  for (auto face = cdt.all_faces_begin(); face != cdt.all_faces_end(); ++face) face->info() = false;
  std::queue<Cdt::Face_handle> outside;
  outside.push(cdt.infinite_face());
  while (!outside.empty()) {
    const Cdt::Face_handle face = outside.front();
    outside.pop();
    if (face->info()) continue;
    face->info() = true;
    for (int e = 0; e < 3; ++e)
      if (!cdt.is_constrained({face, e})) outside.push(face->neighbor(e));
  }
  std::vector<std::array<std::uint32_t, 3>> triangles;
  for (auto face = cdt.finite_faces_begin(); face != cdt.finite_faces_end(); ++face) {
    if (face->info()) continue;
    std::array<std::uint32_t, 3> t{face->vertex(0)->info(), face->vertex(1)->info(),
                                   face->vertex(2)->info()};
    // The border's own order turns positively about its Newell normal; so must each face.
    if (CGAL::cross_product(ring[t[1]] - ring[t[0]], ring[t[2]] - ring[t[0]]) * normal < 0)
      std::swap(t[1], t[2]);
    // Smallest index first, keeping the rotation, so the sort below is canonical.
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    triangles.push_back(t);
  }
  if (triangles.size() != n - 2) return {};
  // The face order of a CDT is its memory order; sorting makes it a function of the input.
  std::sort(triangles.begin(), triangles.end());
  return triangles;
}

}  // namespace wedge::meshprep
