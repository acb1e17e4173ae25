// The casters of occluder fusion (lutgen/fused_coverage.h, docs/scenes.md section 10):
// a scene's planar loops and the connected components of its closed meshes, each edge
// with a point of each of its faces, and the rules that pick the edges a light can see as
// silhouettes. `common-fused` and the viewer's wedge-fused build them with this code, so
// both see the same edges and the same casters.
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "lutgen/scene.h"

namespace wedge {

/// One edge of a caster.
struct FusedEdge {
  glm::dvec3 a, b;
  /// A point of each face on the edge, off its line: the face that runs a -> b, then the
  /// one that runs b -> a. For an open edge (a planar loop's boundary, a border of a mesh
  /// written open) witness[0] is a point on the inner side in its plane, and witness[1] is
  /// unused for a loop and witness[0] again for a mesh.
  std::array<glm::dvec3, 2> witness{};
  bool open = false;
};

/// A caster: one planar loop (two-sided, its boundary open edges), or one connected
/// component of the closed meshes.
struct FusedCaster {
  std::vector<FusedEdge> edges;
  std::vector<Loop3> faces;  ///< the mesh's triangles, or the loop itself
  bool mesh = false;         ///< closed mesh (faces one-sided, outward) or planar loop
  /// At most one layer deep from every point outside it: a planar loop (a simple polygon
  /// projects to a simple one), or a convex solid.
  bool one_layer = false;
};

/// Marks the missing face of a border edge (MeshEdge::face_ba).
inline constexpr std::uint32_t kNoMeshFace = 0xffffffffu;

/// One edge of an indexed mesh: vertices a and b, the face that runs a -> b and the one
/// that runs b -> a (indices into the mesh's triangles; kNoMeshFace for the second when
/// the edge is a border of a mesh written open).
struct MeshEdge {
  std::uint32_t a = 0, b = 0;
  std::uint32_t face_ab = 0, face_ba = 0;
};

/// The edges of `triangles` paired by vertex index (never by position: vertices that
/// repair split apart at a pinch stay apart, as in the asset's own adjacency). Throws
/// InputError for an edge that runs the same way in two faces or has one face.
std::vector<MeshEdge> mesh_edges_by_index(
    const std::vector<glm::dvec3>& vertices,
    const std::vector<std::array<std::uint32_t, 3>>& triangles);

/// The casters of a closed mesh with the topology `edges` gives it (the asset's adjacency,
/// or mesh_edges_by_index): each connected component over those edges. Pinched vertices
/// and edges (one position used by several components or sheets, kept apart by their
/// indices) are allowed. A border edge (an asset mesh written open) is an open FusedEdge,
/// as a planar loop's is, and its caster is never one layer. Throws InputError for an
/// edge that names a face not on it.
std::vector<FusedCaster> fused_mesh_casters(
    const std::vector<glm::dvec3>& vertices,
    const std::vector<std::array<std::uint32_t, 3>>& triangles, const std::vector<MeshEdge>& edges);

/// The scene's casters: each loop, then fused_mesh_casters of its indexed meshes.
std::vector<FusedCaster> fused_casters(const Scene& scene);

/// Which faces of `edge` the point x sees from their front (dot(n, x - a) > 0; a face
/// whose plane holds x counts as turned away, thesis 6.5's coplanar rule): bit 0 for the
/// face a -> b, bit 1 for b -> a. An open edge's one face is seen from both sides: 1.
int front_faces(const FusedEdge& edge, glm::dvec3 x);

/// Whether `edge` is a silhouette from some point of `light`: an open edge always; a mesh
/// edge unless the sphere lies wholly in front of both faces' planes or wholly behind both.
/// Conservative: an edge that is a silhouette from no light point may pass (it adds nothing).
bool potential_silhouette(const FusedEdge& edge, const SphereLight& light);

/// The same for a planar light: unless its four corners lie in front of both faces'
/// planes, or behind both.
bool potential_silhouette(const FusedEdge& edge, const PlanarLight& light);

/// Where a planar light's plane cuts a closed caster: one edge per face that crosses it,
/// between the part of the face on the lit side (face a -> b, witness[0] a vertex there)
/// and the cap that closes the caster in the plane (face b -> a, facing the unlit side, so
/// no receiver sees it from the front). Beyond the plane a caster occludes nothing, and
/// rays to light points inside its cut end inside it: these edges close the silhouettes
/// there, which clipping to the plane leaves open. Empty for a planar loop.
std::vector<FusedEdge> light_plane_cuts(const FusedCaster& caster, const PlanarLight& light);

}  // namespace wedge
