#include "meshprep/proxy_checks.h"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

#include "formats/aabb.h"
#include "meshprep/detail/proxy_defects.h"

namespace wedge::meshprep {

namespace {

using Vertex = SurfaceMesh::Vertex_index;
using Face = SurfaceMesh::Face_index;

// `per_face` points of triangle `t` of `surface`: a triangular lattice of barycentric
// points strictly inside it, row i of n holding n - i points at (i + 1/3, j + 1/3) / n in
// the face's (b, c) coordinates, taken row by row.
std::vector<std::array<double, 3>> face_samples(const TriangleMesh& surface,
                                                const std::array<std::uint32_t, 3>& t,
                                                int per_face = 6) {
  int n = 1;
  while (n * (n + 1) / 2 < per_face) ++n;
  const auto& a = surface.positions[t[0]];
  const auto& b = surface.positions[t[1]];
  const auto& c = surface.positions[t[2]];
  std::vector<std::array<double, 3>> points;
  for (int i = 0; i < n && static_cast<int>(points.size()) < per_face; ++i)
    for (int j = 0; i + j < n && static_cast<int>(points.size()) < per_face; ++j) {
      const double u = (i + 1.0 / 3) / n, v = (j + 1.0 / 3) / n;
      std::array<double, 3> p{};
      for (size_t k = 0; k < 3; ++k) p[k] = a[k] + u * (b[k] - a[k]) + v * (c[k] - a[k]);
      points.push_back(p);
    }
  return points;
}

// The boxes of the face pairs of `mesh` that intersect, each pair's two boxes.
std::vector<std::array<CGAL::Bbox_3, 2>> crossing_boxes(const SurfaceMesh& mesh) {
  std::vector<std::pair<Face, Face>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(mesh.faces(), mesh, std::back_inserter(pairs));
  std::vector<std::array<CGAL::Bbox_3, 2>> boxes;
  for (const auto& [a, b] : pairs) {
    std::array<CGAL::Bbox_3, 2> pair;
    for (int k = 0; k < 2; ++k)
      for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(k == 0 ? a : b), mesh))
        pair[k] += mesh.point(v).bbox();
    boxes.push_back(pair);
  }
  return boxes;
}

}  // namespace

bool overlaps_any(const CGAL::Bbox_3& box, const std::vector<CGAL::Bbox_3>& boxes) {
  return std::any_of(boxes.begin(), boxes.end(),
                     [&](const CGAL::Bbox_3& other) { return CGAL::do_overlap(box, other); });
}

SolidInterior::SolidInterior(const TriangleMesh& solid, double slack)
    : mesh_(halfedge_mesh(solid)),
      side_(mesh_),
      surface_(faces(mesh_).first, faces(mesh_).second, mesh_),
      slack_(slack) {
  surface_.accelerate_distance_queries();
}

bool SolidInterior::operator()(const std::array<double, 3>& q) const {
  const Point point(q[0], q[1], q[2]);
  return side_(point) == CGAL::ON_BOUNDED_SIDE &&
         surface_.squared_distance(point) > slack_ * slack_;
}

std::array<std::uint32_t, 3> SolidInterior::nearest_face(const std::array<double, 3>& q) const {
  const Face f = surface_.closest_point_and_primitive(Point(q[0], q[1], q[2])).second;
  std::array<std::uint32_t, 3> corners{};
  size_t k = 0;
  for (Vertex v : CGAL::vertices_around_face(mesh_.halfedge(f), mesh_))
    corners[k++] = static_cast<std::uint32_t>(v.idx());
  return corners;
}

bool ProxyCover::operator()(const SolidInterior& in_proxy, const std::array<double, 3>& q) {
  if (!in_proxy(q)) return false;
  if (!in_render_) in_render_.emplace(render_, slack_);
  return !(*in_render_)(q);
}

std::vector<bool> with_one_rings(const TriangleMesh& mesh, const std::vector<bool>& marked) {
  std::vector<bool> ring = marked;
  for (const auto& t : mesh.triangles)
    if (marked[t[0]] || marked[t[1]] || marked[t[2]])
      for (std::uint32_t v : t) ring[v] = true;
  return ring;
}

