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

#include "core/geometry.h"
#include "meshprep/detail/area_normal.h"
#include "meshprep/detail/cgal_mesh.h"

namespace wedge::meshprep {

namespace {

using Triangles = std::vector<Kernel::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
glm::dvec3 vec(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

// The light's centre and four points of its rim across `axis` (unit): the penumbra of a
// point spans the rays from the whole light, and its edge rays from the rim.
std::array<glm::dvec3, 5> ray_origins(const LodLight& light, const glm::dvec3& axis) {
  const auto [u, w] = orthonormal_basis(axis);
  const glm::dvec3 c = vec(light.centre);
  const double r = light.radius;
  return {c, c + r * u, c - r * u, c + r * w, c - r * w};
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
    const std::array<double, 3>& p = caster.positions[v];
    return Point(p[0], p[1], p[2]);
  };
  Triangles triangles;
  std::vector<glm::dvec3> normals;
  std::vector<std::array<std::uint32_t, 3>> corners;
  for (const auto& t : caster.triangles) {
    const glm::dvec3 n = vec(area_normal(caster, t));
    if (glm::dot(n, n) == 0) continue;
    triangles.emplace_back(point(t[0]), point(t[1]), point(t[2]));
    normals.push_back(n);
    corners.push_back(t);
  }
  if (triangles.empty() || light_count == 0) return gaps;
  const Tree tree(triangles.cbegin(), triangles.cend());

  tbb::parallel_for(tbb::blocked_range<size_t>(0, caster.positions.size()), [&](const auto& range) {
    for (size_t v = range.begin(); v != range.end(); ++v) {
      const glm::dvec3 p = vec(caster.positions[v]);
      for (size_t l = 0; l < light_count; ++l) {
        const glm::dvec3 axis = p - vec(lights[l].centre);
        if (glm::dot(axis, axis) == 0) continue;
        double& gap = gaps[v * light_count + l];
        for (const glm::dvec3& origin : ray_origins(lights[l], axis / glm::length(axis))) {
          const glm::dvec3 direction = (p - origin) / glm::length(p - origin);
          // Skipped: v's own faces, which hold the ray's start, and faces the ray leaves by.
          const auto skip = [&](Triangles::const_iterator face) {
            const size_t f = static_cast<size_t>(face - triangles.cbegin());
            const auto& t = corners[f];
            return t[0] == v || t[1] == v || t[2] == v || glm::dot(normals[f], direction) >= 0;
          };
          const Kernel::Ray_3 ray(point(static_cast<std::uint32_t>(v)),
                                  Kernel::Vector_3(direction.x, direction.y, direction.z));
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
