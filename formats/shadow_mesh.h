// The vertex-shader shadow mesh of thesis 3.3.3 and 6.5: triangles that no longer share
// vertices, joined along every edge by a quad of zero area that the vertex shader
// stretches into a side of the shadow volume when one of its triangles faces away.
#pragma once

#include "formats/adjacency.h"
#include "formats/mesh_import.h"
#include "formats/shadow_asset.h"

namespace wedge {

/// Builds the shadow mesh of a closed, consistently oriented mesh: 3t vertices (corner k
/// of face f is vertex 3f + k, with f's unit normal), the t triangles, then for each edge
/// in adjacency order the quad (b0, a0, a1, b1) as triangles (b0, a0, a1), (b0, a1, b1),
/// where f0 runs a -> b and a0, b0 are f0's copies, a1, b1 f1's. That winding runs each
/// quad's long edges opposite to the triangle edges beside them, so every extrusion is a
/// consistently oriented surface whose only gaps are the fans of quad edges around each
/// vertex; their corners lie at just two points (the vertex and its extrusion), so the
/// gaps have zero area and the extruded volume is closed. A closed input of t triangles
/// gives 4t triangles. Open edges (f1 = kNoFace) get no quad.
ShadowMeshData build_shadow_mesh(const TriangleMesh& mesh, const Adjacency& adjacency);

/// The thesis 6.5 vertex shader on the CPU: vertices whose face normal points away from
/// `light` (dot(n, p - light) >= 0) move along p - light by max(0, range - |p - light|).
std::vector<std::array<double, 3>> extrude_shadow_mesh(const ShadowMeshData& shadow,
                                                       const std::array<double, 3>& light,
                                                       double range);

}  // namespace wedge
