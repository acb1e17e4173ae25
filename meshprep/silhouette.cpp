#include "meshprep/silhouette.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "meshprep/detail/facing.h"

namespace wedge::meshprep {

namespace {

struct ContourStep {
  std::uint32_t edge;
  std::uint32_t face;    // the lit face
  std::uint32_t corner;  // where the edge starts in the lit face
};

class LoopTracer {
 public:
  LoopTracer(const TriangleMesh& mesh, const Adjacency& adjacency,
             const std::vector<std::uint8_t>& front)
      : mesh_(mesh), adjacency_(adjacency), front_(front), used_(adjacency.edges.size(), 0) {}

  bool is_contour(std::uint32_t e) const {
    const EdgeRecord& edge = adjacency_.edges[e];
    return front_[edge.f0] != front_[edge.f1];
  }

  SilhouetteLoop trace(std::uint32_t first_edge) {
    SilhouetteLoop loop;
    ContourStep step = step_of(first_edge);
    do {
      // The successor map is a permutation of the contour edges (each vertex has as
      // many arriving as leaving ones), so the walk returns to its start.
      if (used_[step.edge]) throw std::logic_error("silhouette walk revisited an edge");
      used_[step.edge] = 1;
      loop.edges.push_back(step.edge);
      loop.vertices.push_back(mesh_.triangles[step.face][step.corner]);
      step = next(step);
    } while (step.edge != first_edge);
    return loop;
  }

  bool used(std::uint32_t e) const { return used_[e] != 0; }

 private:
  ContourStep step_of(std::uint32_t e) const {
    const EdgeRecord& edge = adjacency_.edges[e];
    const std::uint32_t lit = front_[edge.f0] ? edge.f0 : edge.f1;
    return {e, lit, static_cast<std::uint32_t>(edge_corner(adjacency_, lit, e))};
  }

  // Turns about the arriving edge's end vertex through lit faces until an edge whose far
  // face is unlit: that edge leaves the vertex with the lit region still on its left.
  ContourStep next(const ContourStep& arriving) const {
    std::uint32_t face = arriving.face;
    std::uint32_t corner = (arriving.corner + 1) % 3;  // the half-edge leaving the vertex
    for (;;) {
      const std::uint32_t e = adjacency_.face_edges[face][corner];
      const EdgeRecord& edge = adjacency_.edges[e];
      const std::uint32_t across = edge.f0 == face ? edge.f1 : edge.f0;
      if (!front_[across]) return {e, face, corner};
      // Cross into the lit neighbour; there the edge runs back into the vertex, and the
      // half-edge after it leaves the vertex again.
      face = across;
      corner = (static_cast<std::uint32_t>(edge_corner(adjacency_, face, e)) + 1) % 3;
    }
  }

  const TriangleMesh& mesh_;
  const Adjacency& adjacency_;
  const std::vector<std::uint8_t>& front_;
  std::vector<std::uint8_t> used_;
};

std::array<double, 3> minus(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

std::array<double, 3> cross(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

bool loop_is_convex(const std::vector<std::array<double, 3>>& loop,
                    const std::array<double, 3>& light) {
  const size_t n = loop.size();
  if (n < 3) return false;
  // Exact turn signs: the light and three consecutive corners span a tetrahedron whose
  // orientation is the turn direction of the projected polygon.
  int turn_sign = 0;
  for (size_t i = 0; i < n; ++i) {
    const int s = orientation_sign(light, loop[(i + n - 1) % n], loop[i], loop[(i + 1) % n]);
    if (s == 0) continue;
    if (turn_sign == 0) turn_sign = s;
    if (s != turn_sign) return false;
  }
  if (turn_sign == 0) return false;  // every corner in one plane with the light
  // Winding once: project onto the plane at unit distance along the mean direction and
  // sum the exterior angles (2 pi for a simple convex polygon, 4 pi or more for a star).
  std::array<double, 3> axis{0, 0, 0};
  for (const auto& p : loop) {
    const auto d = minus(p, light);
    const double length = std::sqrt(dot(d, d));
    for (int a = 0; a < 3; ++a) axis[a] += d[a] / length;
  }
  const double axis_length = std::sqrt(dot(axis, axis));
  if (axis_length == 0) return false;
  for (double& c : axis) c /= axis_length;
  std::vector<std::array<double, 3>> projected(n);
  for (size_t i = 0; i < n; ++i) {
    const auto d = minus(loop[i], light);
    const double depth = dot(d, axis);
    if (!(depth > 0)) return false;  // not inside one open hemisphere
    for (int a = 0; a < 3; ++a) projected[i][a] = d[a] / depth;
  }
  double turning = 0;
  for (size_t i = 0; i < n; ++i) {
    const auto u = minus(projected[i], projected[(i + n - 1) % n]);
    const auto v = minus(projected[(i + 1) % n], projected[i]);
    turning += std::atan2(dot(cross(u, v), axis), dot(u, v));
  }
  return std::abs(std::abs(turning) - 2 * std::numbers::pi) < 1e-6;
}

Silhouette find_silhouette(const TriangleMesh& mesh, const Adjacency& adjacency,
                           const std::array<double, 3>& light) {
  Silhouette silhouette;
  silhouette.front = front_facing_faces(mesh, light);
  LoopTracer tracer(mesh, adjacency, silhouette.front);
  for (std::uint32_t e = 0; e < adjacency.edges.size(); ++e) {
    if (tracer.used(e) || !tracer.is_contour(e)) continue;
    SilhouetteLoop loop = tracer.trace(e);
    std::vector<std::array<double, 3>> corners;
    corners.reserve(loop.vertices.size());
    for (std::uint32_t v : loop.vertices) corners.push_back(mesh.positions[v]);
    loop.convex = loop_is_convex(corners, light);
    silhouette.loops.push_back(std::move(loop));
  }
  return silhouette;
}

}  // namespace wedge::meshprep