DefectFinder::DefectFinder(const TriangleMesh& full, std::vector<double> allowed,
                           double lock_radius, double slack)
    : full_(full),
      allowed_(std::move(allowed)),
      samples_(surface_samples(full, 6)),
      lock_radius_(lock_radius),
      cover_(full, slack) {}

DefectFinder::Defects DefectFinder::far_and_crossing(const SurfaceMesh& proxy) {
  std::vector<CGAL::Bbox_3> fresh;
  for (const auto& pair : crossing_boxes(proxy)) {
    if (overlaps_any(pair[0], inherited()) && overlaps_any(pair[1], inherited())) continue;
    fresh.push_back(pair[0]);
    fresh.push_back(pair[1]);
  }
  SurfaceFaceTree tree(faces(proxy).first, faces(proxy).second, proxy);
  tree.accelerate_distance_queries();
  Defects defects;
  std::vector<bool> crossing(full_.positions.size(), false);
  for (size_t v = 0; v < full_.positions.size(); ++v) {
    const Point p(full_.positions[v][0], full_.positions[v][1], full_.positions[v][2]);
    if (tree.squared_distance(p) > allowed_[v] * allowed_[v]) defects.far.push_back(v);
    crossing[v] = overlaps_any(p.bbox(), fresh);
  }
  const std::vector<bool> ring = with_one_rings(full_, crossing);
  for (size_t v = 0; v < ring.size(); ++v)
    if (ring[v]) defects.crossing.push_back(v);
  return defects;
}

SurfaceSamples DefectFinder::covered(const SolidInterior& in_proxy, const SurfaceSamples& samples) {
  SurfaceSamples inside;
  for (const auto& q : samples)
    if (cover_(in_proxy, q)) inside.push_back(q);
  return inside;
}

std::vector<size_t> DefectFinder::about(const SurfaceSamples& samples) const {
  std::vector<size_t> near;
  for (size_t v = 0; v < full_.positions.size(); ++v) {
    const auto& p = full_.positions[v];
    for (const auto& q : samples) {
      const double d2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                        (p[2] - q[2]) * (p[2] - q[2]);
      if (d2 <= lock_radius_ * lock_radius_) {
        near.push_back(v);
        break;
      }
    }
  }
  return near;
}

const std::vector<CGAL::Bbox_3>& DefectFinder::inherited() {
  if (!inherited_) {
    inherited_.emplace();
    for (const auto& pair : crossing_boxes(halfedge_mesh(full_)))
      for (const CGAL::Bbox_3& box : pair) inherited_->push_back(box);
  }
  return *inherited_;
}

double box_diagonal(const TriangleMesh& mesh) {
  Aabb box;
  for (const auto& p : mesh.positions) box.add(p);
  double sum = 0;
  for (int a = 0; a < 3; ++a) sum += (box.max[a] - box.min[a]) * (box.max[a] - box.min[a]);
  return std::sqrt(sum);
}

std::vector<std::array<double, 3>> surface_samples(const TriangleMesh& surface, int per_face) {
  std::vector<std::array<double, 3>> points = surface.positions;
  for (const auto& t : surface.triangles)
    for (const auto& p : face_samples(surface, t, per_face)) points.push_back(p);
  return points;
}

size_t points_inside(const TriangleMesh& solid, const std::vector<std::array<double, 3>>& points,
                     double slack) {
  const SolidInterior inside(solid, slack);
  return static_cast<size_t>(
      std::count_if(points.begin(), points.end(), [&](const auto& q) { return inside(q); }));
}

size_t render_samples_inside(const TriangleMesh& render, const TriangleMesh& proxy) {
  ProxyCover cover(render, kProxySlack * box_diagonal(render));
  const SolidInterior in_proxy(proxy, cover.slack());
  size_t inside = 0;
  for (const auto& q : surface_samples(render, 6)) inside += cover(in_proxy, q) ? 1 : 0;
  return inside;
}

}  // namespace wedge::meshprep
