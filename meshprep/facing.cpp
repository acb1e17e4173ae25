#include "meshprep/detail/facing.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace wedge::meshprep {

namespace {

using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;

Point to_point(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

}  // namespace

std::vector<std::uint8_t> front_facing_faces(const TriangleMesh& mesh,
                                             const std::array<double, 3>& light) {
  const Point l = to_point(light);
  std::vector<Point> points;
  points.reserve(mesh.positions.size());
  for (const auto& p : mesh.positions) points.push_back(to_point(p));
  std::vector<std::uint8_t> front(mesh.triangles.size());
  for (size_t f = 0; f < front.size(); ++f) {
    const auto& t = mesh.triangles[f];
    front[f] = CGAL::orientation(points[t[0]], points[t[1]], points[t[2]], l) == CGAL::POSITIVE;
  }
  return front;
}

int orientation_sign(const std::array<double, 3>& a, const std::array<double, 3>& b,
                     const std::array<double, 3>& c, const std::array<double, 3>& d) {
  return static_cast<int>(CGAL::orientation(to_point(a), to_point(b), to_point(c), to_point(d)));
}

}  // namespace wedge::meshprep
