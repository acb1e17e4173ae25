#include "meshprep/self_shadow.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "meshprep/detail/area_normal.h"
#include "meshprep/detail/cgal_mesh.h"

namespace wedge::meshprep {

namespace {

using Triangles = std::vector<Kernel::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using Vec = std::array<double, 3>;

Vec minus(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec unit(const Vec& a) {
  const double length = std::sqrt(dot(a, a));
  return {a[0] / length, a[1] / length, a[2] / length};
}

// The light's centre and four points of its rim across `axis` (unit): the penumbra of a
// point spans the rays from the whole light, and its edge rays from the rim.
std::array<Vec, 5> ray_origins(const LodLight& light, const Vec& axis) {
  const Vec helper = std::abs(axis[0]) < 0.9 ? Vec{1, 0, 0} : Vec{0, 1, 0};
  const Vec u = unit(cross(axis, helper));
  const Vec w = cross(axis, u);
  const Vec& c = light.centre;
  const double r = light.radius;
  return {c, Vec{c[0] + r * u[0], c[1] + r * u[1], c[2] + r * u[2]},
          Vec{c[0] - r * u[0], c[1] - r * u[1], c[2] - r * u[2]},
          Vec{c[0] + r * w[0], c[1] + r * w[1], c[2] + r * w[2]},
          Vec{c[0] - r * w[0], c[1] - r * w[1], c[2] - r * w[2]}};
}

}  // namespace

std::vector<double> self_shadow_gaps(const TriangleMesh& caster,
                                     const std::vector<LodLight>& lights) {
  const size_t light_count = lights.size();
  std::vector<double> gaps(caster.positions.size() * light_count,
                           std::numeric_limits<double>::infinity());
  // The faces with an area (a zero-area face receives nothing), their outward normals
  // and corners, in one order.
  const auto point = [&](std::uint32_t v) {
    const Vec& p = caster.positions[v];
    return Point(p[0], p[1], p[2]);
  };
  Triangles triangles;
  std::vector<Vec> normals;
  std::vector<std::array<std::uint32_t, 3>> corners;
  for (const auto& t : caster.triangles) {
    const Vec n = area_normal(caster, t);
    if (dot(n, n) == 0) continue;
    triangles.emplace_back(point(t[0]), point(t[1]), point(t[2]));
    normals.push_back(n);
    corners.push_back(t);
  }
  if (triangles.empty() || light_count == 0) return gaps;
  const Tree tree(triangles.cbegin(), triangles.cend());

  tbb::parallel_for(tbb::blocked_range<size_t>(0, caster.positions.size()), [&](const auto& range) {
    for (size_t v = range.begin(); v != range.end(); ++v) {
      const Vec& p = caster.positions[v];
      for (size_t l = 0; l < light_count; ++l) {
        const Vec axis = minus(p, lights[l].centre);
        if (dot(axis, axis) == 0) continue;
        double& gap = gaps[v * light_count + l];
        for (const Vec& origin : ray_origins(lights[l], unit(axis))) {
          const Vec direction = unit(minus(p, origin));
          // Skipped: v's own faces, which hold the ray's start, and faces the ray leaves by.
          const auto skip = [&](Triangles::const_iterator face) {
            const size_t f = static_cast<size_t>(face - triangles.cbegin());
            const auto& t = corners[f];
            return t[0] == v || t[1] == v || t[2] == v || dot(normals[f], direction) >= 0;
          };
          const Kernel::Ray_3 ray(point(static_cast<std::uint32_t>(v)),
                                  Kernel::Vector_3(direction[0], direction[1], direction[2]));
          const auto hit = tree.first_intersection(ray, skip);
          if (!hit) continue;
          // A ray in a face's plane meets it in a segment; its nearer end is where it enters.
          Point entry;
          if (const Point* at = boost::get<Point>(&hit->first)) {
            entry = *at;
          } else if (const auto* along = boost::get<Kernel::Segment_3>(&hit->first)) {
            entry = CGAL::squared_distance(ray.source(), along->source()) <
                            CGAL::squared_distance(ray.source(), along->target())
                        ? along->source()
                        : along->target();
          } else {
            continue;
          }
          gap = std::min(gap, std::sqrt(CGAL::squared_distance(ray.source(), entry)));
        }
      }
    }
  });
  return gaps;
}

}  // namespace wedge::meshprep
