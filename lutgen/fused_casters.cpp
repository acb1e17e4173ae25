#include "lutgen/fused_casters.h"

#include <glm/geometric.hpp>
#include <map>
#include <optional>
#include <string>

#include "core/disjoint_sets.h"
#include "core/errors.h"
#include "core/geometry.h"

namespace wedge {

namespace {

// A planar loop as a caster: its boundary edges are open, each with a point on the inner
// side (left of the edge, turning about the Newell normal).
FusedCaster loop_caster(const Loop3& loop) {
  FusedCaster caster;
  caster.faces = {loop};
  const glm::dvec3 normal = newell_normal(loop.size(), [&](size_t i) { return loop[i]; });
  for (size_t i = 0, n = loop.size(); i < n; ++i) {
    FusedEdge edge;
    edge.a = loop[i];
    edge.b = loop[(i + 1) % n];
    edge.open = true;
    edge.witness[0] = 0.5 * (edge.a + edge.b) + glm::cross(normal, edge.b - edge.a);
    caster.edges.push_back(edge);
  }
  // A simple planar polygon projects to a simple polygon (or to nothing, edge-on) from
  // every point: one layer, convex or not.
  caster.one_layer = true;
  return caster;
}

std::string at_vertex(const std::vector<glm::dvec3>& vertices, std::uint32_t v) {
  return "(" + std::to_string(vertices[v].x) + ", " + std::to_string(vertices[v].y) + ", " +
         std::to_string(vertices[v].z) + ")";
}

// The vertex of triangle `t` opposite its edge a -> b, or none when t has no such edge.
std::optional<std::uint32_t> opposite(const std::array<std::uint32_t, 3>& t, std::uint32_t a,
                                      std::uint32_t b) {
  for (int k = 0; k < 3; ++k)
    if (t[k] == a && t[(k + 1) % 3] == b) return t[(k + 2) % 3];
  return std::nullopt;
}

// The face normal (not normalized) of face `face` of a mesh edge: (a, b, w0) or (b, a, w1).
glm::dvec3 face_normal(const FusedEdge& edge, int face) {
  return face == 0 ? glm::cross(edge.b - edge.a, edge.witness[0] - edge.a)
                   : glm::cross(edge.a - edge.b, edge.witness[1] - edge.b);
}

}  // namespace

std::vector<MeshEdge> mesh_edges_by_index(
    const std::vector<glm::dvec3>& vertices,
    const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  // Directed edge (from, to) -> the triangle that runs it.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> directed;
  for (std::uint32_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t from = triangles[t][k], to = triangles[t][(k + 1) % 3];
      if (!directed.emplace(std::pair(from, to), t).second)
        throw InputError("mesh edge at " + at_vertex(vertices, from) +
                         " runs the same way in two faces: the meshes must be consistently "
                         "oriented 2-manifolds");
    }
  std::vector<MeshEdge> edges;
  for (const auto& [key, face] : directed) {
    const auto twin = directed.find({key.second, key.first});
    if (twin == directed.end())
      throw InputError("mesh edge at " + at_vertex(vertices, key.first) +
                       " has one face: the meshes must be closed");
    if (key.first < key.second) edges.push_back({key.first, key.second, face, twin->second});
  }
  return edges;
}

std::vector<FusedCaster> fused_mesh_casters(
    const std::vector<glm::dvec3>& vertices,
    const std::vector<std::array<std::uint32_t, 3>>& triangles,
    const std::vector<MeshEdge>& edges) {
  DisjointSets components(triangles.size());  // faces joined by their edges
  std::vector<FusedEdge> fused(edges.size());
  for (size_t i = 0; i < edges.size(); ++i) {
    const MeshEdge& e = edges[i];
    const auto witness = [&](std::uint32_t face, std::uint32_t from, std::uint32_t to) {
      const std::optional<std::uint32_t> third =
          face < triangles.size() ? opposite(triangles[face], from, to) : std::nullopt;
      if (!third)
        throw InputError("mesh edge at " + at_vertex(vertices, e.a) + " names face " +
                         std::to_string(face) + ", which does not run it");
      return vertices[*third];
    };
    fused[i].a = vertices[e.a];
    fused[i].b = vertices[e.b];
    fused[i].open = e.face_ba == kNoMeshFace;
    // An open edge's one face lies on its inner side, in its plane (a loop's rule); it
    // is its witness from both sides, so that the viewer's two-face test sees a fin.
    const glm::dvec3 front = witness(e.face_ab, e.a, e.b);
    fused[i].witness = {front, fused[i].open ? front : witness(e.face_ba, e.b, e.a)};
    if (!fused[i].open) components.join(e.face_ab, e.face_ba);
  }
  std::map<size_t, size_t> caster_of_root;
  std::vector<FusedCaster> casters;
  const auto caster_of = [&](size_t triangle) -> FusedCaster& {
    const auto [it, added] =
        caster_of_root.emplace(components.find(std::uint32_t(triangle)), casters.size());
    if (added) {
      casters.emplace_back();
      casters.back().mesh = true;
      casters.back().one_layer = true;
    }
    return casters[it->second];
  };
  // A pinch (one position under two vertex indices of a component, as repair splits a
  // non-manifold vertex or edge) touches the surface to itself: it is not embedded, so
  // the convexity test below proves nothing for it (two cubes pinched along an edge can
  // pass it at every edge).
  std::map<std::pair<size_t, std::array<double, 3>>, std::uint32_t> index_at;
  for (size_t t = 0; t < triangles.size(); ++t) {
    FusedCaster& caster = caster_of(t);
    for (const std::uint32_t v : triangles[t]) {
      const auto [it, added] = index_at.emplace(
          std::pair(components.find(std::uint32_t(t)),
                    std::array<double, 3>{vertices[v].x, vertices[v].y, vertices[v].z}),
          v);
      if (!added && it->second != v) caster.one_layer = false;
    }
    caster.faces.push_back(
        {vertices[triangles[t][0]], vertices[triangles[t][1]], vertices[triangles[t][2]]});
  }
  for (size_t i = 0; i < edges.size(); ++i) {
    FusedCaster& caster = caster_of(edges[i].face_ab);
    const FusedEdge& e = fused[i];
    caster.edges.push_back(e);
    // A surface with a border has no inside to be convex about.
    if (e.open) {
      caster.one_layer = false;
      continue;
    }
    // A closed, connected, embedded surface that is locally convex at every edge bounds a
    // convex solid (Tietze's theorem): the face b -> a must not rise above the plane of
    // a -> b.
    const glm::dvec3 normal = glm::cross(e.b - e.a, e.witness[0] - e.a);
    const double scale = glm::length(normal) * glm::length(e.witness[1] - e.a);
    if (glm::dot(normal, e.witness[1] - e.a) > 1e-9 * scale) caster.one_layer = false;
  }
  return casters;
}

std::vector<FusedCaster> fused_casters(const Scene& scene) {
  std::vector<FusedCaster> casters;
  for (const Loop3& loop : scene.loops) casters.push_back(loop_caster(loop));
  std::vector<FusedCaster> meshes =
      fused_mesh_casters(scene.mesh_vertices, scene.mesh_corners,
                         mesh_edges_by_index(scene.mesh_vertices, scene.mesh_corners));
  casters.insert(casters.end(), std::make_move_iterator(meshes.begin()),
                 std::make_move_iterator(meshes.end()));
  return casters;
}

int front_faces(const FusedEdge& edge, glm::dvec3 x) {
  if (edge.open) return 1;
  int faces = 0;
  for (int face = 0; face < 2; ++face)
    if (glm::dot(face_normal(edge, face), x - (face == 0 ? edge.a : edge.b)) > 0)
      faces |= 1 << face;
  return faces;
}

namespace {

// Whether some light point lies in front of one face's plane and behind the other's:
// `heights(normal, point)` is the range of n . (x - point) over the light's points x.
bool faces_can_disagree(
    const FusedEdge& edge,
    const std::function<std::pair<double, double>(glm::dvec3, glm::dvec3)>& heights) {
  if (edge.open) return true;
  int above = 0, below = 0;
  for (int face = 0; face < 2; ++face) {
    const auto [lowest, highest] = heights(face_normal(edge, face), edge.a);
    above += lowest > 0;
    below += highest < 0;
  }
  return above < 2 && below < 2;
}

}  // namespace

bool potential_silhouette(const FusedEdge& edge, const SphereLight& light) {
  return faces_can_disagree(edge, [&](glm::dvec3 normal, glm::dvec3 point) {
    const double centre = glm::dot(normal, light.center - point);
    const double reach = light.radius * glm::length(normal);
    return std::pair(centre - reach, centre + reach);
  });
}

bool potential_silhouette(const FusedEdge& edge, const PlanarLight& light) {
  return faces_can_disagree(edge, [&](glm::dvec3 normal, glm::dvec3 point) {
    std::pair<double, double> range(1e300, -1e300);
    for (const glm::dvec2 corner :
         {glm::dvec2(-1, -1), glm::dvec2(1, -1), glm::dvec2(1, 1), glm::dvec2(-1, 1)}) {
      const double height = glm::dot(normal, light.point_at(corner) - point);
      range = {std::min(range.first, height), std::max(range.second, height)};
    }
    return range;
  });
}

std::vector<FusedEdge> light_plane_cuts(const FusedCaster& caster, const PlanarLight& light) {
  std::vector<FusedEdge> cuts;
  if (!caster.mesh) return cuts;
  const glm::dvec3 lit_side = light.emission();
  const auto height = [&](glm::dvec3 q) { return glm::dot(q - light.center, lit_side); };
  for (const Loop3& face : caster.faces) {
    std::vector<glm::dvec3> crossings;
    glm::dvec3 witness(0.0);
    for (size_t k = 0; k < 3; ++k) {
      const glm::dvec3 p = face[k], q = face[(k + 1) % 3];
      const double hp = height(p), hq = height(q);
      if (hp > 0) witness = p;
      if ((hp > 0) != (hq > 0)) crossings.push_back(p + (q - p) * (hp / (hp - hq)));
    }
    if (crossings.size() != 2 || crossings[0] == crossings[1]) continue;
    FusedEdge cut;
    cut.a = crossings[0];
    cut.b = crossings[1];
    // Face a -> b winds as the face does (its normal outward), face b -> a is the cap,
    // whose normal cross(a - b, w1 - b) = -|a - b|^2 e points to the unlit side.
    const glm::dvec3 normal = glm::cross(face[1] - face[0], face[2] - face[0]);
    if (glm::dot(glm::cross(cut.b - cut.a, witness - cut.a), normal) < 0) std::swap(cut.a, cut.b);
    cut.witness = {witness, cut.b - glm::cross(lit_side, cut.a - cut.b)};
    cuts.push_back(cut);
  }
  return cuts;
}

}  // namespace wedge
